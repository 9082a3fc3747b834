#pragma once
// The multi-loop pilot (docs/pilot_model.md): the structure of published ship-helicopter pilot
// models (McRuer's crossover model as in SyCoS; the gain-scheduled PID pilot of the Delft
// Puma/frigate study). Position errors in the reference frame give velocity commands, velocity
// errors (with an integral) give attitude commands with the reference's velocity and acceleration fed
// forward; attitude errors with rate lead drive the cyclic; height and vertical speed drive the
// collective; heading drives the pedal. Each loop's gain is looked up at the relative wind (the
// speed and direction of the aircraft through the local mean air, pilot_gains.h).
// The command goes through the human operator (human_operator.h) to the sticks.
//
// Acts once per time step (controls held through the RK4 stages), templated on the scalar like the
// rotorcraft model, allocates nothing.
#include <array>

#include "engine/core/scalar.h"
#include "engine/core/vec3.h"
#include "engine/pilot/human_operator.h"
#include "engine/pilot/pilot_gains.h"
#include "engine/rotorcraft/rotorcraft_model.h"

namespace deckwake::pilot {

/// Sticks in kStickNames order.
inline constexpr int kLateral = 0, kLongitudinal = 1, kCollective = 2, kPedal = 3;

/// What the pilot perceives at one step, in the reference heading frame R (horizontal, x along the
/// reference heading, y to its right, z down) of the frame the reference is given in (S, or the
/// deck's mean pose).
template <typename T>
struct PilotInput {
  Vec3<T> position_error_m;        ///< [m] reference minus CG
  Vec3<T> velocity_mps;            ///< [m/s] CG velocity relative to the reference's frame
  Vec3<T> reference_velocity_mps;  ///< [m/s]
  Vec3<T> reference_acceleration_mps2;
  /// [m/s^2] pursuit preview: the reference's acceleration a preview time ahead less its present one
  /// (zero without preview). It is added to the acceleration fed forward into the attitude commands
  /// only: a pilot flying a manoeuvre he knows leads its accelerations by his own response time.
  Vec3<T> acceleration_preview_mps2;
  T roll_rad{}, pitch_rad{};       ///< [rad] Euler attitude (W)
  T heading_error_rad{};           ///< [rad] reference minus actual heading, wrapped to (-pi, pi]
  Vec3<T> rates_rad_s;             ///< [rad/s] p, q, r (body)
  /// [m/s] the schedule's variable: the CG's horizontal velocity relative to the local mean (not
  /// turbulent) air, along the aircraft's heading and to its right (pilot_gains.h).
  T airspeed_forward_mps{}, airspeed_right_mps{};
};

/// Where the pilot starts from: the trial's trim, and the schedule's feed-forward at the trim's
/// airspeed (the feed-forward adds the scheduled change of trim from there).
struct PilotTrim {
  Sticks sticks_pct{};               ///< [%] the trial's trim sticks
  double pitch_rad = 0, roll_rad = 0;  ///< [rad] the trial's trim attitude
  double airspeed_forward_mps = 0, airspeed_right_mps = 0;  ///< [m/s] PilotInput's schedule variable at the trim
};

template <typename T>
struct PilotState {
  /// [m], [m], [m], [rad s] x 3: the x and y velocity, vertical-speed, heading, pitch and roll error integrals
  T integral[6] = {T(0), T(0), T(0), T(0), T(0), T(0)};
  Vec3<T> previous_velocity_mps;  ///< [m/s] last step's velocity_mps: the perceived acceleration is its backward difference
  /// [rad] last step's feed-forward part of the pitch and roll commands: its backward difference is
  /// the commanded attitude rate the attitude loops' lead acts on
  T previous_pitch_feed_forward_rad{}, previous_roll_feed_forward_rad{};
  SticksOf<T> error_command{};    ///< [%] the last command less its feed-forward: each loop's error times its gain (the remnant's signal)
  bool started = false;
  HumanOperatorState<T> human;
};

/// `delay_line_steps`: the human operator's delay line (DelayLineSteps of the pilot's delay).
template <typename T>
void ResetPilot(const PilotTrim& trim, PilotState<T>& s, std::size_t delay_line_steps = kMaxDelaySteps) {
  for (T& v : s.integral) v = T(0);
  s.started = false;
  SticksOf<T> sticks;
  for (int i = 0; i < rotorcraft::kStickCount; ++i) sticks[i] = T(trim.sticks_pct[i]);
  ResetHumanOperator(sticks, s.human, delay_line_steps);
}

/// The control law's stick command [%] before the human limits; advances the integrators by dt_s
/// (not while that axis's stick rests on a stop: anti-windup).
template <typename T>
SticksOf<T> PilotCommand(const PilotGainSchedule& g, const PilotTrim& trim, const PilotInput<T>& in, PilotState<T>& s,
                         double dt_s) {
  using rotorcraft::kGravity_mps2;
  // The gains at the relative wind and at the trim's (the schedule's cell found once for each).
  const GainScheduleLookup<T> k(g, in.airspeed_forward_mps, in.airspeed_right_mps);
  const GainScheduleLookup<double> k0(g, trim.airspeed_forward_mps, trim.airspeed_right_mps);
  auto feed_forward = [&](int index, double at_trim) { return T(at_trim - k0(index)) + k(index); };
  const T g0(kGravity_mps2);
  // Velocity errors from the position loops.
  const Vec3<T>& e = in.position_error_m;
  const T ex = in.reference_velocity_mps.x + k(gain::kPositionX) * e.x - in.velocity_mps.x;
  const T ey = in.reference_velocity_mps.y + k(gain::kPositionY) * e.y - in.velocity_mps.y;
  const T ez = in.reference_velocity_mps.z + k(gain::kPositionZ) * e.z - in.velocity_mps.z;
  // Perceived acceleration (backward difference over the step; none at the first step).
  const Vec3<T> acceleration = s.started ? T(1.0 / dt_s) * (in.velocity_mps - s.previous_velocity_mps) : Vec3<T>{};
  s.previous_velocity_mps = in.velocity_mps;
  const T dax = in.reference_acceleration_mps2.x - acceleration.x, day = in.reference_acceleration_mps2.y - acceleration.y;
  // The reference's acceleration (led by the preview) through the accelerated trim: the attitude and
  // sticks that hold it (pilot_gains.h; nose down accelerates forward, right wing down to the right).
  const Vec3<T> led = in.reference_acceleration_mps2 + in.acceleration_preview_mps2;
  auto for_acceleration = [&](int output) {
    return k(gain::AccelerationFeedForward(output, 0)) * led.x + k(gain::AccelerationFeedForward(output, 1)) * led.y +
           k(gain::AccelerationFeedForward(output, 2)) * led.z;
  };
  // Attitude commands: the feed-forward (trim and acceleration), then the velocity loops' part.
  const T pitch_ff = feed_forward(gain::kTrimPitch, trim.pitch_rad) + for_acceleration(gain::kAccelerationPitch);
  const T roll_ff = feed_forward(gain::kTrimRoll, trim.roll_rad) + for_acceleration(gain::kAccelerationRoll);
  const T pitch_cmd = pitch_ff + k(gain::kVelocityX) * (ex + k(gain::kVelocityIntegralX) * s.integral[0] + k(gain::kVelocityLeadX) * dax) / g0;
  const T roll_cmd = roll_ff + k(gain::kVelocityY) * (ey + k(gain::kVelocityIntegralY) * s.integral[1] + k(gain::kVelocityLeadY) * day) / g0;
  // The attitude loops' lead acts on the rate error: the feed-forward's rate (its backward difference;
  // the reference is C2, so it is smooth) less the body rate. With the lead on the body rate alone an
  // attitude would follow its commands through a lag of the lead's time constant (1.7 s for the
  // UH-60A in hover); the velocity loops' part is left out of the rate, as a pilot leads the attitude
  // the manoeuvre asks for, not his own corrections (docs/pilot_model.md, "Feed-forward").
  auto rate_of = [&](const T& value, T& previous) {
    const T rate = s.started ? T(1.0 / dt_s) * (value - previous) : T(0);
    previous = value;
    return rate;
  };
  const T pitch_ff_rate = rate_of(pitch_ff, s.previous_pitch_feed_forward_rad);
  const T roll_ff_rate = rate_of(roll_ff, s.previous_roll_feed_forward_rad);
  s.started = true;
  SticksOf<T>& driven = s.error_command;  // the loops' part of the command
  driven[kLongitudinal] =
      k(gain::kPitch) * ((pitch_cmd - in.pitch_rad + k(gain::kPitchIntegral) * s.integral[4]) + k(gain::kPitchLead) * (pitch_ff_rate - in.rates_rad_s.y));
  driven[kLateral] =
      k(gain::kRoll) * ((roll_cmd - in.roll_rad + k(gain::kRollIntegral) * s.integral[5]) + k(gain::kRollLead) * (roll_ff_rate - in.rates_rad_s.x));
  driven[kCollective] = k(gain::kVerticalSpeed) * (ez + k(gain::kVerticalSpeedIntegral) * s.integral[2]);
  driven[kPedal] = k(gain::kHeading) * ((in.heading_error_rad + k(gain::kHeadingIntegral) * s.integral[3]) - k(gain::kHeadingLead) * in.rates_rad_s.z);
  SticksOf<T> c;
  for (int i = 0; i < rotorcraft::kStickCount; ++i)
    c[i] = feed_forward(gain::kTrimStickLateral + i, trim.sticks_pct[i]) + for_acceleration(gain::kAccelerationStick + i) + driven[i];
  // Integrators, frozen while their stick rests on a stop.
  const T errors[6] = {ex, ey, ez, in.heading_error_rad, pitch_cmd - in.pitch_rad, roll_cmd - in.roll_rad};
  const int axis_stick[6] = {kLongitudinal, kLateral, kCollective, kPedal, kLongitudinal, kLateral};
  for (int i = 0; i < 6; ++i) {
    const T& stick = s.human.sticks[axis_stick[i]];
    const auto free = Both(AtLeast(stick, 1e-9), LessThan(stick, 100.0 - 1e-9));
    s.integral[i] = Select(free, s.integral[i] + T(dt_s) * errors[i], s.integral[i]);
  }
  return c;
}

/// One pilot step: the command through the human operator; returns the sticks [%].
template <typename T>
const SticksOf<T>& ActPilot(const PilotGainSchedule& g, const PilotTrim& trim, const HumanOperatorParameters& human,
                            const PilotInput<T>& in, PilotState<T>& s, double dt_s) {
  return ActHumanOperator(human, dt_s, PilotCommand(g, trim, in, s, dt_s), s.human);
}

}  // namespace deckwake::pilot
