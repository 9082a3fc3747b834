// The OpenFOAM probes reader on files laid out as OpenFOAM's `probes` function object writes them
// (`# Probe <i> (<x> <y> <z>)` lines, the `#  Probe  0 1 ...` and `#  Time` headers, rows of a time and
// one vector per probe), with a restart folder that re-writes an overlap.
#include "studies/fit/openfoam_probes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/core/input_error.h"
#include "tests/support/temporary_directory.h"

namespace deckwake::fit {
namespace {

// Two probes at (1, 2, 3) and (4, 5, 6); u = 10 + t, v = probe, w = -t; rows every 0.1 s from t0 to t1.
std::string ProbeFile(double t0, double t1, bool not_found = false) {
  std::string s = "# Probe 0 (1 2 3)\n# Probe 1 (4 5 6)";
  if (not_found) s += "  # Not Found";
  s += "\n#           Probe             0             1\n#            Time\n";
  char line[200];
  for (int k = static_cast<int>(std::lround(t0 * 10)); k <= static_cast<int>(std::lround(t1 * 10)); ++k) {
    const double t = k / 10.0;
    std::snprintf(line, sizeof line, "%12g   (%g %g %g)   (%g %g %g)\n", t, 10 + t, 0.0, -t, 10 + t, 1.0, -t);
    s += line;
  }
  return s;
}

void WriteCase(const testing::TemporaryDirectory& dir, const std::string& folder, const std::string& text) {
  std::filesystem::create_directories(dir.Sub("case/postProcessing/probes/" + folder));
  testing::WriteFile(dir.Sub("case/postProcessing/probes/" + folder + "/U"), text);
}

const frames::DataAxes kIdentity = frames::DataAxes::FromSpec({"+x_S", "+y_S", "+z_S"}, {0, 0, 0}, "test");

TEST(OpenFoamProbes, RestartsAreStitchedInTimeOrder) {
  testing::TemporaryDirectory dir;
  WriteCase(dir, "0", ProbeFile(0.1, 2.0));
  WriteCase(dir, "1.5", ProbeFile(1.6, 4.0));  // a restart from 1.5 s re-writes 1.6 .. 2.0
  const ProbeRecords r = ReadOpenFoamProbes(dir.Sub("case"), "probes", kIdentity);
  ASSERT_EQ(r.probe.size(), 2u);
  EXPECT_EQ(r.position_S_m[1], (Vec3d{4, 5, 6}));
  ASSERT_EQ(r.sample_count(), 40u);  // 0.1 .. 4.0
  EXPECT_NEAR(r.time_step_s, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(r.velocity_mps[1][1][7], 1.0);
  EXPECT_NEAR(r.velocity_mps[0][0][39], 14.0, 1e-12);
  // Case axes X aft, Z up: positions and velocities change sign on those axes.
  const ProbeRecords flipped = ReadOpenFoamProbes(dir.Sub("case"), "probes", frames::DataAxes::FromSpec({"-x_S", "+y_S", "-z_S"}, {0, 0, 0}, "t"));
  EXPECT_EQ(flipped.position_S_m[0], (Vec3d{-1, 2, -3}));
  EXPECT_NEAR(flipped.velocity_mps[0][0][0], -10.1, 1e-12);
}

TEST(OpenFoamProbes, NonUniformSamplingAndMissingProbesAreRefused) {
  testing::TemporaryDirectory dir;
  WriteCase(dir, "0", ProbeFile(0.1, 2.0));
  WriteCase(dir, "2.05", ProbeFile(2.15, 3.0));  // a restart that shifts the sampling by half a step
  try {
    ReadOpenFoamProbes(dir.Sub("case"), "probes", kIdentity);
    FAIL() << "non-uniform sampling accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2.05/U:5"), std::string::npos) << e.what();  // its first row
    EXPECT_NE(std::string(e.what()).find("uniform"), std::string::npos) << e.what();
  }
  testing::TemporaryDirectory other;
  WriteCase(other, "0", ProbeFile(0.1, 2.0, true));
  try {
    ReadOpenFoamProbes(other.Sub("case"), "probes", kIdentity);
    FAIL() << "a probe outside the mesh accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("U:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadOpenFoamProbes(other.Sub("nowhere"), "probes", kIdentity), InputError);
}

TEST(OpenFoamProbes, AProbeDeclaredAfterTheRecordsBeganIsRefused) {
  // Found by the fuzzer (tests/fuzz/corpus/openfoam_probes/probe_after_rows_U): the rows before a
  // late '# Probe 1' line hold one probe's vector, and reading them for two ran past their end.
  testing::TemporaryDirectory dir;
  std::string text = "# Probe 0 (1 2 3)\n";
  for (int k = 0; k < 20; ++k) text += std::to_string(k / 10.0) + " (10 0 0)\n";
  text += "# Probe 1 (4 5 6)\n";
  WriteCase(dir, "0", text);
  try {
    ReadOpenFoamProbes(dir.Sub("case"), "probes", kIdentity);
    FAIL() << "a late probe accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0/U:22"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("after the first data row"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace deckwake::fit
