#pragma once
// The pilot's remnant (docs/pilot_model.md, "Remnant"): the part of a human controller's output that
// no linear describing function accounts for. Levison, Baron & Kleinman (1969, "A model for human
// controller remnant", IEEE Trans. Man-Machine Systems 10(4)) found it to act as white observation
// noise on each perceived quantity whose intensity is proportional to that quantity's variance,
// V = rho pi sigma^2, with a noise-to-signal ratio rho near 0.01 (-20 dB) across tasks, vehicles and
// input bandwidths. Here it is referred to the pilot's output: each stick's command gets white noise
// of intensity rho pi sigma^2, sigma^2 the running variance of that stick's error-driven command
// (the command less its feed-forward; each loop's error times its gain), so that its power follows
// the error's. The delay and neuromuscular lag that follow shape it as they shape the command.
//
// Off unless asked for (noise_ratio 0): with it off nothing here runs and the sticks are those of
// the pilot without it, bit for bit. Templated on the scalar like the rest of the pilot; the normal
// draws come from the caller (the trial's own Philox stream, engine/random/philox_stream.h).
#include <cmath>

#include "engine/core/units.h"
#include "engine/core/vector_math.h"
#include "engine/pilot/human_operator.h"

namespace deckwake::pilot {

struct RemnantParameters {
  /// rho, the noise-to-signal ratio (0: no remnant); Levison, Baron & Kleinman's -20 dB is 0.01.
  double noise_ratio = 0;
  /// [s] time constant of the running (exponentially weighted) mean and variance of the
  /// error-driven command: a few periods of the outer loops (crossovers 0.25-0.6 rad/s) would be
  /// longer than a deck manoeuvre's phases; 5 s follows the attitude and velocity loops' activity.
  double window_s = 5;
  bool enabled() const { return noise_ratio > 0; }
};
inline constexpr double kLevisonNoiseRatio = 0.01;  ///< -20 dB (Levison, Baron & Kleinman 1969)

template <typename T>
struct RemnantState {
  SticksOf<T> mean{}, variance{};  ///< [%], [%^2] running statistics of the error-driven command
};

/// Adds the remnant of this step to `command` [%]: updates the running mean and variance of
/// `error_command` (the command less its feed-forward) and adds sqrt(rho pi sigma^2 / dt) times
/// `normal` (independent standard normals, one per stick), the sampled white noise of intensity
/// rho pi sigma^2 held over the step.
template <typename T>
void AddRemnant(const RemnantParameters& p, double dt_s, const SticksOf<T>& error_command, const SticksOf<T>& normal,
                RemnantState<T>& s, SticksOf<T>& command) {
  const double a = 1.0 - std::exp(-dt_s / p.window_s);
  const double intensity_per_variance = p.noise_ratio * units::kPi / dt_s;
  for (int i = 0; i < rotorcraft::kStickCount; ++i) {
    const T deviation = error_command[i] - s.mean[i];
    s.mean[i] += T(a) * deviation;
    s.variance[i] = T(1.0 - a) * (s.variance[i] + T(a) * deviation * deviation);
    command[i] += math::Sqrt(T(intensity_per_variance) * s.variance[i]) * normal[i];
  }
}

}  // namespace deckwake::pilot
