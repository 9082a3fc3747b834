// `deckwake cfd case`, `deckwake cfd run` and `deckwake import openfoam` end to end with the real
// OpenFOAM (Debian's openfoam, installed by .ci/install-packages): a tiny mesh of the La Fayette box
// shape is meshed (blockMesh, checkMesh), solved for a few RANS iterations and a few seconds of DDES
// in two runs (the second resumes and extends the first), and its probes imported into a database.
// Built only where CMake found OpenFOAM (tests/CMakeLists.txt says so when it does not).
#ifdef DECKWAKE_OPENFOAM_BASHRC
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/airwake/airwake_model.h"
#include "engine/airwake/database_io.h"
#include "engine/core/units.h"
#include "tests/support/deckwake_process.h"
#include "tests/support/temporary_directory.h"

namespace deckwake {
namespace {

namespace fs = std::filesystem;
using testing::RunDeckwake;

const std::string kShape = std::string(DECKWAKE_SOURCE_DIR) + "/studies/ship_shapes/la_fayette_box.json";

TEST(CfdCommand, ATinyCaseIsMeshedSolvedResumedAndImportedIntoADatabaseThatLoads) {
  testing::TemporaryDirectory dir;
  const std::string c = dir.Sub("case"), db = dir.Sub("db");
  auto r = RunDeckwake("cfd case " + kShape + " --wind-kt 40 --beta-deg 15 --out " + c +
                       " --fine-spacing-m 3 --max-spacing-m 25 --growth 1.5 --rans-iterations 5 --washout-flow-throughs 0"
                       " --averaging-s 2 --probe-rate-hz 8");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunDeckwake("cfd run " + c + " --openfoam-bashrc " DECKWAKE_OPENFOAM_BASHRC);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("check: done"), std::string::npos) << r.output;  // checkMesh found no failed check
  EXPECT_NE(r.output.find("complete"), std::string::npos) << r.output;
  // A second run without --resume is refused; with it, a later end time extends the DDES from its
  // last write (t = 2 s), which starts a second probes folder.
  r = RunDeckwake("cfd run " + c);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  r = RunDeckwake("cfd run " + c + " --resume --end-time-s 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rans: done before"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(c + "/ddes/postProcessing/probes/0/U"));
  EXPECT_TRUE(fs::exists(c + "/ddes/postProcessing/probes/2/U"));

  // The import reads V, beta, U, the axes and the ship from the case; explicit values that differ are refused.
  r = RunDeckwake("import openfoam " + c + " --wind-kt 50 --out " + db);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("differs from the case record"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(db));
  r = RunDeckwake("import openfoam " + c + " --segment 16 --out " + db);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // 4 s at 8 Hz, stitched across the restart: 32 samples, none twice.
  EXPECT_NE(r.output.find("792 probes x 32 samples"), std::string::npos) << r.output;
  EXPECT_EQ(RunDeckwake("db check " + db).exit_code, 0);
  const nlohmann::json ship = nlohmann::json::parse(testing::ReadFile(db + "/ship.json"));
  EXPECT_EQ(ship["synthetic"], false);
  EXPECT_EQ(ship["format_version"], 2);
  const nlohmann::json& p = ship["configurations"][0]["provenance"];
  EXPECT_NE(p["solver_build"].get<std::string>().find("OPENFOAM=1912"), std::string::npos) << p.dump();
  EXPECT_EQ(p["import_samples"], 32);
  EXPECT_EQ(p["mesh_cells"], 12104);  // the mesh the case printed
  EXPECT_EQ(ship["configurations"][0]["wind_kt"], 40.0);
  EXPECT_EQ(ship["configurations"][0]["beta_deg"], 15.0);

