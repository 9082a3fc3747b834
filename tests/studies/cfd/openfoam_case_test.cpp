// The OpenFOAM case writer (studies/cfd/openfoam_case.h): the inflow's boundary layer, the roles of
// the box's sides for each wind angle, the time step and the probed window, and reproducibility.
#include "studies/cfd/openfoam_case.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "engine/airwake/database_io.h"
#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "tests/support/temporary_directory.h"

namespace deckwake::cfd {
namespace {

namespace fs = std::filesystem;
const std::string kShape = std::string(DECKWAKE_SOURCE_DIR) + "/studies/ship_shapes/la_fayette_box.json";

TEST(MarineBoundaryLayer, CharnockAt50KtMatchesTheFactsTableAndTheProfileMeetsItsReference) {
  // shared/data/airwake_facts.md: 50 kt, u* ~1.17 m/s, z0 ~1.5e-3 m (Charnock, alpha 0.011; its
  // kappa is 0.40, OpenFOAM's 0.41: u* scales with kappa, z0 with its square).
  const double u = units::KnotsToMps(50);
  const MarineBoundaryLayer abl = CharnockBoundaryLayer(u, 10);
  EXPECT_NEAR(abl.u_star_mps, 1.17 * 0.41 / 0.40, 0.03);
  EXPECT_NEAR(abl.z0_m, 1.5e-3 * std::pow(0.41 / 0.40, 2), 0.15e-3);
  EXPECT_NEAR(abl.speed_mps(10), u, 1e-9 * u);                      // the profile meets U at the reference height
  EXPECT_NEAR(abl.z0_m, 0.011 * abl.u_star_mps * abl.u_star_mps / 9.80665, 1e-12);  // and Charnock's relation
  // omega = epsilon / (C_mu k), epsilon = u*^3 / (kappa (z + z0)), k = u*^2 / sqrt(C_mu).
  const double z = 7.0, eps = std::pow(abl.u_star_mps, 3) / (abl.kappa * (z + abl.z0_m));
  EXPECT_NEAR(abl.omega_per_s(z), eps / (abl.c_mu * abl.k_m2ps2()), 1e-12 * abl.omega_per_s(z));
}

std::string PatchType(const std::string& field_file, const std::string& patch) {
  const std::size_t at = field_file.find("    " + patch + "\n");
  if (at == std::string::npos) return "";
  const std::size_t type = field_file.find("type", at);
  const std::size_t start = field_file.find_first_not_of(' ', type + 4), end = field_file.find(';', type);
  return field_file.substr(start, end - start);
}

struct Written {
  testing::TemporaryDirectory dir;
  CaseRecord record;
  explicit Written(double beta_deg, double wind_kt = 40) {
    CaseSpec spec;
    spec.wind_kt = wind_kt;
    spec.beta_deg = beta_deg;
    spec.mesh.fine_spacing_m = 2;
    record = WriteOpenFoamCase(ReadShipShape(kShape), spec, dir.Sub("case"));
  }
  std::string File(const std::string& path) const { return testing::ReadFile(dir.Sub("case/" + path)); }
};

TEST(OpenFoamCase, EachSideIsAnInletAnOutletOrASlipPlaneByTheWindAcrossIt) {
  struct Expect {
    double beta;
    const char *front, *back, *port, *starboard;
  };
  const char* in = "atmBoundaryLayerInletVelocity";
  for (const Expect& e : {Expect{0, in, "inletOutlet", "slip", "slip"}, Expect{15, in, "inletOutlet", in, "inletOutlet"},
                          Expect{-15, in, "inletOutlet", "inletOutlet", in}, Expect{180, "inletOutlet", in, "slip", "slip"},
                          Expect{90, "slip", "slip", in, "inletOutlet"}}) {
    const Written w(e.beta);
    for (const char* stage : {"rans", "ddes"}) {
      const std::string u = w.File(std::string(stage) + "/0/U");
      EXPECT_EQ(PatchType(u, "front"), e.front) << e.beta;
      EXPECT_EQ(PatchType(u, "back"), e.back) << e.beta;
      EXPECT_EQ(PatchType(u, "port"), e.port) << e.beta;
      EXPECT_EQ(PatchType(u, "starboard"), e.starboard) << e.beta;
      EXPECT_EQ(PatchType(u, "ship"), "noSlip");
      EXPECT_EQ(PatchType(w.File(std::string(stage) + "/0/nut"), "sea"), "nutkAtmRoughWallFunction");
      // omega is mapped onto each inlet from the boundary layer's points.
      for (const char* side : {"front", "back", "port", "starboard"}) {
        const bool inlet = PatchType(u, side) == in;
        EXPECT_EQ(PatchType(w.File(std::string(stage) + "/0/omega"), side) == "timeVaryingMappedFixedValue", inlet) << side;
        EXPECT_EQ(fs::exists(w.dir.Sub("case/" + std::string(stage) + "/constant/boundaryData/" + side + "/0/omega")), inlet) << side;
      }
    }
    // The air turns with beta: u_C = V cos beta, v_C = V sin beta (x_C aft, y_C starboard; a port wind blows to starboard).
    const std::string u = w.File("rans/0/U");
    const std::size_t flow = u.find("flowDir");
    if (flow != std::string::npos) {
      double dx = 0, dy = 0;
      std::sscanf(u.c_str() + u.find('(', flow), "(%lf %lf", &dx, &dy);
      EXPECT_NEAR(dx, std::cos(units::DegToRad(e.beta)), 1e-9);
      EXPECT_NEAR(dy, std::sin(units::DegToRad(e.beta)), 1e-9);
    }
  }
}

TEST(OpenFoamCase, TheTimeStepDividesTheProbeIntervalAtCourant15AndTheProbesStartAfterTheWashout) {
  const Written w(15);
  const CaseRecord& r = w.record;
  const double steps = r.probe_interval_s / r.time_step_s;
  EXPECT_NEAR(steps, std::round(steps), 1e-9);
  EXPECT_NEAR(r.probe_interval_s, 1.0 / 16, 1e-15);
  // Courant number at the fine cells (2 m) at 1.3 V, at most 1.5.
  EXPECT_LE(1.3 * r.free_stream_mps * r.time_step_s / 2.0, 1.5 + 1e-12);
  EXPECT_GT(1.3 * r.free_stream_mps * r.time_step_s / 2.0, 1.5 / 2);  // and not needlessly small
  // Wash-out: at least 3 flow-throughs along the wind; then at least 60 s probed; the end a restart write.
  EXPECT_GE(r.washout_s, 3 * r.details["time"]["flow_through_s"].get<double>());
  EXPECT_GE(r.end_time_s - r.washout_s, 60.0);
  EXPECT_NEAR(std::fmod(r.end_time_s, r.restart_interval_s), 0.0, 1e-9);
  EXPECT_EQ(r.case_axes[0], "-x_S");
  EXPECT_EQ(r.case_origin_in_S_m[2], 8.0);
  // The probes: one per node of the shape's grid, first node (-x_S, y_S, deck + height) in C.
  const std::string control = w.File("ddes/system/controlDict");
  EXPECT_NE(control.find("(20 -10 10.4)"), std::string::npos);
  std::size_t probes = 0;
  const std::size_t first = control.find("probeLocations"), last = control.find(");", first);
  for (std::size_t at = control.find("            (", first); at < last; at = control.find("            (", at + 1)) ++probes;
  EXPECT_EQ(probes, 11u * 9u * 8u);
  EXPECT_NE(control.find("timeStart       " + std::to_string(static_cast<int>(r.washout_s))), std::string::npos);
}

// The ship description beside the case: the shape's geometry, the synthetic frigate's volume rules,
// as shipped, and the inflow's mean profile with no turbulence (the inlet is steady).
TEST(OpenFoamCase, ItsShipDescriptionHasTheShapesGeometryAndTheInflowsSteadyProfile) {
  const Written w(0, 50);
  const airwake::ShipDatabase d = airwake::LoadShipDescription(w.dir.Sub("case/ship_description.json"));
  const ShipShape shape = ReadShipShape(kShape);
  const airwake::ShipGeometry g = shape.DatabaseGeometry();
  EXPECT_EQ(d.geometry.length_m, g.length_m);
  EXPECT_EQ(d.geometry.beam_m, g.beam_m);
  EXPECT_EQ(d.geometry.hangar_height_m, g.hangar_height_m);
  EXPECT_EQ(d.geometry.hangar_width_m, g.hangar_width_m);
  EXPECT_EQ(d.geometry.deck_length_m, g.deck_length_m);
  EXPECT_EQ(d.geometry.deck_height_m, g.deck_height_m);
  EXPECT_EQ(d.geometry.hangar_face_x_m, g.hangar_face_x_m);
  EXPECT_EQ(d.geometry.reference_point, g.reference_point);
  const airwake::ShipDatabase synthetic =
      airwake::LoadShipDatabase(std::string(DECKWAKE_SOURCE_DIR) + "/studies/ships/la_fayette_synthetic");
  for (int f = 0; f < 6; ++f) {
    EXPECT_EQ(d.faces[f].held, synthetic.faces[f].held) << airwake::kFaceNames[f];
    EXPECT_EQ(d.faces[f].transition_m, synthetic.faces[f].transition_m) << airwake::kFaceNames[f];
  }
  EXPECT_EQ(d.validity.mirror_symmetric, synthetic.validity.mirror_symmetric);
  EXPECT_EQ(d.validity.max_interpolation_gap_deg, synthetic.validity.max_interpolation_gap_deg);
  EXPECT_EQ(d.validity.speed_similarity, synthetic.validity.speed_similarity);
  const MarineBoundaryLayer abl = CharnockBoundaryLayer(units::KnotsToMps(50), 10);
  ASSERT_FALSE(d.boundary_layer.rows().empty());
  for (const airwake::BoundaryLayerRow& row : d.boundary_layer.rows()) {
    EXPECT_EQ(row.intensity, (std::array<double, 3>{0.0, 0.0, 0.0})) << row.height_m;
    // Written with 6 significant digits.
    EXPECT_NEAR(row.speed_ratio, abl.speed_mps(row.height_m) / abl.speed_mps(10), 5e-6 * row.speed_ratio) << row.height_m;
  }
  EXPECT_NEAR(d.boundary_layer.SpeedRatio(10), 1.0, 5e-6);
}

TEST(OpenFoamCase, TheSameInputsWriteTheSameCaseByteForByte) {
  const Written a(15), b(15);
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a.dir.Sub("case"))) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), a.dir.Sub("case"));
    EXPECT_EQ(testing::ReadFile(entry.path().string()), b.File(relative.string())) << relative;
    ++files;
  }
  EXPECT_GE(files, 25u);
}

