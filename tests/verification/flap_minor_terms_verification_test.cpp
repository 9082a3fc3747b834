// Issue 10's minor terms of the flapping equations (engine/rotorcraft/main_rotor.h), measured on the
// shipped aircraft: the blade weight and hub heave in the coning equation, the hinge offset's
// (I_b + e S_beta) / I_b on the gyroscopic terms (the UH-60A; the others have no offset) and the
// centrifugal stiffness with Omega - r. Each is in the model; the test switches each off in turn and
// records how much it moves every rigid-body derivative (A_rigid, the model's own basis, hover and
// 60 kt) and every eigenvalue of the full coupled rotor-body model (its natural frequency |lambda|),
// in units of issue 10's 2 % (of the derivative itself, floored at 0.2 % of its row's largest term for
// derivatives near zero; of |lambda| or 0.02 rad/s for the near-zero heading and spiral roots).
// Measured (with the hub's angular accelerations in the model): the blade weight and heave stays
// under 2 % of every derivative (its modes move by up to 2.2 % on the UH-60A); the hinge offset's
// factor (the UH-60A alone has an offset; off, it leaves the hub's acceleration term and the inertia
// share that pairs with it too) moves N_p by up to 8 % and the regressing flap mode by 11 %; the Omega - r stiffness moves the yaw-rate cross-couplings L_r and
// M_r by 4 % (Lynx), 14 % (Bo-105) and 26 % (UH-60A), its modes under 2 %. Neglecting them would fail
// issue 10's 2 % test, so they are in the model. The
// bounds are those measured values, rounded up (regression guards). The weight's coning change in
// hover is checked against its closed form. The hub's angular-acceleration terms, with the blades'
// flap inertia taken out of the airframe's as they require, are in the model too: without them the
// blades' inertia counts twice and the regressing flap mode (|lambda| 11-20 rad/s) is 19-48 % slow,
// while every slow mode of the full model (|lambda| < 3 rad/s) stays within 2 % (4 % on the UH-60A).
// The quasi-steady derivatives are residualised from the model's low-frequency limit, the blades
// riding with the airframe (fits/linearization.h), so the term leaves every derivative exactly as
// it was; residualising the model with the term as if the flapping had no lag would double the
// Lynx's L_p (docs/rotorcraft_model.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include "engine/core/units.h"
#include "engine/rotorcraft/aircraft_io.h"
#include "fits/linearization.h"
#include "fits/trim.h"

