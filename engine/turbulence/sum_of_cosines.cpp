#include "engine/turbulence/sum_of_cosines.h"

#include <algorithm>
#include <cmath>

#include "engine/core/demand.h"
#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "engine/core/vector_math.h"
#include "engine/random/philox_stream.h"
#include "engine/turbulence/cosine_recurrence.h"

namespace deckwake::turbulence {
namespace {

// The synthesiser's step for doubles, compiled for each x86-64 vector width and picked at load time
// for the CPU it runs on (GCC function multiversioning): the phasor rotation is elementwise, so every
// width gives the same bits (no contraction, cmake/DeckwakeCompilerFlags.cmake), and the sum keeps
// its term order. The rest of engine/ stays at the baseline instruction set.
// (ifunc: GCC on x86-64 glibc Linux only; elsewhere the baseline build.) Valgrind 3.19 reports no
// AVX-512, so under it the AVX2 clone runs.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) && defined(__GLIBC__)
__attribute__((target_clones("default", "avx2", "avx512f")))
#endif
double SumAndAdvance(std::size_t n, const double* amplitude, double* cos_state, double* sin_state, const double* cos_step,
                     const double* sin_step) {
  return CosineSumAndAdvance(n, amplitude, cos_state, sin_state, cos_step, sin_step);
}

// Term i's Philox words for a channel's slot: the first two place its phase, the last two its
// frequency in its band.
random::Words TermWords(std::uint64_t seed, std::uint64_t trial_id, std::uint32_t channel, std::size_t i) {
  return random::PhiloxWords(seed, trial_id, random::Stream::kTurbulencePhases, channel, static_cast<std::uint32_t>(i));
}
// [rad] the term's phase in [0, 2 pi) (MakeTermLayout's phase_rad[i]).
double PhaseRad(const random::Words& w) { return 2.0 * units::kPi * random::UniformFromWords(w.w[0], w.w[1]); }

}  // namespace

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
    const random::Words w = TermWords(seed, trial_id, channel, i);
    layout.phase_rad[i] = PhaseRad(w);
    layout.frequency_hz[i] = lower + (upper - lower) * random::UniformFromWords(w.w[2], w.w[3]);
    layout.bandwidth_hz[i] = upper - lower;
  }
  return layout;
}

CosineSynthesizer::CosineSynthesizer(const SynthesisOptions& options, std::uint64_t seed, std::uint64_t trial_id,
                                     std::span<const std::uint32_t> channel_slots)
    : options_(options), seed_(seed), trial_id_(trial_id) {
  ValidateSynthesisOptions(options, "synthesis ");
  const std::size_t n = options.term_count;
  for (std::uint32_t slot : channel_slots) {
    const auto found = std::find(slots_.begin(), slots_.end(), slot);
    group_of_.push_back(static_cast<std::size_t>(found - slots_.begin()));
    if (found == slots_.end()) {
      slots_.push_back(slot);
      channels_of_.emplace_back();
    }
    channels_of_[group_of_.back()].push_back(group_of_.size() - 1);
  }
  const std::size_t phasors = n * slots_.size();
  frequency_hz_.resize(phasors);
  amplitude_.assign(n * group_of_.size(), 0.0);
  cos_state_.assign(phasors, 0.0);
  sin_state_.assign(phasors, 0.0);
  cos_step_.resize(phasors);
  sin_step_.resize(phasors);
  for (std::size_t g = 0; g < slots_.size(); ++g) {
    const TermLayout layout = MakeTermLayout(options, seed, trial_id, slots_[g]);
    if (g == 0) bandwidth_hz_ = layout.bandwidth_hz;  // the bands depend on the options alone
    for (std::size_t i = 0; i < n; ++i) {
      frequency_hz_[g * n + i] = layout.frequency_hz[i];
      const double w_dt = 2.0 * units::kPi * layout.frequency_hz[i] * options.time_step_s;
      cos_step_[g * n + i] = std::cos(w_dt);
      sin_step_[g * n + i] = std::sin(w_dt);
    }
  }
  Resync();
}

void CosineSynthesizer::SetPsd(std::size_t channel, std::span<const double> psd) {
  const std::size_t n = options_.term_count;
  DECKWAKE_DEMAND(channel < group_of_.size() && psd.size() == n);
  for (std::size_t i = 0; i < n; ++i) amplitude_[channel * n + i] = std::sqrt(2.0 * std::max(psd[i], 0.0) * bandwidth_hz_[i]);
}

void CosineSynthesizer::Resync() {
  const std::size_t n = options_.term_count;
  const double t = static_cast<double>(step_) * options_.time_step_s;
  for (std::size_t g = 0; g < slots_.size(); ++g) {
    // The phases are drawn again from Philox (the same draw as at construction): not kept between
    // resyncs, a few thousand steps apart. Nothing is allocated, and no libm is called (a resync
    // happens inside a trial's step loop): math::SinCos, exact floor.
    for (std::size_t i = 0; i < n; ++i) {
      // Whole cycles dropped before scaling by 2 pi keeps the phase accurate for long records.
      const double cycles = frequency_hz_[g * n + i] * t;
      const double theta = 2.0 * units::kPi * (cycles - std::floor(cycles)) + PhaseRad(TermWords(seed_, trial_id_, slots_[g], i));
      math::SinCos(theta, sin_state_[g * n + i], cos_state_[g * n + i]);
    }
  }
}

void CosineSynthesizer::Step(std::span<double> out) {
  DECKWAKE_DEMAND(out.size() == group_of_.size());
  const std::size_t n = options_.term_count;
  for (std::size_t g = 0; g < slots_.size(); ++g) {
    const std::size_t o = g * n;
    const std::vector<std::size_t>& channels = channels_of_[g];
    // A group's other channels read the phasors before its first one advances them.
    for (std::size_t k = 1; k < channels.size(); ++k) out[channels[k]] = CosineSum(n, &amplitude_[channels[k] * n], &cos_state_[o]);
    out[channels[0]] = SumAndAdvance(n, &amplitude_[channels[0] * n], &cos_state_[o], &sin_state_[o], &cos_step_[o], &sin_step_[o]);
  }
  ++step_;
  if (step_ % options_.resync_interval == 0) Resync();
}

std::size_t CosineSynthesizer::HeapBytes() const {
  const std::size_t doubles = frequency_hz_.capacity() + bandwidth_hz_.capacity() + amplitude_.capacity() + cos_state_.capacity() +
                              sin_state_.capacity() + cos_step_.capacity() + sin_step_.capacity();
  std::size_t indices = group_of_.capacity();
  for (const std::vector<std::size_t>& c : channels_of_) indices += c.capacity();
  return doubles * sizeof(double) + slots_.capacity() * sizeof(std::uint32_t) + indices * sizeof(std::size_t) +
         channels_of_.capacity() * sizeof(std::vector<std::size_t>);
}

}  // namespace deckwake::turbulence
