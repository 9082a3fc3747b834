#pragma once
// One core's measured double-precision throughput at the kernels' pack width: the denominator of
// "fraction of peak" for the FLOP counts of tests/benchmarks/count_flops.py (issue 9). Measured, not
// read from a data sheet: the clock the core actually runs at under the benchmark, turbo or not, is
// what the kernel gets too.
#include <optional>

namespace deckwake::kernels {

struct Fp64Peak {
  /// [flop/s] independent adds and multiplies: the most the kernels' code can reach, which is built
  /// without fused multiply-add contraction (cmake/DeckwakeCompilerFlags.cmake, for bit parity).
  double add_multiply_flops_per_s = 0;
  /// [flop/s] independent fused multiply-adds (two flops each), where the CPU has them (AVX-512, or
  /// FMA beside AVX2): the hardware's peak.
  std::optional<double> fused_flops_per_s;
};

/// Runs the two loops for about `seconds` of wall time together, on the calling thread; each rate is
/// its loop's fastest chunk (about a millisecond each, the least disturbed).
Fp64Peak MeasureFp64Peak(double seconds);

}  // namespace deckwake::kernels