TEST(OpenFoamCase, OptionsOutOfRangeAreRefusedAndNothingIsWritten) {
  const ShipShape shape = ReadShipShape(kShape);
  testing::TemporaryDirectory dir;
  struct Bad {
    std::function<void(CaseSpec&)> edit;
    const char* option;
  };
  for (const Bad& b : std::vector<Bad>{{[](CaseSpec& s) { s.wind_kt = 0; }, "--wind-kt"},
                                       {[](CaseSpec& s) { s.wind_kt = 151; }, "--wind-kt"},
                                       {[](CaseSpec& s) { s.mesh.fine_spacing_m = 7; }, "--fine-spacing-m"},
                                       {[](CaseSpec& s) { s.mesh.growth = 1; }, "--growth"},
                                       {[](CaseSpec& s) { s.processes = 0; }, "--processes"},
                                       {[](CaseSpec& s) { s.courant = NAN; }, "--courant"},
                                       {[](CaseSpec& s) { s.averaging_s = 0; }, "--averaging-s"}}) {
    CaseSpec spec;
    spec.wind_kt = 40;
    b.edit(spec);
    try {
      WriteOpenFoamCase(shape, spec, dir.Sub("case"));
      ADD_FAILURE() << b.option << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), b.option);
    }
    EXPECT_FALSE(fs::exists(dir.Sub("case")));
  }
}

}  // namespace
}  // namespace deckwake::cfd
