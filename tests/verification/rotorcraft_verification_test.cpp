// Verification of the rotorcraft model against published numbers (issue 3): trim and stability
// derivatives of the shipped aircraft against Padfield's Helisim results and NASA TM 85890, as
// transcribed in public repositories (each row names its source). Every row states its tolerance;
// rows marked MISS are where the model is known to disagree: their bound is the disagreement
// measured when they were written (rounded up), so they guard against regressions, and
// docs/rotorcraft_model.md says why they miss. They are not agreements.
//
// Bases (issue 10, "compare like with like"): each derivative row names the linearisation basis it is
// checked on (fits/linearization.h). Helisim and GenHel carry no harmonic-inflow dynamics in their
// derivatives, so their hover rows are checked with lambda_s, lambda_c held at trim: in hover the
// wake-skew coupling of the harmonics vanishes, and what holding them removes is exactly the
// moment-inflow feedback those models lack. In forward flight the harmonics also follow the thrust
// through the wake skew, which the held basis drops: Helisim's forward-flight rows are on the own
// basis of Helisim's formulation (below), whose harmonics follow the thrust alone; GenHel's are
// not checked. The table prints the other basis beside every derivative row.
//
// Physics (issue 10): Helisim has a constant lift slope, no compressibility or stall and no hub drag,
// its rotor feels no yaw rate, and its inflow harmonics follow the thrust through the wake skew with
// no moment feedback, so its rows are checked on those assumptions (OnHelisimAssumptions); flight
// test and GenHel (whose section tables carry Mach number and stall) on the full model. Each row
// prints the other too.
//
// Sources, as the repositories cite them:
//  [P-trim] Padfield, Helicopter Flight Dynamics (1996), figs. 4.6a, 4.10a-d, 4.11: Bo-105 trim vs
//           airspeed, digitised in Musero45/TFG heroes/heroesData/validationData/Bo105/*FlightTest.m.
//  [P-A]    Padfield, Helicopter Flight Dynamics, 2nd ed. (2007), pp. 278-291: Helisim A and B
//           matrices of the Bo-105 and the Lynx, in Musero45/TFG heroes/heroesData/validationData/
//           {Bo105,Lynx}/Helisim*{Stability,Control}Matrices.m (trim attitudes derived from their
//           gravity terms).
//  [TM]     NASA TM 85890, UH-60A hover trim (Table 4) and derivatives (Tables 12-15) at 16 400 lb, as
//           transcribed in SethKitchen/Helicopter crates/validation/UH60_GENHEL_TM85890.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>

#include "engine/core/units.h"
#include "engine/rotorcraft/aircraft_io.h"
#include "engine/rotorcraft/tail_rotor.h"
#include "fits/linearization.h"
#include "fits/trim.h"

