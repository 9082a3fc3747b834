#pragma once
// Counter-based random numbers (DESIGN.md, Randomness): Random123's Philox4x32-10 with
// key = study seed and counter = (trial id, stream, slot, draw index). A draw depends only on
// those four numbers, never on the clock, the thread or the SIMD lane, so any trial can be
// replayed alone and CPU and GPU draw the same words. The word -> uniform -> normal conversions
// are our own so that every platform turns the same words into the same numbers.
#include <Random123/philox.h>

#include <cmath>
#include <cstdint>

#include "engine/core/units.h"

namespace deckwake::random {

/// Named streams: each consumer of randomness draws from its own stream so that adding draws to
/// one never shifts another's numbers.
enum class Stream : std::uint32_t {
  kTurbulencePhases = 0,       ///< sum-of-cosines phases and frequency jitter (engine/turbulence)
  kFilterNoise = 1,            ///< spectral-filter white noise
  kInitialConditionScatter = 2,
  kShipMotionPhases = 3,
  kSyntheticDatabase = 4,      ///< `deckwake db synth`: synthetic measurement records
  kPilotRemnant = 5,           ///< the pilot's remnant (engine/pilot/pilot_remnant.h): slot 0..1, draw = time step
};

/// The four 32-bit words of one Philox4x32-10 block.
struct Words {
  std::uint32_t w[4];
};

/// Philox4x32-10 of counter (trial, stream, slot, draw) under a 64-bit key (the study seed).
inline Words PhiloxWords(std::uint64_t seed, std::uint64_t trial_id, Stream stream, std::uint32_t slot,
                         std::uint32_t draw) {
  using Philox = r123::Philox4x32;
  const Philox::key_type key = {{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)}};
  // Trial ids up to 2^32 fit word 0; the high half is folded into the stream word so that
  // distinct trials never share a counter.
  const Philox::ctr_type counter = {{static_cast<std::uint32_t>(trial_id),
                                     static_cast<std::uint32_t>(stream) | (static_cast<std::uint32_t>(trial_id >> 32) << 8),
                                     slot, draw}};
  const Philox::ctr_type out = Philox()(counter, key);
  return Words{{out[0], out[1], out[2], out[3]}};
}

/// Uniform in [0, 1) with 53 random bits from two words (exact in double, identical everywhere).
constexpr double UniformFromWords(std::uint32_t hi, std::uint32_t lo) {
  const std::uint64_t bits = (static_cast<std::uint64_t>(hi >> 5) << 26) | static_cast<std::uint64_t>(lo >> 6);
  return static_cast<double>(bits) * 0x1.0p-53;
}

/// Uniform in (0, 1]: safe as the argument of a logarithm.
constexpr double UniformOpenZeroFromWords(std::uint32_t hi, std::uint32_t lo) {
  return 1.0 - UniformFromWords(hi, lo);
}

/// Two independent standard normals from one block (Box-Muller on words 0..1 and 2..3).
struct NormalPair {
  double first;
  double second;
};
inline NormalPair NormalsFromWords(const Words& words) {
  const double u1 = UniformOpenZeroFromWords(words.w[0], words.w[1]);
  const double u2 = UniformFromWords(words.w[2], words.w[3]);
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * units::kPi * u2;
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

}  // namespace deckwake::random
