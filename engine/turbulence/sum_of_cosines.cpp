#include "engine/turbulence/sum_of_cosines.h"

#include <cmath>

#include "engine/core/demand.h"
#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "engine/random/philox_stream.h"
#include "engine/turbulence/cosine_recurrence.h"

namespace deckwake::turbulence {

void ValidateSynthesisOptions(const SynthesisOptions& o, const std::string& where) {
  auto num = [](double v) { return std::to_string(v); };
  if (o.term_count < 1) throw InputError(where + "terms", std::to_string(o.term_count), "must be >= 1");
  if (!(o.min_frequency_hz > 0) || !std::isfinite(o.min_frequency_hz))
    throw InputError(where + "min frequency", num(o.min_frequency_hz), "must be > 0 Hz");
  if (!(o.max_frequency_hz > o.min_frequency_hz) || !std::isfinite(o.max_frequency_hz))
    throw InputError(where + "max frequency", num(o.max_frequency_hz),
                     "must be finite and above the min frequency " + num(o.min_frequency_hz) + " Hz");
  if (!(o.time_step_s > 0) || !std::isfinite(o.time_step_s))
    throw InputError(where + "time step", num(o.time_step_s), "must be > 0 s");
  if (o.max_frequency_hz > 0.5 / o.time_step_s * (1.0 + 1e-12))
    throw InputError(where + "max frequency", num(o.max_frequency_hz),
                     "must not exceed the Nyquist frequency 1/(2 dt) = " + num(0.5 / o.time_step_s) + " Hz");
  if (o.resync_interval < 1) throw InputError(where + "resync interval", "0", "must be >= 1");
}

TermLayout MakeTermLayout(const SynthesisOptions& o, std::uint64_t seed, std::uint64_t trial_id, std::uint32_t channel) {
  TermLayout layout;
  const std::size_t n = o.term_count;
  layout.frequency_hz.resize(n);
  layout.bandwidth_hz.resize(n);
  layout.phase_rad.resize(n);
  const double log_ratio = std::log(o.max_frequency_hz / o.min_frequency_hz);
  for (std::size_t i = 0; i < n; ++i) {
    const double lower = o.min_frequency_hz * std::exp(log_ratio * static_cast<double>(i) / static_cast<double>(n));
    const double upper = o.min_frequency_hz * std::exp(log_ratio * static_cast<double>(i + 1) / static_cast<double>(n));
    const random::Words w = random::PhiloxWords(seed, trial_id, random::Stream::kTurbulencePhases, channel,
                                                static_cast<std::uint32_t>(i));
    layout.phase_rad[i] = 2.0 * units::kPi * random::UniformFromWords(w.w[0], w.w[1]);
    layout.frequency_hz[i] = lower + (upper - lower) * random::UniformFromWords(w.w[2], w.w[3]);
    layout.bandwidth_hz[i] = upper - lower;
  }
  return layout;
}

CosineSynthesizer::CosineSynthesizer(const SynthesisOptions& options, std::uint64_t seed, std::uint64_t trial_id,
                                     std::span<const std::uint32_t> channel_slots)
    : options_(options) {
  ValidateSynthesisOptions(options, "synthesis ");
  const std::size_t n = options.term_count, total = n * channel_slots.size();
  for (std::uint32_t slot : channel_slots) layouts_.push_back(MakeTermLayout(options, seed, trial_id, slot));
  amplitude_.assign(total, 0.0);
  cos_state_.assign(total, 0.0);
  sin_state_.assign(total, 0.0);
  cos_step_.resize(total);
  sin_step_.resize(total);
  for (std::size_t c = 0; c < layouts_.size(); ++c)
    for (std::size_t i = 0; i < n; ++i) {
      const double w_dt = 2.0 * units::kPi * layouts_[c].frequency_hz[i] * options.time_step_s;
      cos_step_[c * n + i] = std::cos(w_dt);
      sin_step_[c * n + i] = std::sin(w_dt);
    }
  Resync();
}

void CosineSynthesizer::SetPsd(std::size_t channel, std::span<const double> psd) {
  const std::size_t n = options_.term_count;
  DECKWAKE_DEMAND(channel < layouts_.size() && psd.size() == n);
  for (std::size_t i = 0; i < n; ++i)
    amplitude_[channel * n + i] = std::sqrt(2.0 * std::max(psd[i], 0.0) * layouts_[channel].bandwidth_hz[i]);
}

void CosineSynthesizer::Resync() {
  const std::size_t n = options_.term_count;
  const double t = static_cast<double>(step_) * options_.time_step_s;
  for (std::size_t c = 0; c < layouts_.size(); ++c)
    for (std::size_t i = 0; i < n; ++i) {
      // Whole cycles dropped before scaling by 2 pi keeps the phase accurate for long records.
      const double cycles = layouts_[c].frequency_hz[i] * t;
      const double theta = 2.0 * units::kPi * (cycles - std::floor(cycles)) + layouts_[c].phase_rad[i];
      cos_state_[c * n + i] = std::cos(theta);
      sin_state_[c * n + i] = std::sin(theta);
    }
}

void CosineSynthesizer::Step(std::span<double> out) {
  DECKWAKE_DEMAND(out.size() == layouts_.size());
  const std::size_t n = options_.term_count;
  for (std::size_t c = 0; c < layouts_.size(); ++c) {
    const std::size_t o = c * n;
    out[c] = CosineSumAndAdvance(n, &amplitude_[o], &cos_state_[o], &sin_state_[o], &cos_step_[o], &sin_step_[o]);
  }
  ++step_;
  if (step_ % options_.resync_interval == 0) Resync();
}

std::size_t CosineSynthesizer::HeapBytes() const {
  std::size_t doubles = amplitude_.capacity() + cos_state_.capacity() + sin_state_.capacity() + cos_step_.capacity() + sin_step_.capacity();
  for (const TermLayout& l : layouts_) doubles += l.frequency_hz.capacity() + l.bandwidth_hz.capacity() + l.phase_rad.capacity();
  return doubles * sizeof(double) + layouts_.capacity() * sizeof(TermLayout);
}

}  // namespace deckwake::turbulence
