// Tests engine/rotorcraft/aircraft_io.h: the shipped aircraft files load; bad files are rejected with
// the file, the JSON path, the value and the rule.
#include "engine/rotorcraft/aircraft_io.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "engine/core/units.h"
#include "tests/support/temporary_directory.h"

namespace deckwake::rotorcraft {
namespace {

const std::string kAircraftDir = std::string(DECKWAKE_SOURCE_DIR) + "/studies/aircraft/";

TEST(AircraftIo, ShippedFilesLoad) {
  for (const char* name : {"uh60a", "lynx", "bo105"}) {
    const Aircraft a = LoadAircraft(kAircraftDir + name + ".json");
    EXPECT_FALSE(a.name.empty()) << name;
    EXPECT_GT(a.mass_kg, 1000) << name;
    EXPECT_LT(a.main_rotor.hub_position_m.z, 0) << name;
    EXPECT_LT(a.tail_rotor.hub_position_m.x, 0) << name;
    // The tail rotor must push the tail against the main rotor's torque reaction: a rotor turning
    // counter-clockwise from above yaws the nose right, so the tail is pushed to starboard.
    EXPECT_EQ(a.tail_rotor.thrust_to_starboard, a.main_rotor.counterclockwise_from_above) << name;
  }
  const Aircraft uh60 = LoadAircraft(kAircraftDir + "uh60a.json");
  EXPECT_NEAR(uh60.main_rotor.radius_m, 8.178, 1e-3);  // GenHel R = 26.83 ft
  EXPECT_NEAR(uh60.main_rotor.omega_rad_s, 27.0, 1e-9);
  EXPECT_NEAR(uh60.mass_kg, 7257.5, 0.5);  // 16 000 lb
}

class AircraftIoDefects : public ::testing::Test {
 protected:
  // Loads uh60a.json after `edit`, expecting an InputError whose message contains every needle.
  void Expect(const std::function<void(nlohmann::json&)>& edit, std::vector<std::string> needles) {
    nlohmann::json j = nlohmann::json::parse(testing::ReadFile(kAircraftDir + "uh60a.json"));
    edit(j);
    const std::string path = dir_.Sub("edited.json");
    testing::WriteFile(path, j.dump(1));
    needles.push_back(path);
    try {
      LoadAircraft(path);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      for (const auto& n : needles) EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << n << " in: " << e.what();
    }
  }
  testing::TemporaryDirectory dir_;
};

TEST_F(AircraftIoDefects, NumberWithoutSource) {
  Expect([](nlohmann::json& j) { j["mass"]["mass_kg"]["source"] = " "; }, {"/mass/mass_kg/source", "source"});
}
TEST_F(AircraftIoDefects, BareNumberInsteadOfSourcedValue) {
  Expect([](nlohmann::json& j) { j["main_rotor"]["radius_m"] = 8.178; }, {"/main_rotor/radius_m", "JSON object"});
}
TEST_F(AircraftIoDefects, OutOfRange) {
  Expect([](nlohmann::json& j) { j["main_rotor"]["tip_loss_factor"]["value"] = 1.2; }, {"/tip_loss_factor/value", "1.2", "must lie in"});
}
TEST_F(AircraftIoDefects, UnknownRotation) {
  Expect([](nlohmann::json& j) { j["main_rotor"]["rotation"] = "anticlockwise"; }, {"/main_rotor/rotation", "anticlockwise"});
}
TEST_F(AircraftIoDefects, UnknownKeyInAUnitlessSpelling) {
  Expect([](nlohmann::json& j) { j["main_rotor"]["radius"] = j["main_rotor"]["radius_m"]; }, {"/main_rotor/radius", "not a known field"});
}
TEST_F(AircraftIoDefects, TableNotCoveringTheRange) {
  Expect([](nlohmann::json& j) {
    auto& t = j["fuselage"]["alpha_table"];
    for (const char* c : {"alpha_deg", "D_m2", "L_m2", "M_m3"}) t[c]["value"].erase(t[c]["value"].begin());
  }, {"/alpha_table/alpha_deg", "-90 .. 90"});
}
TEST_F(AircraftIoDefects, TailRotorRotationIsRequired) {
  Expect([](nlohmann::json& j) { j["tail_rotor"].erase("rotation"); }, {"/tail_rotor/rotation", "required"});
}
TEST_F(AircraftIoDefects, ControlTravelReversed) {
  Expect([](nlohmann::json& j) { j["controls"]["pedal_deg"]["value"] = {30, 5}; }, {"/controls/pedal_deg/value", "min < max"});
}
TEST_F(AircraftIoDefects, HubBelowTheCentreOfGravity) {
  Expect([](nlohmann::json& j) { j["main_rotor"]["hub_position_m"]["value"][2] = 0.5; }, {"hub_position_m", "above the CG"});
}
TEST_F(AircraftIoDefects, Delta3WithoutTheFlapInertiaItActsThrough) {
  Expect([](nlohmann::json& j) { j["tail_rotor"].erase("blade_flap_inertia_kgm2"); },
         {"/tail_rotor/blade_flap_inertia_kgm2", "required with a delta3_deg"});
}
TEST_F(AircraftIoDefects, MainRotorWithoutItsBladeSection) {
  Expect([](nlohmann::json& j) { j["main_rotor"].erase("airfoil"); }, {"/main_rotor/airfoil", "required"});
}
TEST_F(AircraftIoDefects, MaximumLiftThatVanishesBeforeMachOne) {
  // 1.25 at Mach 0.3 and 0.5 at 0.7: the line reaches -0.06 at Mach 1.
  Expect([](nlohmann::json& j) { j["main_rotor"]["airfoil"]["cl_max_mach_0.7"]["value"] = 0.5; },
         {"/main_rotor/airfoil/cl_max_mach_0.7", "0.5", "Mach 1", ">= 0.1"});
}
TEST_F(AircraftIoDefects, HubDragOutOfRange) {
  Expect([](nlohmann::json& j) { j["main_rotor"]["hub_drag_area_m2"]["value"] = -0.2; }, {"/main_rotor/hub_drag_area_m2/value", "-0.2"});
}
TEST_F(AircraftIoDefects, TeeteringHubWithFourBlades) {
  Expect([](nlohmann::json& j) { j["tail_rotor"]["hub"] = "teetering"; }, {"/tail_rotor/hub", "teetering", "blade_count 2"});
}
TEST_F(AircraftIoDefects, DriveInertiaBelowTheBlades) {
  // UH-60A: N_b (I_beta + 2 e S_beta) = 4 (2050.8 + 2 x 0.381 x 385.7) = 9378.8 kg m^2 of blades.
  Expect([](nlohmann::json& j) { j["main_rotor"]["rotor_polar_inertia_kgm2"]["value"] = 5000; },
         {"/main_rotor/rotor_polar_inertia_kgm2", "5000", "blades' polar inertia"});
}
TEST_F(AircraftIoDefects, AirframeInertiaWithoutTheRotorSpin) {
  // An Izz below the blades' polar inertia cannot be the whole aircraft's (inertia convention).
  Expect([](nlohmann::json& j) { j["mass"]["Izz_kgm2"]["value"] = 9000; }, {"/mass", "Izz 9000", "polar inertia", "rotor included"});
}
TEST_F(AircraftIoDefects, AirframeInertiaWithoutTheBladesFlapInertia) {
  // UH-60A: the blades' flap inertia about the hub's roll axis, N_b (I_beta + e S_beta) / 2 =
  // 2 (2050.8 + 0.381 x 385.7) = 4395.5 kg m^2, leaves nothing of an Ixx of 4000.
  Expect([](nlohmann::json& j) { j["mass"]["Ixx_kgm2"]["value"] = 4000; },
         {"/mass", "Ixx 4000", "flap inertia about the hub's roll and pitch axes (4395.", "rotor included"});
}

}  // namespace
}  // namespace deckwake::rotorcraft