namespace deckwake {
namespace {

struct Computed {
  std::map<std::string, double> values;  // trim quantities and derivatives by name
};

// Trim quantities by name, and the derivatives on both bases ("Lp" on the own basis, "held:Lp" with
// the harmonics held).
Computed Compute(const rotorcraft::Aircraft& a, double speed_kt) {
  fits::FlightCondition c;
  c.forward_speed_mps = units::KnotsToMps(speed_kt);
  const fits::TrimResult t = fits::Trim(a, c);
  EXPECT_TRUE(t.converged) << a.name << " " << speed_kt << ": " << t.failure;
  const fits::Linearization L = fits::Linearize(a, c, t);
  Computed out;
  out.values = L.derivatives;
  for (const auto& [name, value] : L.derivatives_harmonics_held) out.values["held:" + name] = value;
  out.values["collective_deg"] = units::RadToDeg(t.controls[0]);
  out.values["pedal_deg"] = units::RadToDeg(t.controls[3]);
  out.values["pitch_deg"] = units::RadToDeg(t.pitch_rad);
  out.values["roll_deg"] = units::RadToDeg(t.roll_rad);
  out.values["power_kw"] = t.engine_power_w / 1000.0;
  return out;
}

rotorcraft::Aircraft Shipped(const std::string& aircraft) {
  return rotorcraft::LoadAircraft(std::string(DECKWAKE_SOURCE_DIR) + "/studies/aircraft/" + aircraft + ".json");
}

// The aircraft on Helisim's assumptions (Padfield ch. 3 and app. 4B): a constant lift slope with
// no compressibility or stall, and no hub drag (its fuselage polynomials are the only parasite
// drag); and a rotor that feels the body's roll and pitch rates only (RotorCouplingTerms): no yaw-rate
// share of the hub roll rate through the shaft tilt (the tables' L'r of the Bo-105 and the Lynx
// at 0, 60 and 100 kt, 0.13 to 0.38 in size, agree with the model without it and miss by 0.5-0.9 /s,
// the Bo-105's with the wrong sign, with it: ShaftTilt test), and a torque and flap stiffness
// blind to the yaw rate (Padfield's quasi-steady torque, 2 C_Q / (a s) = -(mu_z - lambda_0) 2 C_T
// / (a s) + mu 2 C_xw / (a s) + delta / (4 a) (1 + 7/3 mu^2), has no rate in it, and his blade
// velocity U_T = r (1 + omega_x beta) + mu sin psi none about the shaft, as transcribed in
// plafl/helisim doc/ecuaciones_del_modelo.tex); and first-harmonic inflow from the wake skew alone,
// lambda_1 proportional to tan(chi / 2) lambda_0 with no feedback of the disc's moments (as
// HEROES, Musero45/TFG heroes/, a model checked against these same tables, writes it in its
// wakeEqs.m and inducedVelocity/, Pitt's factor 15 pi / 32 among its choices; with the moment feedback the Bo-105's 60 kt Mq is 36 % high, without it 2 %, while
// Zw at 60 and 100 kt, which the skew coupling carries, stays within 5 %). Helisim's published
// derivatives are compared on these, like with like; the flight-test curves and TM 85890 (GenHel's
// section tables carry Mach number and stall) on the full model.
rotorcraft::Aircraft OnHelisimAssumptions(rotorcraft::Aircraft a) {
  a.main_rotor.airfoil.modelled = false;
  a.main_rotor.hub_drag_area_m2 = 0;
  a.main_rotor.coupling_terms.yaw_rate_through_shaft_tilt = false;
  a.main_rotor.coupling_terms.shaft_rate_in_blade_speed = false;
  a.main_rotor.flap_terms.inertial_spin_in_stiffness = false;
  a.main_rotor.coupling_terms.moment_driven_inflow_harmonics = false;
  return a;
}

enum class Basis { kTrim, kOwn, kHarmonicsHeld };
/// Which model a row's reference is compared with: the full model, or the same aircraft on Helisim's
/// assumptions (OnHelisimAssumptions) for Padfield's Helisim matrices.
enum class Physics { kFull, kHelisim };
const char* BasisName(Basis b) { return b == Basis::kTrim ? "trim" : b == Basis::kOwn ? "own" : "held"; }

struct Row {
  const char* aircraft;
  double speed_kt;
  Basis basis;
  const char* quantity;
  double published;
  double tolerance;  // absolute, in the quantity's unit
  const char* source;
  bool miss;
};

// clang-format off
const Row kRows[] = {
    // Bo-105, Padfield's Helisim set and loading (2200 kg), sea level.
    {"bo105", 0, Basis::kTrim, "collective_deg", 14.26, 0.3, "P-trim 4.10c (0.1 kt)", false},
    {"bo105", 60, Basis::kTrim, "collective_deg", 12.14, 0.3, "P-trim 4.10c (60.3 kt)", false},
    {"bo105", 100, Basis::kTrim, "collective_deg", 14.51, 1.2, "P-trim 4.10c (100.2 kt): model 1.1 deg low (1.3 on Helisim's assumptions)", true},
    {"bo105", 0, Basis::kTrim, "pedal_deg", 10.57, 0.8, "P-trim 4.10d (2.4 kt)", false},
    {"bo105", 0, Basis::kTrim, "pitch_deg", 2.71, 0.7, "P-trim 4.6a (0.1 kt)", false},
    {"bo105", 60, Basis::kTrim, "pitch_deg", -0.66, 1.0, "P-trim 4.6a (59.4 kt)", false},
    {"bo105", 0, Basis::kTrim, "power_kw", 393.0, 20.0, "P-trim 4.11 (4 kt)", false},
    {"bo105", 60, Basis::kTrim, "power_kw", 229.8, 20.0, "P-trim 4.11 (58.9 kt)", false},
    {"bo105", 100, Basis::kTrim, "power_kw", 351.7, 75.0, "P-trim 4.11 (99.2 kt): model 19 % low (26 % on Helisim's assumptions; Bo105TrimCurves)", true},
    {"bo105", 0, Basis::kTrim, "roll_deg", -2.60, 0.6, "P-A gravity terms (0 kt)", false},
    {"bo105", 0, Basis::kHarmonicsHeld, "Zw", -0.3220, 0.02, "P-A", false},
    {"bo105", 60, Basis::kOwn, "Zw", -0.7526, 0.04, "P-A", false},
    {"bo105", 100, Basis::kOwn, "Zw", -0.8818, 0.04, "P-A", false},
    {"bo105", 0, Basis::kHarmonicsHeld, "Yv", -0.0405, 0.0142, "P-A (target 35 %: 22 % low with the harmonics held, 4 % on the own basis)", false},
    {"bo105", 60, Basis::kOwn, "Yv", -0.1041, 0.006, "P-A", false},
    {"bo105", 100, Basis::kOwn, "Yv", -0.1472, 0.01, "P-A", false},
    {"bo105", 60, Basis::kOwn, "Xu", -0.0259, 0.004, "P-A", false},
    {"bo105", 60, Basis::kOwn, "Lp", -13.7516, 0.7, "P-A", false},
    {"bo105", 100, Basis::kOwn, "Lp", -13.4749, 0.7, "P-A", false},
    {"bo105", 60, Basis::kOwn, "Nr", -0.9847, 0.16, "P-A: model 16 % low on Helisim's rotor formulation (2 % above with the model's yaw-rate terms)", true},
    {"bo105", 100, Basis::kOwn, "Nr", -1.3068, 0.19, "P-A: model 14 % low on Helisim's rotor formulation (1 % below with the model's yaw-rate terms)", true},
    {"bo105", 0, Basis::kHarmonicsHeld, "Z_theta0", -92.96, 2.0, "P-A control matrix", false},
    {"bo105", 0, Basis::kHarmonicsHeld, "Lp", -14.1949, 1.42, "P-A (10 %; own basis 23 % high)", false},
    {"bo105", 0, Basis::kHarmonicsHeld, "Mq", -3.7472, 0.375, "P-A (10 %; own basis 24 % high)", false},
    {"bo105", 60, Basis::kOwn, "Mq", -3.8998, 0.39, "P-A (10 %; 36 % high with the moment-driven inflow harmonics)", false},
    {"bo105", 0, Basis::kHarmonicsHeld, "Nr", -0.3185, 0.111, "P-A (target 35 %; 44 % high with the model's yaw-rate terms)", false},
    // L'r: the body yaw rate through the shaft tilt (OnHelisimAssumptions), at every speed.
    {"bo105", 0, Basis::kHarmonicsHeld, "Lr", 0.1277, 0.50, "P-A (target 0.35 max(|L'r|, 0.1 |L'p|))", false},
    {"bo105", 60, Basis::kOwn, "Lr", 0.3075, 0.48, "P-A (target 0.35 max(|L'r|, 0.1 |L'p|))", false},
    {"bo105", 100, Basis::kOwn, "Lr", 0.3785, 0.47, "P-A (target 0.35 max(|L'r|, 0.1 |L'p|))", false},
    // Lynx, Padfield's Helisim set (4314.7 kg), sea level.
    {"lynx", 0, Basis::kTrim, "pitch_deg", 4.22, 0.2, "P-A gravity terms (0 kt)", false},
    {"lynx", 0, Basis::kTrim, "roll_deg", -3.05, 0.5, "P-A gravity terms (0 kt)", false},
    {"lynx", 0, Basis::kHarmonicsHeld, "Zw", -0.3108, 0.02, "P-A", false},
    {"lynx", 60, Basis::kOwn, "Zw", -0.7285, 0.04, "P-A", false},
    {"lynx", 100, Basis::kOwn, "Zw", -0.8564, 0.04, "P-A", false},
    {"lynx", 0, Basis::kHarmonicsHeld, "Z_theta0", -93.92, 2.0, "P-A control matrix", false},
    {"lynx", 0, Basis::kHarmonicsHeld, "M_theta1s", 26.40, 1.5, "P-A control matrix", false},
    {"lynx", 0, Basis::kHarmonicsHeld, "L_theta1c", -152.95, 8.0, "P-A control matrix", false},
    {"lynx", 60, Basis::kOwn, "Lp", -10.6565, 1.2, "P-A: model 10 % high", false},
    {"lynx", 60, Basis::kTrim, "pitch_deg", 2.45, 0.8, "P-A gravity terms (60 kt)", false},
    {"lynx", 0, Basis::kHarmonicsHeld, "Lp", -10.9759, 1.10, "P-A (10 %; own basis 38 % high)", false},
    {"lynx", 0, Basis::kHarmonicsHeld, "Mq", -1.8954, 0.19, "P-A (10 %; own basis 38 % high)", false},
    {"lynx", 0, Basis::kHarmonicsHeld, "Nr", -0.2743, 0.096, "P-A (target 35 %; 1.9 x with the model's yaw-rate terms, 0.13/s of it the shaft tilt's through Ixz)", false},
    // The rate cross-couplings in hover (P-A, Padfield 2nd ed. p. 278, SMLynx(:,:,1)); targets of issue 10.
    {"lynx", 0, Basis::kHarmonicsHeld, "Lq", -2.6449, 0.93, "P-A (target 35 %)", false},
    {"lynx", 0, Basis::kHarmonicsHeld, "Mp", 0.4562, 0.16, "P-A (target 0.35 |Mp|)", false},
    {"lynx", 0, Basis::kHarmonicsHeld, "Np", -1.9367, 0.68, "P-A (target 35 %)", false},
    {"lynx", 0, Basis::kHarmonicsHeld, "Lr", -0.0203, 0.38, "P-A (target 0.35 max(|L'r|, 0.1 |L'p|); -0.80 with the yaw rate through the shaft tilt, ShaftTilt test)", false},
    {"lynx", 60, Basis::kOwn, "Lr", -0.2069, 0.37, "P-A (target 0.35 max(|L'r|, 0.1 |L'p|))", false},
    {"lynx", 100, Basis::kOwn, "Lr", -0.3253, 0.36, "P-A (target 0.35 max(|L'r|, 0.1 |L'p|))", false},
    // UH-60A: TM 85890 hover at 16 400 lb against the GenHel set at 16 000 lb (2.5 % lighter).
    {"uh60a", 0, Basis::kTrim, "roll_deg", -2.34, 0.3, "TM Table 4 (1 kt)", false},
    {"uh60a", 0, Basis::kHarmonicsHeld, "Zw", -0.2748, 0.05, "TM Table 12 (0.5 kt)", false},
    {"uh60a", 0, Basis::kHarmonicsHeld, "Nr", -0.2879, 0.05, "TM Table 15 (0.5 kt)", false},
    {"uh60a", 0, Basis::kTrim, "pitch_deg", 5.05, 1.5, "TM Table 4 (target 1.5 deg: model 0.7 deg lower)", false},
    {"uh60a", 0, Basis::kHarmonicsHeld, "Lp", -3.3484, 1.17, "TM Table 14 (target 35 %; own basis 83 % high)", false},
};
// clang-format on

// A row's reference model is named by its source tag: Helisim's matrices ("P-A") are compared on
// Helisim's assumptions, flight test ("P-trim") and GenHel ("TM") on the full model.
Physics PhysicsOf(const Row& row) { return std::string(row.source).rfind("P-A", 0) == 0 ? Physics::kHelisim : Physics::kFull; }

TEST(RotorcraftVerification, TrimAndDerivativesAgainstPublishedResults) {
  std::map<std::tuple<std::string, double, Physics>, Computed> cache;
  auto computed = [&](const Row& row, Physics physics) -> const std::map<std::string, double>& {
    const auto key = std::make_tuple(std::string(row.aircraft), row.speed_kt, physics);
    if (!cache.count(key)) {
      const rotorcraft::Aircraft a = Shipped(row.aircraft);
      cache[key] = Compute(physics == Physics::kHelisim ? OnHelisimAssumptions(a) : a, row.speed_kt);
    }
    return cache[key].values;
  };
  int agreements = 0, misses = 0;
  for (const Row& row : kRows) {
    const Physics physics = PhysicsOf(row);
    const auto& values = computed(row, physics);
    const std::string own = row.quantity, held = "held:" + own;
    const std::string& name = row.basis == Basis::kHarmonicsHeld ? held : own;
    ASSERT_TRUE(values.count(own)) << row.quantity;
    const double model = values.at(name);
    EXPECT_NEAR(model, row.published, row.tolerance)
        << row.aircraft << " at " << row.speed_kt << " kt, " << row.quantity << " on the " << BasisName(row.basis)
        << " basis (" << row.source << ")" << (row.miss ? " [known miss: its bound grew]" : "");
    (row.miss ? misses : agreements) += 1;
    // For the record: the other basis beside every derivative row, and the value with the other
    // physics (full model beside a Helisim row, Helisim's assumptions beside the others).
    char other[64] = "";
    if (row.basis != Basis::kTrim)
      std::snprintf(other, sizeof other, "  (%s basis %.4f)", row.basis == Basis::kOwn ? "held" : "own",
                    values.at(row.basis == Basis::kOwn ? held : own));
    const Physics other_physics = physics == Physics::kHelisim ? Physics::kFull : Physics::kHelisim;
    std::printf("%-6s %5.0f kt %-5s %-16s model %10.4f published %10.4f tolerance %8.4f%s%s  (%s %.4f)\n", row.aircraft,
                row.speed_kt, BasisName(row.basis), row.quantity, model, row.published, row.tolerance, row.miss ? "  MISS" : "",
                other, other_physics == Physics::kFull ? "full model" : "Helisim assumptions",
                computed(row, other_physics).at(name));
  }
  // The split is part of the record: 49 rows agree within their tolerance, 4 are known misses.
  EXPECT_EQ(agreements, 49);
  EXPECT_EQ(misses, 4);
}

TEST(RotorcraftVerification, ShaftTiltCarriesTheYawRateIntoTheLynxRollDerivative) {
  // Issue 10: the body yaw rate projected on the forward-tilted shaft, p_H = r sin(gamma_s), gives
  // the hub a roll rate, so the rotor's roll damping appears in L'r (and, through Ixz, in N'r). The
  // physics is the model's (RotorCouplingTerms); Helisim's tables omit it: their L'r of both aircraft at 0,
  // 60 and 100 kt agree with the model without it (the rows above) and miss by 0.5-0.9 /s with it.
  // Shown both ways on the harmonics-held basis, Helisim's assumptions otherwise: without the tilt's
  // share L'r meets issue 10's cross-derivative target 0.35 max(|L'r|, 0.1 |L'p|); with it, the
  // share is the roll damping seen through sin(gamma_s); with the shaft upright the share vanishes.
  const double published_Lr = -0.0203, published_Lp = -10.9759;
  const rotorcraft::Aircraft helisim = OnHelisimAssumptions(Shipped("lynx"));
  rotorcraft::Aircraft tilt_share = helisim;
  tilt_share.main_rotor.coupling_terms.yaw_rate_through_shaft_tilt = true;
  rotorcraft::Aircraft upright = tilt_share;
  upright.main_rotor.shaft_tilt_forward_rad = 0;
  const Computed with = Compute(tilt_share, 0), without = Compute(helisim, 0);
  const double Lr_with = with.values.at("held:Lr"), Lr_without = without.values.at("held:Lr");
  const double Lr_upright = Compute(upright, 0).values.at("held:Lr");
  std::printf("lynx hover L'r, harmonics held: with the yaw rate through the 4 deg shaft tilt %.4f, without %.4f, "
              "shaft upright %.4f, Helisim %.4f\n", Lr_with, Lr_without, Lr_upright, published_Lr);
  EXPECT_NEAR(Lr_without, published_Lr, 0.35 * std::max(std::abs(published_Lr), 0.1 * std::abs(published_Lp)));
  // The share is L'p sin(gamma_s) (the rotor's roll damping acting on p_H), within the change of
  // trim the tilt brings (25 %); upright, only that trim change is left (under 0.01 /s, measured 0.0002).
  const double expected_share = with.values.at("held:Lp") * std::sin(tilt_share.main_rotor.shaft_tilt_forward_rad);
  EXPECT_NEAR(Lr_with - Lr_without, expected_share, 0.25 * std::abs(expected_share));
  EXPECT_NEAR(Lr_upright, Lr_without, 0.01);
}

TEST(RotorcraftVerification, Bo105YawDampingMissIsTheTailRotorsFinBlockage) {
  // The Bo-105's N'r rows on Helisim's assumptions miss by 14-16 % in forward flight (60, 100 kt;
  // recorded misses above) and by 15 % in hover. All three come from one parameter: the tail rotor's
  // fin blockage F_T = 1 - 0.75 S_fn / (pi R_T^2) = 0.787, Helisim's formula, which the Bo-105 file
  // applies by assumption (the Lynx's comes from a Helisim Lynx implementation). Without it (F_T = 1)
  // the three rows agree within 5 % of Padfield's values: the lead for the misses, recorded here,
  // not adopted (no source says Padfield's Bo-105 set has no blockage; adopting it because it fits
  // would make the rows calibration). The hover row is on the harmonics-held basis, the others own.
  rotorcraft::Aircraft unblocked = OnHelisimAssumptions(Shipped("bo105"));
  ASSERT_NEAR(unblocked.tail_rotor.fin_blockage_factor, 0.787, 0.001);
  unblocked.tail_rotor.fin_blockage_factor = 1;
  const std::tuple<double, const char*, double> rows[] = {{0, "held:Nr", -0.3185}, {60, "Nr", -0.9847}, {100, "Nr", -1.3068}};
  for (const auto& [speed_kt, name, published] : rows) {
    const double without = Compute(unblocked, speed_kt).values.at(name);
    const double with = Compute(OnHelisimAssumptions(Shipped("bo105")), speed_kt).values.at(name);
    std::printf("bo105 %3.0f kt N'r, Helisim assumptions: fin blockage 0.787 %.4f, none %.4f, Helisim %.4f\n", speed_kt, with, without,
                published);
    EXPECT_NEAR(without, published, 0.05 * std::abs(published)) << speed_kt << " kt";
    EXPECT_LT(std::abs(with), 0.87 * std::abs(published)) << speed_kt << " kt: the recorded miss is at least 13 %";
  }
}

TEST(RotorcraftVerification, Uh60TailRotorConingPerUnitThrustAgainstGenHel) {
  // GenHel's UH-60A tail rotor cones by DELTTR = 0.001455 deg per lb of thrust (JG, as transcribed in
  // ../shared/data/aircraft_reference.md), which its delta-3 (35 deg) turns into the pitch-cone
  // reduction; deckwake's coning comes from the blades' Lock number instead (tail_rotor.h: e = 0,
  // uniform inflow, I_beta = 4.203 kg m^2, no spring). Compared at the hover trim's pedal +-1 deg,
  // in still air, per lb of the thrust the airframe receives (after the 0.9 fin blockage; per lb of
  // the rotor's own thrust the model's figure is 10 % smaller). Tolerance 25 %: the hinge offset
  // and the non-uniform inflow that GenHel's constant includes are not modelled.
  const rotorcraft::Aircraft a = Shipped("uh60a");
  fits::FlightCondition hover;
  const fits::TrimResult t = fits::Trim(a, hover);
  ASSERT_TRUE(t.converged) << t.failure;
  const rotorcraft::TailRotorParameters& tr = a.tail_rotor;
  auto at = [&](double pedal_rad) { return rotorcraft::EvaluateTailRotor<double>(tr, Vec3d{}, tr.omega_rad_s, pedal_rad); };
  const double step = units::DegToRad(1);
  const auto up = at(t.controls[3] + step), down = at(t.controls[3] - step);
  const double newtons_per_lb = 4.4482216;
  const double deg_per_lb = units::RadToDeg(up.coning - down.coning) / ((up.thrust - down.thrust) / newtons_per_lb);
  std::printf("uh60a tail-rotor coning per unit thrust: model %.6f deg/lb, GenHel DELTTR 0.001455 deg/lb\n", deg_per_lb);
  EXPECT_NEAR(deg_per_lb, 0.001455, 0.25 * 0.001455);
}


TEST(RotorcraftVerification, Bo105TrimCurvesAgainstFlightTest) {
  // Issue 10: trim power, collective and pitch attitude against the Bo-105 flight-test curves of
  // Padfield figs. 4.11, 4.10c and 4.6a (digitised in Musero45/TFG heroes/heroesData/validationData/
  // Bo105/{Power,theta0,Theta}Bo105FlightTest.m), on the full model and on Helisim's assumptions.
  // Helisim's own curves are drawn in those figures but not digitised in any source here, so the
  // reference model's curve is not compared. Bounds: issue 10's targets (power 10 %, attitude
  // 1.5 deg; collective 0.5 deg), widened to 12 % for power below 70 kt, where the digitised points
  // themselves scatter by 8 % between neighbours (307.9 kW at 20.4 kt, 282.7 at 21.7); points marked
  // miss are bounded by their measured disagreement, rounded up (docs/rotorcraft_model.md says why).
  struct Point {
    double speed_kt, flight_test, bound;  // bound: relative for power, degrees otherwise
    bool miss;
  };
  const Point power_kw[] = {{4.02, 392.96, 0.12, false}, {6.34, 379.62, 0.12, false},  {8.19, 345.22, 0.12, false},
                            {11.68, 333.27, 0.12, false}, {20.42, 307.95, 0.12, false}, {21.69, 282.68, 0.12, false},
                            {26.50, 270.72, 0.12, false}, {33.05, 246.83, 0.12, false}, {45.87, 217.28, 0.12, false},
                            {58.92, 229.83, 0.10, false}, {68.74, 236.09, 0.10, false}, {77.86, 264.81, 0.14, true},
                            {99.22, 351.70, 0.21, true}};
  const Point collective_deg[] = {{0.1, 14.2571, 0.5, false},  {7.78, 13.8286, 0.5, false},  {12.64, 13.4857, 0.5, false},
                                  {19.94, 13.0571, 0.5, false}, {25.78, 12.6, 0.5, false},     {34.04, 12.2857, 0.5, false},
                                  {50.09, 12.0857, 0.5, false}, {60.30, 12.1429, 0.5, false},  {70.52, 12.5714, 0.5, false},
                                  {80.73, 13.0571, 0.6, true},  {100.18, 14.5143, 1.1, true}};
  // The flight-test pitch falls 3.4 deg between 26.6 and 38.6 kt; the model's curve is smooth there.
  const Point pitch_deg[] = {{0.1, 2.7138, 1.5, false},   {4.94, 2.8601, 1.5, false},  {8.00, 2.4313, 1.5, false},
                             {15.72, 2.5782, 1.5, false}, {17.06, 3.1523, 1.5, false}, {26.65, 3.2283, 1.5, false},
                             {38.59, -0.2076, 1.6, true}, {48.11, 0.1192, 1.5, false}, {59.39, -0.6643, 1.5, false},
                             {67.09, -1.8797, 1.5, false}, {77.90, -2.2692, 1.5, false}, {95.78, -4.3403, 1.5, false}};
  const rotorcraft::Aircraft full = Shipped("bo105"), helisim = OnHelisimAssumptions(full);
  auto trim = [](const rotorcraft::Aircraft& a, double speed_kt) {
    fits::FlightCondition c;
    c.forward_speed_mps = units::KnotsToMps(speed_kt);
    const fits::TrimResult t = fits::Trim(a, c);
    EXPECT_TRUE(t.converged) << speed_kt << " kt: " << t.failure;
    return t;
  };
  int misses = 0;
  auto compare = [&](const char* what, const Point& p, double model, double reference, bool relative) {
    const double error = relative ? model / p.flight_test - 1 : model - p.flight_test;
    std::printf("bo105 %-15s %6.1f kt  flight test %8.2f  full model %8.2f  Helisim assumptions %8.2f  error %+7.3f%s\n", what,
                p.speed_kt, p.flight_test, model, reference, error, p.miss ? "  MISS" : "");
    EXPECT_LE(std::abs(error), p.bound) << what << " at " << p.speed_kt << " kt" << (p.miss ? " [known miss: its bound grew]" : "");
    misses += p.miss;
  };
  for (const Point& p : power_kw) {
    const double model = trim(full, p.speed_kt).engine_power_w / 1000, reference = trim(helisim, p.speed_kt).engine_power_w / 1000;
    compare("power_kw", p, model, reference, true);
    // Hub drag and the compressible drag rise add power wherever the parasite power counts.
    if (p.speed_kt > 40) {
      EXPECT_GT(model, reference) << p.speed_kt << " kt";
    }
  }
  for (const Point& p : collective_deg)
    compare("collective_deg", p, units::RadToDeg(trim(full, p.speed_kt).controls[0]),
            units::RadToDeg(trim(helisim, p.speed_kt).controls[0]), false);
  for (const Point& p : pitch_deg)
    compare("pitch_deg", p, units::RadToDeg(trim(full, p.speed_kt).pitch_rad), units::RadToDeg(trim(helisim, p.speed_kt).pitch_rad),
            false);
  EXPECT_EQ(misses, 5);  // power at 78 and 99 kt, collective at 81 and 100 kt, pitch at 39 kt
}

}  // namespace
}  // namespace deckwake
