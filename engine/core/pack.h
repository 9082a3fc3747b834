#pragma once
// A SIMD pack: N lanes of double, one trial per lane (DESIGN.md: the hot physics is written once for
// any scalar type). Built on the compiler's vector types (GCC/Clang `vector_size`), so that +, -, *,
// / and comparisons are single vector instructions of the width the build targets (AVX-512: 8 lanes,
// AVX2: 4, SSE2: 2; kernels/ is compiled for DECKWAKE_SIMD, cmake/DeckwakeCompilerFlags.cmake) and, for wider or narrower N, split or joined
// by the compiler. Each lane rounds exactly as a scalar double would: IEEE operations, no FMA
// contraction (-ffp-contract=off), and the transcendental functions come from engine/core/
// vector_math.h, one branch-free source for double and packs, so that a pack's lane is bit for bit
// the scalar result.
#include <cstdint>

#include "engine/core/scalar.h"

#if defined(__AVX512F__) || defined(__AVX__) || defined(__SSE2__)
#include <immintrin.h>
#endif

namespace deckwake::simd {

// The compiler's vector types of N doubles (and N 64-bit integers for bit work and masks); spelled
// per N because GCC drops `vector_size` from an alias that depends on a template parameter.
template <int N>
struct VectorTypes;
#define DECKWAKE_VECTOR_TYPES(n)                                          \
  template <>                                                             \
  struct VectorTypes<n> {                                                 \
    typedef double Vec __attribute__((vector_size(8 * n)));               \
    typedef std::int64_t Bits __attribute__((vector_size(8 * n)));        \
    typedef std::uint64_t UBits __attribute__((vector_size(8 * n)));      \
  };
DECKWAKE_VECTOR_TYPES(1)
DECKWAKE_VECTOR_TYPES(2)
DECKWAKE_VECTOR_TYPES(4)
DECKWAKE_VECTOR_TYPES(8)
DECKWAKE_VECTOR_TYPES(16)
#undef DECKWAKE_VECTOR_TYPES

template <int N>
struct Pack {
  static constexpr int kLanes = N;
  using Vec = typename VectorTypes<N>::Vec;
  using Bits = typename VectorTypes<N>::Bits;
  using UBits = typename VectorTypes<N>::UBits;
  /// A lane mask: all bits set where true (what vector comparisons give).
  struct Mask {
    Bits v;
  };
  Vec v;

  Pack() : v{} {}
  // Broadcast as s - (+0), which is s for every s; s + (+0) would turn -0 into +0 and make a lane
  // differ from the scalar build in the sign of a zero.
  Pack(double s) : v(s - Vec{}) {}  // NOLINT: implicit, like a scalar constant
  static Pack FromVec(Vec x) {
    Pack p;
    p.v = x;
    return p;
  }
#define DECKWAKE_PACK_OP(op)                                                                 \
  friend Pack operator op(const Pack& a, const Pack& b) { return FromVec(a.v op b.v); }    \
  Pack& operator op##=(const Pack& b) {                                                     \
    v = v op b.v;                                                                           \
    return *this;                                                                           \
  }
  DECKWAKE_PACK_OP(+)
  DECKWAKE_PACK_OP(-)
  DECKWAKE_PACK_OP(*)
  DECKWAKE_PACK_OP(/)
#undef DECKWAKE_PACK_OP
  friend Pack operator-(const Pack& a) { return FromVec(-a.v); }
};

/// |x|: the sign bit cleared (exact).
template <int N>
Pack<N> abs(const Pack<N>& a) {
  using B = typename Pack<N>::Bits;
  return Pack<N>::FromVec((typename Pack<N>::Vec)((B)a.v & (B{} + 0x7fffffffffffffffLL)));  // NOLINT: vector bit casts
}

/// Correctly rounded square root, lane by lane (IEEE: the same bits as std::sqrt).
template <int N>
Pack<N> sqrt(const Pack<N>& a) {
#if defined(__AVX512F__)
#if defined(__clang__)
  if constexpr (N == 8) return Pack<N>::FromVec((typename Pack<N>::Vec)_mm512_sqrt_pd((__m512d)a.v));
#else
  // The masked builtin with every lane selected: GCC 12's _mm512_sqrt_pd warns on its own placeholder.
  if constexpr (N == 8)
    return Pack<N>::FromVec((typename Pack<N>::Vec)__builtin_ia32_sqrtpd512_mask((__v8df)a.v, (__v8df)a.v, (__mmask8)0xff, _MM_FROUND_CUR_DIRECTION));
#endif
#endif
#if defined(__AVX__)
  if constexpr (N == 4) return Pack<N>::FromVec((typename Pack<N>::Vec)_mm256_sqrt_pd((__m256d)a.v));
#endif
#if defined(__SSE2__)
  if constexpr (N == 2) return Pack<N>::FromVec((typename Pack<N>::Vec)_mm_sqrt_pd((__m128d)a.v));
#endif
  Pack<N> r;
  for (int i = 0; i < N; ++i) r.v[i] = __builtin_sqrt(a.v[i]);
  return r;
}

}  // namespace deckwake::simd

namespace deckwake {
template <int N>
inline constexpr bool kIsPack<simd::Pack<N>> = true;

/// The pack width of the vector unit this translation unit is compiled for: 8 lanes with AVX-512, 4
/// with AVX, 2 with SSE2, 1 otherwise. Only kernels/ is compiled for the DECKWAKE_SIMD instruction
/// set (cmake/DeckwakeCompilerFlags.cmake); ask kernels/ for its width, not this constant.
#if defined(__AVX512F__)
inline constexpr int kNativeLanes = 8;
inline constexpr const char* kNativeIsa = "avx512";
#elif defined(__AVX__)
inline constexpr int kNativeLanes = 4;
inline constexpr const char* kNativeIsa = "avx2";
#elif defined(__SSE2__)
inline constexpr int kNativeLanes = 2;
inline constexpr const char* kNativeIsa = "sse2";
#else
inline constexpr int kNativeLanes = 1;
inline constexpr const char* kNativeIsa = "portable";
#endif
using NativePack = simd::Pack<kNativeLanes>;

}  // namespace deckwake
