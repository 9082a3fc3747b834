// Tests engine/pilot/multi_loop_pilot.h: at the trim with no error the pilot holds the trim sticks;
// each loop pushes its stick the way its gain's sign says; the reference's acceleration moves the
// attitude commands and sticks by the acceleration feed-forward, the attitude leads on its rate; the integrators stop at a stop
// (anti-windup); four lanes of a pack fly four pilots bit for bit like doubles; a step allocates
// nothing.
#include "engine/pilot/multi_loop_pilot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/pack.h"
#include "tests/support/allocation_counter.h"

namespace deckwake::pilot {
namespace {

// A two-point schedule with every gain set (signs as a synthesis gives them for a Lynx).
PilotGainSchedule Schedule() {
  PilotGainSchedule g;
  g.airspeed_mps = {0.0, 20.0};
  const double v0[gain::kCount] = {0.26, -0.40, 0.06, 0.05, 47.0, 0.74, 0.9, 0.25, 0.49, 0.06, 0.02, 72.0, 0.22, 0.9, 0.5, -5.0, 0.15,
                                   -33.0, 0.77, 0.15, 0.07, -0.05, 48.8, 49.5, 62.8, 40.9,
                                   // acceleration feed-forward per m/s^2 along x, y, z: roll, pitch, then the four sticks
                                   0.0, 0.102, 0.0, -0.102, 0.0, 0.0, 0.1, 0.2, 0.0, 0.3, 0.0, 0.0, 1.7, 0.0, -4.0, -0.6, 0.1, 0.0};
  for (int i = 0; i < gain::kCount; ++i) g.values[i] = {v0[i], 1.3 * v0[i]};
  return g;
}

PilotTrim Trim() {
  PilotTrim t;
  t.sticks_pct = {48.8, 49.5, 62.8, 40.9};
  t.pitch_rad = 0.07;
  t.roll_rad = -0.05;
  t.airspeed_forward_mps = 0.0;
  return t;
}

template <typename T>
PilotInput<T> AtTrim(const PilotTrim& trim) {
  PilotInput<T> in;
  in.roll_rad = T(trim.roll_rad);
  in.pitch_rad = T(trim.pitch_rad);
  in.airspeed_forward_mps = T(trim.airspeed_forward_mps);
  return in;
}

TEST(MultiLoopPilot, HoldsTheTrimWithoutErrors) {
  const PilotGainSchedule g = Schedule();
  const PilotTrim trim = Trim();
  PilotState<double> s;
  ResetPilot(trim, s);
  for (int k = 0; k < 100; ++k) {
    const SticksOf<double> c = PilotCommand(g, trim, AtTrim<double>(trim), s, 0.01);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(c[i], trim.sticks_pct[i], 1e-12);
  }
}

TEST(MultiLoopPilot, EachLoopMovesItsStickWithItsGainsSign) {
  const PilotGainSchedule g = Schedule();
  const PilotTrim trim = Trim();
  auto command = [&](auto edit) {
    PilotState<double> s;
    ResetPilot(trim, s);
    PilotInput<double> in = AtTrim<double>(trim);
    edit(in);
    return PilotCommand(g, trim, in, s, 0.01);
  };
  // The reference 1 m ahead: velocity command Kp x 1 m/s, pitch command Kv Kp / g (nose down, Kv < 0),
  // longitudinal stick Ktheta times that (no integral, lead or acceleration yet at the first step).
  const SticksOf<double> ahead = command([](PilotInput<double>& in) { in.position_error_m.x = 1.0; });
  const double pitch_command = g.values[gain::kVelocityX][0] * g.values[gain::kPositionX][0] / rotorcraft::kGravity_mps2;
  EXPECT_LT(pitch_command, 0.0);
  EXPECT_NEAR(ahead[kLongitudinal] - trim.sticks_pct[kLongitudinal], g.values[gain::kPitch][0] * pitch_command, 1e-12);
  // Below the reference (z error < 0 is the reference above): collective by Kw x Kp_z x e_z.
  const SticksOf<double> low = command([](PilotInput<double>& in) { in.position_error_m.z = -1.0; });
  EXPECT_NEAR(low[kCollective] - trim.sticks_pct[kCollective], g.values[gain::kVerticalSpeed][0] * g.values[gain::kPositionZ][0] * -1.0, 1e-12);
  // Heading error: pedal by Kpsi x e_psi.
  const SticksOf<double> yaw = command([](PilotInput<double>& in) { in.heading_error_rad = 0.1; });
  EXPECT_NEAR(yaw[kPedal] - trim.sticks_pct[kPedal], g.values[gain::kHeading][0] * 0.1, 1e-12);
  // Roll rate: the lead term, -Kphi Tlead p.
  const SticksOf<double> rolling = command([](PilotInput<double>& in) { in.rates_rad_s.x = 0.2; });
  EXPECT_NEAR(rolling[kLateral] - trim.sticks_pct[kLateral], -g.values[gain::kRoll][0] * g.values[gain::kRollLead][0] * 0.2, 1e-12);
}

TEST(MultiLoopPilot, TheReferencesAccelerationMovesTheAttitudesAndSticksByTheAcceleratedTrim) {
  const PilotGainSchedule g = Schedule();
  const PilotTrim trim = Trim();
  // Two steps: at rest, then the reference accelerating (the second step has the feed-forward's rate).
  PilotState<double> s;
  ResetPilot(trim, s);
  PilotInput<double> in = AtTrim<double>(trim);
  PilotCommand(g, trim, in, s, 0.01);
  in.reference_acceleration_mps2 = {-0.8, 0.3, 0.0};
  in.acceleration_preview_mps2 = {-0.1, 0.0, 0.2};
  const SticksOf<double> c = PilotCommand(g, trim, in, s, 0.01);
  const Vec3d led{-0.9, 0.3, 0.2};  // the reference's acceleration plus the preview
  auto per = [&](int output) {
    return g.values[gain::AccelerationFeedForward(output, 0)][0] * led.x + g.values[gain::AccelerationFeedForward(output, 1)][0] * led.y +
           g.values[gain::AccelerationFeedForward(output, 2)][0] * led.z;
  };
  // The velocity loops see the acceleration error through their lead (the perceived acceleration is
  // zero); the attitude loops see the feed-forward's attitude change and its rate over the step.
  const double g0 = rotorcraft::kGravity_mps2;
  const double pitch_ff = per(gain::kAccelerationPitch), roll_ff = per(gain::kAccelerationRoll);
  const double pitch_cmd = pitch_ff + g.values[gain::kVelocityX][0] * g.values[gain::kVelocityLeadX][0] * -0.8 / g0;
  const double roll_cmd = roll_ff + g.values[gain::kVelocityY][0] * g.values[gain::kVelocityLeadY][0] * 0.3 / g0;
  // (The integrators advance after the command: still zero here.)
  EXPECT_NEAR(c[kLongitudinal] - trim.sticks_pct[kLongitudinal] - per(gain::kAccelerationStick + kLongitudinal),
              g.values[gain::kPitch][0] * (pitch_cmd + g.values[gain::kPitchLead][0] * pitch_ff / 0.01),
              1e-9);
  EXPECT_NEAR(c[kLateral] - trim.sticks_pct[kLateral] - per(gain::kAccelerationStick + kLateral),
              g.values[gain::kRoll][0] * (roll_cmd + g.values[gain::kRollLead][0] * roll_ff / 0.01),
              1e-9);
  // The collective and pedal: the feed-forward alone (no vertical or heading error).
  EXPECT_NEAR(c[kCollective] - trim.sticks_pct[kCollective], per(gain::kAccelerationStick + kCollective), 1e-12);
  EXPECT_NEAR(c[kPedal] - trim.sticks_pct[kPedal], per(gain::kAccelerationStick + kPedal), 1e-12);
  EXPECT_LT(per(gain::kAccelerationStick + kCollective), 0.0);  // decelerating and sinking: less collective
}

TEST(MultiLoopPilot, IntegratorsStopWhileTheirStickRestsOnAStop) {
  const PilotGainSchedule g = Schedule();
  PilotTrim trim = Trim();
  trim.sticks_pct[kCollective] = 100.0;  // the collective on its upper stop
  PilotState<double> s;
  ResetPilot(trim, s);
  PilotInput<double> in = AtTrim<double>(trim);
  in.position_error_m = {1.0, 1.0, -1.0};
  in.heading_error_rad = 0.1;
  for (int k = 0; k < 10; ++k) PilotCommand(g, trim, in, s, 0.01);
  EXPECT_EQ(s.integral[2], 0.0);   // vertical speed: frozen at the stop
  EXPECT_NE(s.integral[0], 0.0);   // the others integrate
  EXPECT_NE(s.integral[3], 0.0);
}

TEST(MultiLoopPilot, PackLanesFlyLikeDoublesAndAStepAllocatesNothing) {
  if (!testing::AllocationsCounted()) GTEST_SKIP() << "a ThreadSanitizer build keeps no allocation count";
  using Pack = simd::Pack<4>;
  const PilotGainSchedule g = Schedule();
  const PilotTrim trim = Trim();
  const HumanOperatorParameters human;
  PilotState<Pack> packed;
  PilotState<double> lanes[4];
  ResetPilot(trim, packed);
  for (PilotState<double>& l : lanes) ResetPilot(trim, l);
  auto input = [&](int k, int lane) {
    PilotInput<double> in = AtTrim<double>(trim);
    const double a = 0.03 * k * (lane + 1);
    in.position_error_m = {std::sin(a), 0.5 * std::cos(a), -0.3 * std::sin(2 * a)};
    in.velocity_mps = {0.2 * std::cos(a), -0.1 * std::sin(a), 0.05};
    in.reference_velocity_mps = {0.1 * lane, 0, 0};
    in.reference_acceleration_mps2 = {-0.05 * lane, 0.02, 0};
    in.roll_rad = trim.roll_rad + 0.02 * std::sin(3 * a);
    in.pitch_rad = trim.pitch_rad - 0.01 * std::cos(2 * a);
    in.heading_error_rad = 0.05 * std::sin(a);
    in.rates_rad_s = {0.01 * std::cos(a), -0.02 * std::sin(a), 0.005};
    in.airspeed_forward_mps = 7.0 * lane + 2.0 * std::sin(a);  // lanes in different schedule cells
    return in;
  };
  for (int k = 0; k < 300; ++k) {
    PilotInput<Pack> in;
    for (int lane = 0; lane < 4; ++lane) {
      const PilotInput<double> d = input(k, lane);
      for (int i = 0; i < 3; ++i) {
        in.position_error_m[i].v[lane] = d.position_error_m[i];
        in.velocity_mps[i].v[lane] = d.velocity_mps[i];
        in.reference_velocity_mps[i].v[lane] = d.reference_velocity_mps[i];
        in.reference_acceleration_mps2[i].v[lane] = d.reference_acceleration_mps2[i];
        in.rates_rad_s[i].v[lane] = d.rates_rad_s[i];
      }
      in.roll_rad.v[lane] = d.roll_rad;
      in.pitch_rad.v[lane] = d.pitch_rad;
      in.heading_error_rad.v[lane] = d.heading_error_rad;
      in.airspeed_forward_mps.v[lane] = d.airspeed_forward_mps;
    }
    const long before = testing::AllocationCount();
    const SticksOf<Pack> out = ActPilot(g, trim, human, in, packed, 0.01);
    EXPECT_EQ(testing::AllocationCount(), before);
    for (int lane = 0; lane < 4; ++lane) {
      const SticksOf<double> expected = ActPilot(g, trim, human, input(k, lane), lanes[lane], 0.01);
      for (int i = 0; i < 4; ++i) ASSERT_EQ(out[i].v[lane], expected[i]) << "step " << k << " lane " << lane << " stick " << i;
    }
  }
}

}  // namespace
}  // namespace deckwake::pilot
