#include "fits/fluctuation_psd.h"

#include <stdexcept>
#include <vector>

#include "engine/core/input_error.h"
#include "fits/welch.h"

namespace deckwake::fits {

std::size_t DefaultSegmentLength(std::size_t sample_count) {
  std::size_t segment = 8;
  while (segment * 2 * 8 <= sample_count) segment *= 2;
  return segment;
}

MeasuredPsd FluctuationPsd(std::span<const double> samples, double sample_rate_hz, double free_stream_mps,
                           std::size_t segment_length, const std::string& where) {
  if (segment_length < 8)
    throw InputError(where + ": segment", std::to_string(segment_length) + " samples", "must be at least 8 samples");
  if (samples.size() < segment_length)
    throw InputError(where, std::to_string(samples.size()) + " samples",
                     "must hold at least one Welch segment of " + std::to_string(segment_length) + " samples");
  double mean = 0;
  for (double v : samples) mean += v;
  mean /= static_cast<double>(samples.size());
  std::vector<double> fluctuation(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) fluctuation[i] = (samples[i] - mean) / free_stream_mps;
  WelchOptions options;
  options.sample_rate_hz = sample_rate_hz;
  options.segment_length = segment_length;
  options.overlap_fraction = 0.5;
  PsdEstimate estimate;
  try {
    estimate = EstimatePsdWelch(fluctuation, options);
  } catch (const std::invalid_argument& e) {
    throw InputError(where, "the record", e.what());
  }
  MeasuredPsd psd;
  psd.degrees_of_freedom = estimate.equivalent_degrees_of_freedom;
  for (std::size_t k = 1; k + 1 < estimate.frequency_hz.size(); ++k) {
    psd.frequency_hz.push_back(estimate.frequency_hz[k]);
    psd.density.push_back(estimate.density[k]);
  }
  return psd;
}

}  // namespace deckwake::fits