namespace deckwake::rotorcraft {
namespace {

TEST(AircraftMixing, Uh60ReproducesGenHelAndInvertsExactly) {
  const Aircraft a = LoadAircraft(kAircraftDir + "uh60a.json");
  ASSERT_TRUE(a.controls.has_mixing);
  // All sticks at 50 %: GenHel's outputs (reference table) 1.274 lateral cyclic, -2.131 longitudinal,
  // 17.929 collective (+3.064 linear-twist intercept), 14.985 tail-rotor collective (+5 BIASTR).
  const double sticks[4] = {50, 50, 50, 50};
  std::array<double, 4> blade{};
  for (int i = 0; i < 4; ++i) {
    blade[i] = a.controls.mixing_bias_rad[i];
    for (int j = 0; j < 4; ++j) blade[i] += a.controls.mixing_rad_per_pct[i][j] * sticks[j];
  }
  const double expected_deg[4] = {17.929 + 3.064, -2.131, 1.274, 14.985 + 5.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(units::RadToDeg(blade[i]), expected_deg[i], 2e-3) << i;
  // Inversion: the sticks come back exactly.
  const std::array<double, 4> back = SticksFromBladeAngles(a.controls, blade);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(back[j], 50.0, 1e-9) << j;
}

TEST_F(AircraftIoDefects, SingularMixing) {
  Expect([](nlohmann::json& j) {
    auto& m = j["controls"]["mixing_deg_per_pct"]["value"];
    for (int k = 0; k < 4; ++k) m[4 * k] = 0.0;  // the lateral stick moves nothing
  }, {"mixing_deg_per_pct", "singular"});
}

}  // namespace
}  // namespace deckwake::rotorcraft
