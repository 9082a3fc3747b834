#pragma once
// Turbulence synthesis as a sum of cosines with random phases (seed 000 sec. 3.1 b, after [4]):
//   u(t) = sum_i a_i cos(2 pi f_i t + phi_i),  a_i = sqrt(2 S1(f_i) df_i)
// for the one-sided PSD S1 (seed 000 writes 2 sum sqrt(S df) for a two-sided S: the same variance).
//
// Terms: the band [f_min, f_max] is cut into term_count log-spaced bands; term i sits at a random
// frequency inside band i (jitter) with a random phase, both from Philox (key = seed, counter =
// (trial, kTurbulencePhases, channel, term)) - never the clock. Jittered frequencies are
// incommensurate, so the record never repeats (an equally spaced sum repeats after 1/df). How many
// terms a duration and bandwidth need: docs/turbulence_synthesis.md.
//
// The phasors advance by rotation (cosine_recurrence.h); every resync_interval steps they are reset
// from the exact phase 2 pi f_i t_k + phi_i, so round-off cannot accumulate over long trials and a
// step's value depends only on its index.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace deckwake::turbulence {

struct SynthesisOptions {
  std::size_t term_count = 256;       ///< terms per channel
  double min_frequency_hz = 0.01;     ///< [Hz] lower edge of the lowest band, > 0
  double max_frequency_hz = 5.0;      ///< [Hz] upper edge of the highest band
  double time_step_s = 0.05;          ///< [s]
  std::size_t resync_interval = 4096; ///< steps between exact phase resets
};

/// Validates options; @throws InputError naming the option (`where` prefixes the names).
void ValidateSynthesisOptions(const SynthesisOptions& options, const std::string& where);

/// Frequencies, bandwidths and phases of one channel's terms.
struct TermLayout {
  std::vector<double> frequency_hz;  ///< [Hz] f_i, increasing
  std::vector<double> bandwidth_hz;  ///< [Hz] df_i
  std::vector<double> phase_rad;     ///< [rad] phi_i in [0, 2 pi)
};
TermLayout MakeTermLayout(const SynthesisOptions& options, std::uint64_t seed, std::uint64_t trial_id,
                          std::uint32_t channel);

/// Several channels (points x components) advanced together, one value per channel per step.
/// Channels given the same Philox slot (identical phases at several points) have the same terms:
/// they share one set of frequencies and phasors, advanced once, each channel keeping its own
/// amplitudes (the memory and the work of a point's phasors are then spent once, not per point, and
/// every channel's value is the one it would have alone, bit for bit). Memory is allocated at
/// construction only: Step() allocates nothing.
class CosineSynthesizer {
 public:
  /// Channel c uses Philox slot `channel_slots[c]` (e.g. point x 3 + component).
  CosineSynthesizer(const SynthesisOptions& options, std::uint64_t seed, std::uint64_t trial_id,
                    std::span<const std::uint32_t> channel_slots);

  std::size_t channel_count() const { return group_of_.size(); }
  std::size_t term_count() const { return options_.term_count; }
  /// [Hz] channel c's term frequencies f_i, increasing (held: the wake's PSD is evaluated there).
  std::span<const double> frequency_hz(std::size_t channel) const {
    return {frequency_hz_.data() + group_of_[channel] * options_.term_count, options_.term_count};
  }
  /// [Hz] the terms' bandwidths df_i, the same for every channel (the log bands of the options).
  std::span<const double> bandwidth_hz() const { return bandwidth_hz_; }
  /// Channel c's whole layout, phases included, made again from its Philox slot (set-up and tests;
  /// the synthesiser keeps only what each step needs).
  TermLayout layout(std::size_t channel) const { return MakeTermLayout(options_, seed_, trial_id_, slots_[group_of_[channel]]); }

  /// Channel c's term amplitudes a_i [unit], as last set.
  std::span<const double> amplitudes(std::size_t channel) const {
    return {amplitude_.data() + channel * options_.term_count, options_.term_count};
  }

  /// Sets channel c's amplitudes from its one-sided PSD [unit^2/Hz] at layout(c).frequency_hz.
  void SetPsd(std::size_t channel, std::span<const double> psd_at_terms);

  /// Values of every channel at the current step into `out` (channel_count values), then advances.
  void Step(std::span<double> out);

  /// [bytes] the heap memory the synthesiser holds (its layouts, amplitudes and phasors).
  std::size_t HeapBytes() const;

 private:
  void Resync();

  SynthesisOptions options_;
  std::uint64_t seed_ = 0, trial_id_ = 0;
  std::vector<std::uint32_t> slots_;                   // group -> its Philox slot
  std::vector<std::size_t> group_of_;                  // channel -> its slot's group
  std::vector<std::vector<std::size_t>> channels_of_;  // group -> its channels, in channel order
  std::vector<double> frequency_hz_;                   // group-major
  std::vector<double> bandwidth_hz_;                   // shared by every group
  std::vector<double> amplitude_;                      // channel-major
  std::vector<double> cos_state_, sin_state_, cos_step_, sin_step_;  // group-major
  std::uint64_t step_ = 0;
};

}  // namespace deckwake::turbulence
