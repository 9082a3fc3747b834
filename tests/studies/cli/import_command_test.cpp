// `deckwake export timeseries` and `deckwake import timeseries` end to end: the real binary, real files.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/airwake/database_io.h"
#include "engine/io/csv_table.h"
#include "tests/support/deckwake_process.h"
#include "tests/support/temporary_directory.h"
#include "tests/support/test_database.h"

namespace deckwake {
namespace {

using testing::RunDeckwake;

// The test database's cell x -12..-6, y 0..6, z -8..-2 exported for 64 s at 8 Hz.
struct Exported {
  testing::TemporaryDirectory dir;
  std::string db, probes, series;
  Exported() {
    db = testing::WriteTestDatabase(dir.Sub("db"));
    probes = dir.Sub("p.csv");
    series = dir.Sub("s.csv");
    const auto r = RunDeckwake("export timeseries " + db + " --wind-kt 50 --beta-deg 0 --region=-12:-6,0:6,-8:-2 --duration 64 --probes-out " +
                               probes + " --series-out " + series);
    EXPECT_EQ(r.exit_code, 0) << r.output;
  }
};

TEST(ImportCommand, ExportThenImportMakesADatabaseThatLoads) {
  Exported e;
  const io::CsvTable probes = io::ReadCsvTable(e.probes, {"probe", "x_m", "y_m", "z_m"});
  EXPECT_EQ(probes.row_count(), 8u);
  const io::CsvTable series = io::ReadCsvTable(e.series);
  EXPECT_EQ(series.columns.size(), 1u + 8 * 3);
  EXPECT_EQ(series.row_count(), 513u);
  const auto r = RunDeckwake("import timeseries --probes " + e.probes + " --series " + e.series +
                             " --free-stream-mps 25.7222 --wind-kt 50 --beta-deg 0 --ship " + e.db + " --segment 64 --out " + e.dir.Sub("new"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("configuration v50_b0"), std::string::npos) << r.output;
  const auto check = RunDeckwake("db check " + e.dir.Sub("new"));
  EXPECT_EQ(check.exit_code, 0) << check.output;
  const nlohmann::json ship = nlohmann::json::parse(testing::ReadFile(e.dir.Sub("new/ship.json")));
  EXPECT_EQ(ship["format_version"], 2);
  EXPECT_EQ(ship["synthetic"], false);
  EXPECT_EQ(ship["configurations"][0]["fits_json"], "fits_v50_b0.json");
  // A ship description file instead of a database: S axes, its own boundary layer.
  testing::WriteFile(e.dir.Sub("bl.csv"), "h_m,f,Iu,Iv,Iw,Lu_m,Lv_m,Lw_m\n10,1,0.1,0.08,0.05,25,8,4\n");
  nlohmann::json description = nlohmann::json::parse(testing::ReadFile(e.db + "/ship.json"));
  nlohmann::json d = {{"format", "deckwake-ship-description"}, {"name", "box ship"}, {"geometry", description["geometry"]},
                      {"reference_height_m", 10}, {"faces", description["faces"]}, {"boundary_layer_csv", "bl.csv"}};
  testing::WriteFile(e.dir.Sub("ship.json"), d.dump());
  const auto r2 = RunDeckwake("import timeseries --probes " + e.probes + " --series " + e.series +
                              " --free-stream-mps 25.7222 --wind-kt 50 --beta-deg 0 --ship " + e.dir.Sub("ship.json") + " --segment 64 --out " +
                              e.dir.Sub("described"));
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  const airwake::ShipDatabase loaded = airwake::LoadShipDatabase(e.dir.Sub("described"));
  EXPECT_EQ(loaded.name, "box ship");
  EXPECT_EQ(loaded.data_axes.Spec()[0], "+x_S");
}

TEST(ImportCommand, MalformedRecordsAreRefusedWithFileAndLineAndNothingIsWritten) {
  Exported e;
  const std::string probes = testing::ReadFile(e.probes), series = testing::ReadFile(e.series);
  const std::string first_probe = probes.substr(probes.find('\n') + 1, probes.find(',', probes.find('\n')) - probes.find('\n') - 1);
  struct Case {
    std::string probes, series, expected;
  };
  std::string duplicate = probes + first_probe + ",0,0,0\n";
  std::string no_w = series;
  no_w.replace(no_w.find(",w_" + first_probe), 3 + first_probe.size(), ",x_" + first_probe);
  const Case cases[] = {{duplicate, series, "bad_p.csv:10:1 (probe)"},
                        {probes, no_w, "must be u_<probe>, v_<probe> or w_<probe>"}};
  for (const Case& c : cases) {
    testing::WriteFile(e.dir.Sub("bad_p.csv"), c.probes);
    testing::WriteFile(e.dir.Sub("bad_s.csv"), c.series);
    const auto r = RunDeckwake("import timeseries --probes " + e.dir.Sub("bad_p.csv") + " --series " + e.dir.Sub("bad_s.csv") +
                               " --free-stream-mps 25 --wind-kt 50 --beta-deg 0 --ship " + e.db + " --out " + e.dir.Sub("x"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(e.dir.Sub("x")));
  }
  // An output inside the --from database, and the --from database's grid differing from the records'.
  const std::string common = " --probes " + e.probes + " --series " + e.series + " --free-stream-mps 25 --wind-kt 40 --beta-deg 0 --from " + e.db;
  const auto inside = RunDeckwake("import timeseries" + common + " --out " + e.db + "/new");
  EXPECT_EQ(inside.exit_code, 1);
  EXPECT_NE(inside.output.find("inside the input folder"), std::string::npos) << inside.output;
  const auto grid = RunDeckwake("import timeseries" + common + " --out " + e.dir.Sub("y"));
  EXPECT_EQ(grid.exit_code, 1);
  EXPECT_NE(grid.output.find("must be the --from database's grid"), std::string::npos) << grid.output;
}

TEST(ImportCommand, OpenFoamProbesBecomeAConfiguration) {
  // A case whose probes sit on a 2 x 2 x 2 grid of the test database's cell, written as OpenFOAM's
  // probes function object writes them; velocities a mean plus a fixed pseudo-random sequence.
  testing::TemporaryDirectory dir;
  const std::string db = testing::WriteTestDatabase(dir.Sub("db"));
  std::filesystem::create_directories(dir.Sub("case/postProcessing/probes/0"));
  std::string text;
  int probe = 0;
  for (double x : {-12.0, -6.0})
    for (double y : {0.0, 6.0})
      for (double z : {-8.0, -2.0}) text += "# Probe " + std::to_string(probe++) + " (" + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + ")\n";
  text += "#           Probe             0             1\n#            Time\n";
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5;
  };
  for (int k = 1; k <= 512; ++k) {
    text += std::to_string(k * 0.125);
    for (int p = 0; p < 8; ++p) text += " (" + std::to_string(-20 + next()) + " " + std::to_string(next()) + " " + std::to_string(1 + next()) + ")";
    text += "\n";
  }
  testing::WriteFile(dir.Sub("case/postProcessing/probes/0/U"), text);
  const auto r = RunDeckwake("import openfoam " + dir.Sub("case") + " --free-stream-mps 20 --wind-kt 40 --beta-deg 0 --ship " + db +
                             " --segment 64 --out " + dir.Sub("case/db"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("8 probes x 512 samples"), std::string::npos) << r.output;
  const airwake::ShipDatabase loaded = airwake::LoadShipDatabase(dir.Sub("case/db"));
  ASSERT_EQ(loaded.configurations.size(), 1u);
  // The mean of u is about -20 m/s over U = 20 m/s, along S x.
  EXPECT_NEAR(loaded.configurations[0].mean_ratio_S[0].x, -1.0, 0.01);
}

}  // namespace
}  // namespace deckwake