namespace deckwake {
namespace {

rotorcraft::Aircraft Shipped(const std::string& name) {
  return rotorcraft::LoadAircraft(std::string(DECKWAKE_SOURCE_DIR) + "/studies/aircraft/" + name + ".json");
}

struct Change {
  double derivative = 0;  // worst change over its allowance (1 = at the 2 % bound)
  std::string worst;      // which derivative, "A(row, column)" in Padfield's state order
  double frequency = 0;
  std::complex<double> worst_mode;  // the eigenvalue that moved most, before the change
};

Change Compare(const fits::Linearization& a, const fits::Linearization& b) {
  Change c;
  for (std::size_t i = 0; i < a.A_rigid.size(); ++i) {
    double row = 0;
    for (double v : a.A_rigid[i]) row = std::max(row, std::abs(v));
    for (std::size_t j = 0; j < a.A_rigid[i].size(); ++j) {
      // 2 % of the derivative itself, floored at 0.2 % of its row's largest term (gravity and the
      // trim velocities among them) for the derivatives near zero.
      const double allowed = std::max(0.02 * std::abs(a.A_rigid[i][j]), 0.002 * row);
      const double change = allowed > 0 ? std::abs(b.A_rigid[i][j] - a.A_rigid[i][j]) / allowed : 0;
      if (change > c.derivative) {
        c.derivative = change;
        c.worst = "A(" + a.rigid_state_names[i] + ", " + a.rigid_state_names[j] + ")";
      }
    }
  }
  for (const std::complex<double>& l : a.eigenvalues_full) {
    double nearest = 1e300;
    for (const std::complex<double>& m : b.eigenvalues_full) nearest = std::min(nearest, std::abs(m - l));
    const double moved = nearest / std::max(0.02 * std::abs(l), 0.02);
    if (moved > c.frequency) {
      c.frequency = moved;
      c.worst_mode = l;
    }
  }
  return c;
}

class FlapMinorTerms : public testing::TestWithParam<const char*> {};

TEST_P(FlapMinorTerms, EachTermsShareOfTheDerivativesAndModes) {
  const rotorcraft::Aircraft full = Shipped(GetParam());
  for (double speed_kt : {0.0, 60.0}) {
    fits::FlightCondition c;
    c.forward_speed_mps = units::KnotsToMps(speed_kt);
    const fits::TrimResult t = fits::Trim(full, c);
    ASSERT_TRUE(t.converged) << t.failure;
    const fits::Linearization base = fits::Linearize(full, c, t);
    for (int term = 0; term < 4; ++term) {
      rotorcraft::Aircraft without = full;
      rotorcraft::FlapInertialTerms& f = without.main_rotor.flap_terms;
      const char* names[4] = {"blade weight and heave", "offset in gyroscopic terms", "Omega - r in stiffness",
                              "hub angular acceleration"};
      const char* name = names[term];
      bool* switches[4] = {&f.blade_weight_and_heave, &f.offset_in_gyroscopic_terms, &f.inertial_spin_in_stiffness, &f.hub_angular_acceleration};
      *switches[term] = false;
      const fits::TrimResult tw = fits::Trim(without, c);
      ASSERT_TRUE(tw.converged) << tw.failure;
      // The hub's angular accelerations act through the body's, zero at trim: the trim (solved on
      // the low-frequency limit) is an equilibrium of the full model too, whose accelerations there
      // are those of the limit to the solver's residual, and the limit is linearised at that point.
      if (term == 3) {
        double xe[20], u[4], f_full[20], f_limit[20];
        fits::EulerStateOfTrim(t, xe);
        for (int i = 0; i < 4; ++i) u[i] = t.controls[i];
        fits::EvaluateEulerStateModel(full, c, xe, u, f_full);
        fits::EvaluateEulerStateModel(without, c, xe, u, f_limit);
        bool term_changes_something = false;
        for (int i = 0; i < 20; ++i) {
          EXPECT_NEAR(f_full[i], f_limit[i], 1e-6) << GetParam() << " " << speed_kt << " kt, state " << i;
          term_changes_something = term_changes_something || f_full[i] != f_limit[i];
        }
        // (Not bit for bit: the residual angular acceleration, ~1e-9 /s^2, does reach the flapping.)
        EXPECT_TRUE(term_changes_something) << GetParam();
      }
      const fits::Linearization lw = fits::Linearize(without, c, term == 3 ? t : tw);
      const Change change = Compare(base, lw);
      std::printf("%-6s %3.0f kt  %-27s worst derivative change %.2f of 2 %% (%s), worst mode change %.2f of 2 %% (%.2f%+.2fi /s)\n",
                  GetParam(), speed_kt, name, change.derivative, change.worst.c_str(), change.frequency, change.worst_mode.real(),
                  change.worst_mode.imag());
      const std::string aircraft = GetParam();
      if (term == 3) {
        // The derivatives come from the low-frequency limit, which is the model without the term: the same.
        EXPECT_EQ(change.derivative, 0.0) << GetParam() << " " << speed_kt << " kt";
        // It is in the model for the regressing flap mode, which it moves by far more than 2 %, and
        // makes faster (the blades' inertia no longer counted twice)...
        EXPECT_GT(change.frequency, 5.0) << GetParam() << " " << speed_kt << " kt";
        std::complex<double> before = lw.eigenvalues_full.front();
        for (const std::complex<double>& m : lw.eigenvalues_full)
          if (std::abs(m - change.worst_mode) < std::abs(before - change.worst_mode)) before = m;
        EXPECT_GT(std::abs(change.worst_mode), 1.15 * std::abs(before)) << GetParam() << " " << speed_kt << " kt: " << before << " -> "
                                                                          << change.worst_mode;
        // ...and it leaves the slow modes of the full model, what the pilot flies, within 2 % (the
        // UH-60A's within 4 %: its hover root at -1.31 /s moves to -1.36 /s).
        // (Each slow mode is matched with the nearest of all the other model's modes.)
        fits::Linearization slow_base = base;
        std::erase_if(slow_base.eigenvalues_full, [](const std::complex<double>& l) { return std::abs(l) >= 3.0; });
        const Change slow = Compare(slow_base, lw);
        EXPECT_LT(slow.frequency, aircraft == "uh60a" ? 2.0 : 1.0) << GetParam() << " " << speed_kt << " kt: " << slow.worst_mode;
        continue;
      }
      // Bounds in units of 2 %: the measured sizes above, rounded up.
      const bool articulated = aircraft == "uh60a";
      const double spin_bound = aircraft == "lynx" ? 2.0 : aircraft == "bo105" ? 7.5 : 13.5;
      const double derivative_bound[3] = {1.0, articulated ? 4.0 : 1.0, spin_bound};
      const double frequency_bound[3] = {articulated ? 1.3 : 1.0, articulated ? 6.0 : 1.0, 1.0};
      EXPECT_LT(change.derivative, derivative_bound[term]) << GetParam() << " " << speed_kt << " kt, " << name;
      EXPECT_LT(change.frequency, frequency_bound[term]) << GetParam() << " " << speed_kt << " kt, " << name;
    }
  }
}

TEST_P(FlapMinorTerms, BladeWeightLowersTheHoverConingByItsClosedForm) {
  // In hover the coning's aerodynamic moment does not depend on beta0 itself (only on its rate), so
  // the weight term shifts the trimmed coning by -S g_z / (I k), k = K/I + (1 + e S/I) Omega^2, with
  // g_z the apparent gravity along the shaft (thrust over mass, the shaft's tilt from the vertical
  // a few degrees); within 2 % (the trim's small changes of thrust and rotor speed between the two).
  const rotorcraft::Aircraft full = Shipped(GetParam());
  rotorcraft::Aircraft without = full;
  without.main_rotor.flap_terms.blade_weight_and_heave = false;
  const fits::FlightCondition hover;
  const fits::TrimResult a = fits::Trim(full, hover), b = fits::Trim(without, hover);
  ASSERT_TRUE(a.converged && b.converged);
  const rotorcraft::MainRotorParameters& r = full.main_rotor;
  const double I = r.blade_flap_inertia_kgm2, omega = r.omega_rad_s;
  const double k = r.flap_spring_Nm_per_rad / I + (1 + r.hinge_offset_m * r.blade_first_mass_moment_kgm / I) * omega * omega;
  const double expected = -r.blade_first_mass_moment_kgm * rotorcraft::kGravity_mps2 / (I * k);
  const double measured = a.state[rotorcraft::state::kFlap] - b.state[rotorcraft::state::kFlap];
  std::printf("%-6s hover coning change by the blade weight: %.4f deg (closed form %.4f deg)\n", GetParam(), units::RadToDeg(measured),
              units::RadToDeg(expected));
  EXPECT_NEAR(measured, expected, 0.02 * std::abs(expected));
}

INSTANTIATE_TEST_SUITE_P(ShippedAircraft, FlapMinorTerms, testing::Values("lynx", "bo105", "uh60a"));

}  // namespace
}  // namespace deckwake
