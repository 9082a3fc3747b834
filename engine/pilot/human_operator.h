#pragma once
// The pilot's human limits between the control law's command and the sticks (docs/pilot_model.md):
// a pure time delay (McRuer's effective delay, 0.1-0.2 s), a first-order neuromuscular lag, stick
// rate limits and the travel stops (0..100 % of each stick). Acts once per time step; the delay line
// lives in the trial's state (a ring buffer sized at reset to the delay it serves, nothing allocated
// per step). Templated on the scalar so that double and SIMD packs of trials share it.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "engine/core/demand.h"
#include "engine/core/scalar.h"
#include "engine/rotorcraft/aircraft.h"
#include "engine/core/vector_math.h"

namespace deckwake::pilot {

using Sticks = std::array<double, rotorcraft::kStickCount>;
template <typename T>
using SticksOf = std::array<T, rotorcraft::kStickCount>;

/// Longest delay line, in time steps (0.5 s at 1 ms steps).
inline constexpr std::size_t kMaxDelaySteps = 512;

/// The ring length a delay of delay_s at steps of dt_s reads (the two stored steps around it), at
/// most kMaxDelaySteps: any ring at least this long gives the same sticks.
inline std::size_t DelayLineSteps(double delay_s, double dt_s) {
  return std::min<std::size_t>(static_cast<std::size_t>(std::floor(delay_s / dt_s)) + 2, kMaxDelaySteps);
}

struct HumanOperatorParameters {
  double delay_s = 0.15;               ///< [s] pure time delay (published range 0.1-0.2 s)
  double neuromuscular_lag_s = 0.1;    ///< [s] first-order lag of the arm and leg
  /// [%/s] stick rate limits, kStickNames order (lateral, longitudinal, collective, pedal).
  Sticks rate_limit_pct_per_s{200.0, 200.0, 100.0, 200.0};
};

template <typename T>
struct HumanOperatorState {
  std::vector<SticksOf<T>> commands;  ///< ring buffer of past commands (its length set by ResetHumanOperator)
  std::size_t newest = 0;                            ///< index of the latest command
  SticksOf<T> lagged{};                              ///< output of the neuromuscular lag [%]
  SticksOf<T> sticks{};                              ///< the sticks as moved [%]
};

/// The operator as it has been holding `sticks` (trim) for ever, with a delay line of `steps`
/// (DelayLineSteps of the delay it will serve; 2..kMaxDelaySteps).
template <typename T>
void ResetHumanOperator(const SticksOf<T>& sticks, HumanOperatorState<T>& s, std::size_t steps = kMaxDelaySteps) {
  DECKWAKE_DEMAND(steps >= 2 && steps <= kMaxDelaySteps);
  s.commands.assign(steps, sticks);
  s.newest = 0;
  s.lagged = sticks;
  s.sticks = sticks;
}

/// Pushes this step's command and moves the sticks: delayed command (linear interpolation between
/// the two stored steps around the delay), lag (exact for a command held over the step), rate limit,
/// stops. Returns the new stick positions [%].
template <typename T>
const SticksOf<T>& ActHumanOperator(const HumanOperatorParameters& p, double dt_s, const SticksOf<T>& command,
                                    HumanOperatorState<T>& s) {
  const double delay_steps = p.delay_s / dt_s;
  const std::size_t whole = static_cast<std::size_t>(std::floor(delay_steps));
  const std::size_t ring = s.commands.size();
  DECKWAKE_DEMAND(whole + 1 < ring);
  const double fraction = delay_steps - static_cast<double>(whole);
  s.newest = (s.newest + 1) % ring;
  s.commands[s.newest] = command;
  const SticksOf<T>& later = s.commands[(s.newest + ring - whole) % ring];
  const SticksOf<T>& earlier = s.commands[(s.newest + ring - whole - 1) % ring];
  const double alpha = p.neuromuscular_lag_s > 0 ? 1.0 - math::Exp(-dt_s / p.neuromuscular_lag_s) : 1.0;
  for (int i = 0; i < rotorcraft::kStickCount; ++i) {
    const T delayed = T(1.0 - fraction) * later[i] + T(fraction) * earlier[i];
    s.lagged[i] += T(alpha) * (delayed - s.lagged[i]);
    const double step = p.rate_limit_pct_per_s[i] * dt_s;
    const T move = MaxOf(MinOf(s.lagged[i] - s.sticks[i], T(step)), -step);
    s.sticks[i] = MaxOf(MinOf(s.sticks[i] + move, T(100.0)), 0.0);
  }
  return s.sticks;
}

}  // namespace deckwake::pilot