  // The records at half the rate (what a shipped database keeps): every other sample, importable.
  r = RunDeckwake("cfd probes " + c + " --rate-hz 3 --out " + dir.Sub("bad"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("must divide the case's probe rate (8 Hz)"), std::string::npos) << r.output;
  r = RunDeckwake("cfd probes " + c + " --rate-hz 4 --out " + dir.Sub("half"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunDeckwake("import openfoam " + dir.Sub("half") + " --segment 16 --out " + dir.Sub("half_db"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("792 probes x 16 samples"), std::string::npos) << r.output;
  const nlohmann::json half = nlohmann::json::parse(testing::ReadFile(dir.Sub("half_db") + "/ship.json"));
  EXPECT_EQ(half["configurations"][0]["provenance"]["probes_decimated_from_interval_s"], 0.125);
  EXPECT_EQ(half["configurations"][0]["provenance"]["probe_interval_s"], 0.25);
  // The rewritten case record reads as the case's did, fields in their order, the decimation added.
  const auto keys_of = [](const nlohmann::ordered_json& j) {
    std::vector<std::string> keys;
    for (const auto& [key, value] : j.items())
      if (key != "probes_decimated") keys.push_back(key);
    return keys;
  };
  const auto case_record = nlohmann::ordered_json::parse(testing::ReadFile(c + "/deckwake_case.json"));
  const auto half_record = nlohmann::ordered_json::parse(testing::ReadFile(dir.Sub("half") + "/deckwake_case.json"));
  EXPECT_EQ(keys_of(half_record), keys_of(case_record));
  EXPECT_EQ(half_record["mesh"].dump(), case_record["mesh"].dump());
  EXPECT_TRUE(half_record.contains("probes_decimated"));
  // The records keep the DDES log's set-up: the solver's build and the LES delta as the solver read it.
  const std::string set_up = testing::ReadFile(dir.Sub("half") + "/logs/ddes.log");
  EXPECT_NE(set_up.find("\nBuild  : OPENFOAM="), std::string::npos) << set_up;
  EXPECT_NE(set_up.find("\nSelecting LES delta type maxDeltaxyz\n"), std::string::npos) << set_up;
  EXPECT_EQ(set_up.size() - set_up.rfind("\nStarting time loop\n"), std::string("\nStarting time loop\n").size()) << set_up;

  // The inflow is steady, so the database's boundary layer has no turbulence: the wake's PSDs fall
  // continuously to zero across each open face's transition (no jump at the face).
  const airwake::ShipDatabase loaded = airwake::LoadShipDatabase(db);
  const airwake::AirwakeModel model(loaded);
  const ship::ShipPose still = ship::ShipPose::AtRest(loaded.geometry.deck_height_m);
  const airwake::WakeState s = model.Resolve({units::KnotsToMps(40), units::DegToRad(15), 0.0}, still);
  const auto psd_at = [&](const Vec3d& p) {
    const std::vector<double> f{0.5};
    std::vector<double> out(1);
    model.PsdComponent(s, p, model.Stencil(p), still, 0, f, out);
    return out[0];
  };
  const double top = loaded.grid.lower_corner().z;  // z_S is down: the top face is the smallest z
  const double port = loaded.grid.lower_corner().y;
  for (const Vec3d& face : {Vec3d{0.0, 0.0, top}, Vec3d{0.0, port, -4.4}}) {
    const Vec3d out_normal = face.z == top ? Vec3d{0, 0, -1} : Vec3d{0, -1, 0};
    const double inside = psd_at(face - out_normal * 1e-4), outside = psd_at(face + out_normal * 1e-4);
    EXPECT_GT(inside, 0.0);
    EXPECT_NEAR(outside, inside, 1e-3 * inside) << "a jump across the face at " << face.x << "," << face.y << "," << face.z;
    const double width = face.z == top ? 10.0 : 8.0;  // the case's ship description: top 10 m, sides 8 m
    EXPECT_LT(psd_at(face + out_normal * (0.5 * width)), inside);
    EXPECT_EQ(psd_at(face + out_normal * (width + 0.5)), 0.0);  // the atmosphere alone: no turbulence
  }
}

// Whether any process still works inside `folder` (its working directory there): an orphaned solver.
bool AnyProcessWorksIn(const std::string& folder) {
  const std::string root = fs::canonical(folder).string();
  for (const auto& e : fs::directory_iterator("/proc")) {
    std::error_code ec;
    const fs::path cwd = fs::read_symlink(e.path() / "cwd", ec);
    if (!ec && cwd.string().rfind(root, 0) == 0) return true;
  }
  return false;
}

TEST(CfdCommand, ASigtermStopsTheSolverWithItAndTheRunResumes) {
  // A batch system's SIGTERM to deckwake alone: forwarded to the solver's process group (mpirun and
  // its ranks), exit 143 with the resume command, no solver left running; the resume completes.
  testing::TemporaryDirectory dir;
  const std::string c = dir.Sub("case");
  auto r = RunDeckwake("cfd case " + kShape + " --wind-kt 40 --beta-deg 0 --out " + c +
                       " --fine-spacing-m 3 --max-spacing-m 25 --growth 1.5 --rans-iterations 5 --washout-flow-throughs 0"
                       " --averaging-s 6 --probe-rate-hz 8");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const pid_t pid = testing::SpawnDeckwake({"cfd", "run", c}, dir.Sub("run.log"));
  ASSERT_GT(pid, 0);
  // Until the DDES has taken a few steps.
  for (int i = 0; i < 6000 * testing::kBuildSlowdown; ++i) {
    if (testing::ReadFile(c + "/logs/ddes.log").find("\nTime = 1\n") != std::string::npos) break;
    ::usleep(10000);
  }
  ASSERT_NE(testing::ReadFile(c + "/logs/ddes.log").find("\nTime = 1\n"), std::string::npos) << testing::ReadFile(dir.Sub("run.log"));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "deckwake was killed instead of stopping";
  EXPECT_EQ(WEXITSTATUS(status), 143);
  const std::string log = testing::ReadFile(dir.Sub("run.log"));
  EXPECT_NE(log.find("stopped in stage ddes; continue with: deckwake cfd run " + c + " --resume"), std::string::npos) << log;
  ::usleep(500000);
  EXPECT_FALSE(AnyProcessWorksIn(c)) << "a solver was left running";
  r = RunDeckwake("cfd run " + c + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("map: done before"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace deckwake
#endif  // DECKWAKE_OPENFOAM_BASHRC
