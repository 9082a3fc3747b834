// The shipped computed database (studies/ships/la_fayette_cfd) is exactly what `deckwake import
// openfoam` makes of the probe records it ships with (studies/cfd_records/la_fayette_box_v50_b0 and
// _v50_b15, each DDES's probes at 8 Hz, `deckwake cfd probes`): the 0 deg case imported, the 15 deg
// case added to it with --from. Nothing in it was edited by hand.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tests/support/deckwake_process.h"
#include "tests/support/temporary_directory.h"

namespace deckwake {
namespace {

namespace fs = std::filesystem;

TEST(ShippedCfdDatabase, IsTheImportOfItsShippedProbeRecordsByteForByte) {
  const std::string source = DECKWAKE_SOURCE_DIR;
  const std::string shipped = source + "/studies/ships/la_fayette_cfd";
  testing::TemporaryDirectory dir;
  const std::string records = source + "/studies/cfd_records/la_fayette_box_v50_";
  const auto head_wind = testing::RunDeckwake("import openfoam " + records + "b0 --out " + dir.Sub("head_wind"));
  ASSERT_EQ(head_wind.exit_code, 0) << head_wind.output;
  const auto r = testing::RunDeckwake("import openfoam " + records + "b15 --from " + dir.Sub("head_wind") + " --out " + dir.Sub("db"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::set<std::string> made, kept;
  for (const auto& e : fs::directory_iterator(dir.Sub("db"))) made.insert(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(shipped)) kept.insert(e.path().filename().string());
  EXPECT_EQ(made, kept);
  for (const std::string& file : kept)
    EXPECT_TRUE(testing::ReadFile(dir.Sub("db/" + file)) == testing::ReadFile(shipped + "/" + file)) << file << " differs";
  // It says what it is: computed, at 50 kt from 0 and 15 deg, each with at least 60 s averaged
  // after at least 3 flow-throughs.
  const nlohmann::json ship = nlohmann::json::parse(testing::ReadFile(shipped + "/ship.json"));
  EXPECT_EQ(ship["synthetic"], false);
  ASSERT_EQ(ship["configurations"].size(), 2u);
  for (int c = 0; c < 2; ++c) {
    const nlohmann::json& config = ship["configurations"][c];
    EXPECT_EQ(config["wind_kt"], 50.0);
    EXPECT_EQ(config["beta_deg"], 15.0 * c);
    const nlohmann::json& p = config["provenance"];
    EXPECT_GE(p["washout_flow_throughs"].get<double>(), 3.0) << c;
    EXPECT_GE(p["import_record_s"].get<double>(), 60.0) << c;
    EXPECT_EQ(p["import_sample_interval_s"], 0.125) << c;
    // Computed with the standard DDES length scale (the cell width), which an earlier shipped case
    // lacked: the solver's own log of its LES delta and coefficients, kept in the records.
    const std::string set_up = testing::ReadFile(records + (c == 0 ? "b0" : "b15") + "/logs/ddes.log");
    EXPECT_NE(set_up.find("Selecting LES delta type maxDeltaxyz\n"), std::string::npos) << c;
    EXPECT_NE(set_up.find("    maxDeltaxyzCoeffs\n    {\n        deltaCoeff      2;\n    }\n"), std::string::npos) << c << set_up;
  }
}

}  // namespace
}  // namespace deckwake
