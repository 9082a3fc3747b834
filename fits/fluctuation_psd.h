#pragma once
// Step a of seed 000 sec. 3.1 b: the PSD of the measured velocity fluctuations. A record's mean is
// removed, the fluctuation is normalised by the free-stream speed where one is given (u / U, the
// database's convention: docs/ship_database_format.md sec. 4.3), and its one-sided PSD is estimated by
// Welch's method (fits/welch.h, Hann window, 50 % overlap). The DC and Nyquist bins are dropped: the
// first is emptied by the mean removal, the second has half the degrees of freedom.
#include <cstddef>
#include <span>

#include "fits/psd_fit.h"

namespace deckwake::fits {

/// The default segment: the largest power of two with at least 8 segments in the record, which gives
/// 15 half-overlapping segments and about 28 degrees of freedom, as the shipped tables have.
std::size_t DefaultSegmentLength(std::size_t sample_count);

/// PSD of (samples - mean) / free_stream_mps (free_stream_mps = 1 leaves the unit as it is), with the
/// Welch estimate's equivalent degrees of freedom. @throws InputError (via Welch's checks, prefixed by
/// `where`) for a record shorter than one segment or a segment shorter than 8 samples.
MeasuredPsd FluctuationPsd(std::span<const double> samples, double sample_rate_hz, double free_stream_mps,
                           std::size_t segment_length, const std::string& where);

}  // namespace deckwake::fits
