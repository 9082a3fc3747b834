#include "kernels/fp64_peak.h"

#include <algorithm>
#include <chrono>

#include "engine/core/pack.h"

#if defined(__x86_64__) && (defined(__AVX512F__) || defined(__AVX__))
#include <immintrin.h>
#endif

namespace deckwake::kernels {
namespace {

using Lanes = simd::Pack<kNativeLanes>;
using Vec = Lanes::Vec;
// Independent dependency chains per loop: more than the FP units times their latency (2 x 4 on the
// cores seen here), so that throughput, not latency, bounds the loop, and few enough to stay in
// registers with the two constants (32 vector registers with AVX-512, 16 below it).
constexpr int kChains = kNativeLanes == 8 ? 16 : 12;
constexpr long kIterations = 1 << 20;

// [s] the shortest of the timed chunks of `body` (each kIterations iterations, about a millisecond),
// run for at least `seconds` and at least three times.
template <typename Body>
double ShortestChunk(double seconds, Body&& body) {
  double best = 1e300, spent = 0;
  for (int chunk = 0; chunk < 3 || spent < seconds; ++chunk) {
    const auto t0 = std::chrono::steady_clock::now();
    body();
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, t);
    spent += t;
    if (chunk > 1000) break;
  }
  return best;
}

// Keeps a result alive so that the compiler cannot drop the loop that made it.
void Sink(const Vec& v) {
  volatile double sink = 0;
  for (int i = 0; i < kNativeLanes; ++i) sink = sink + v[i];
}

#if defined(__x86_64__) && defined(__GNUC__) && (defined(__AVX512F__) || defined(__AVX__))
#define DECKWAKE_FUSED_LOOP 1
// One fused multiply-add per lane at the build's width. An AVX2 build has no -mfma: these two are
// compiled for FMA on top of the build's set (the attribute adds to it) and run where the CPU has it.
__attribute__((target("fma"))) inline Vec FusedMultiplyAdd(const Vec& x, const Vec& m, const Vec& a) {
#if defined(__AVX512F__)
  return (Vec)_mm512_fmadd_pd((__m512d)x, (__m512d)m, (__m512d)a);  // NOLINT: vector casts
#else
  return (Vec)_mm256_fmadd_pd((__m256d)x, (__m256d)m, (__m256d)a);  // NOLINT: vector casts
#endif
}

// The fused loop: x <- x m + a moves each chain towards a / (1 - m) = 0.01 (about a tenth of the way
// over a chunk); the values stay normal throughout.
__attribute__((target("fma"))) void FusedChunk() {
  Vec x[kChains];
  for (int c = 0; c < kChains; ++c) x[c] = Lanes(1.0 + c).v;
  const Vec m = Lanes(0.9999999).v, a = Lanes(1e-9).v;
  for (long i = 0; i < kIterations; ++i)
    for (int c = 0; c < kChains; ++c) x[c] = FusedMultiplyAdd(x[c], m, a);
  Vec s = x[0];
  for (int c = 1; c < kChains; ++c) s = s + x[c];
  Sink(s);
}

bool HasFused() {
#if defined(__AVX512F__)
  return true;
#else
  return __builtin_cpu_supports("fma");
#endif
}
#endif

}  // namespace

Fp64Peak MeasureFp64Peak(double seconds) {
  Fp64Peak peak;
  const double chunk_flops = static_cast<double>(kIterations) * kChains * kNativeLanes;
  // Half the chains multiply by a factor just under one, half add a small constant: the values stay
  // normal over any number of iterations (0.9999999^2^20 = 0.90).
  const double add_multiply_s = ShortestChunk(seconds / 2, [] {
    Vec x[kChains];
    for (int c = 0; c < kChains; ++c) x[c] = Lanes(1.0 + c).v;
    const Vec m = Lanes(0.9999999).v, a = Lanes(1e-9).v;
    for (long i = 0; i < kIterations; ++i) {
      for (int c = 0; c < kChains / 2; ++c) x[c] = x[c] * m;
      for (int c = kChains / 2; c < kChains; ++c) x[c] = x[c] + a;
    }
    Vec s = x[0];
    for (int c = 1; c < kChains; ++c) s = s + x[c];
    Sink(s);
  });
  peak.add_multiply_flops_per_s = chunk_flops / add_multiply_s;
#if defined(DECKWAKE_FUSED_LOOP)
  if (HasFused()) peak.fused_flops_per_s = 2 * chunk_flops / ShortestChunk(seconds / 2, FusedChunk);
#endif
  return peak;
}

}  // namespace deckwake::kernels
