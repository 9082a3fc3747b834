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
  /// [flop/s] independent fused multiply-adds (two flops each), where the instruction set has them:
  /// the hardware's peak.
  std::optional<double> fused_flops_per_s;
};

/// Runs each loop for about `seconds` of wall time (best of three chunks) on the calling thread.
Fp64Peak MeasureFp64Peak(double seconds);

}  // namespace deckwake::kernels
