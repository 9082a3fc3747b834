#pragma once
// The transcendental functions of the hot loop, written once and branch-free for double, SIMD packs
// (engine/core/pack.h) and ceres::Jet, so that a pack's lane is bit for bit the scalar result (issue 9:
// the scalar build and the SIMD build of a kernel agree exactly) and CUDA device code can reuse it.
// The system libm rounds differently from one function and library version to the next and has no
// vector form, so it is used only at set-up.
//
// Method (each polynomial is a plain Taylor series, truncated where the next term falls under
// 1e-17 of the result on the reduced interval; accuracy measured in tests/engine/core/
// vector_math_test.cpp, within a few ulp of libm over the stated domains):
//   Sin, Cos: x = n pi/2 + r, |r| <= pi/4, n = round(2x/pi), r by a three-part Cody-Waite reduction
//     (pi/2 split into 32-bit pieces, so n * piece is exact for |n| < 2^21: |x| < 3e6); sin r to
//     r^15, cos r to r^16; the quadrant n mod 4 picks and signs them.
//   Atan: |x| > 1 by atan x = pi/2 - atan(1/x); then atan z = c + atan((z - tan c)/(1 + z tan c))
//     with c in {0, pi/8, pi/4} chosen so that the argument is within tan(pi/16) = 0.199; series to
//     t^23. Atan2 adds the quadrant; Asin(x) = Atan2(x, sqrt((1 - x)(1 + x))).
//   Exp: x = n ln2 + r, |r| <= ln2/2 (ln2 in two parts), series to r^13, times 2^n built from the
//     exponent bits; x < -708 gives 0 and x > 709 saturates at e^709.
//   Log: x = m 2^e, m in [sqrt(1/2), sqrt(2)) from the exponent bits, log m = 2 atanh s with
//     s = (m - 1)/(m + 1), |s| <= 0.172, series to s^21. Defined for positive x (NaN elsewhere).
//   Pow(x, y) = Exp(y Log x) for x > 0, and 0 for x = 0.  Tanh x = sign(x) (1 - e)/(1 + e), e = exp(-2|x|).
//   Sqrt is the hardware's correctly rounded square root (identical bits in scalar and vector form);
//   Hypot(x, y) = Sqrt(x^2 + y^2).
// The rounding n = round(v) uses the 1.5 * 2^52 shift ((v + s) - s, ties to even, |v| < 2^51): one
// add and one subtract, the same in every lane width. NaN propagates through every function.
// For ceres::Jet the value is the double function's (so a trim and the trial that flies from it
// evaluate the same model) and the derivative the analytic one.
#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "engine/core/pack.h"
#include "engine/core/scalar.h"

namespace deckwake::math {

/// ceres::Jet and alike: a value member `a` and a derivative vector `v` (detected, not included).
template <typename T>
concept JetLike = !kIsPack<T> && requires(const T& x) {
  x.a;
  x.v;
};

namespace detail {

inline constexpr double kRoundShift = 6755399441055744.0;  // 1.5 * 2^52
inline constexpr double kTwoTo52 = 4503599627370496.0;
inline constexpr double kPi = 3.141592653589793;
inline constexpr double kPiOver2 = 1.5707963267948966;
inline constexpr double kPiOver4 = 0.7853981633974483;
inline constexpr double kPiOver8 = 0.39269908169872414;
inline constexpr double kTwoOverPi = 0.6366197723675814;
// pi/2 = hi + mid + lo, hi and mid with 32-bit significands.
inline constexpr double kPiOver2Hi = 1.5707963267341256;
inline constexpr double kPiOver2Mid = 6.077100506303966e-11;
inline constexpr double kPiOver2Lo = 2.0222662487959506e-21;
inline constexpr double kTanPiOver16 = 0.198912367379658;
inline constexpr double kTan3PiOver16 = 0.6681786379192989;
inline constexpr double kTanPiOver8 = 0.41421356237309503;  // sqrt(2) - 1
inline constexpr double kInvLn2 = 1.4426950408889634;
// ln 2 = hi + lo, hi with a 32-bit significand.
inline constexpr double kLn2Hi = 0.6931471806019545;
inline constexpr double kLn2Lo = -4.2009150726810846e-11;
inline constexpr double kSqrt2 = 1.4142135623730951;
inline constexpr double kMinNormal = 2.2250738585072014e-308;

// The arithmetic types the plain kernels run on: double and packs of double.
template <typename T>
concept Plain = std::is_same_v<T, double> || kIsPack<T>;

/// round(v) to the nearest integer, ties to even, for |v| < 2^51.
template <Plain T>
T Round(const T& v) {
  return (v + T(kRoundShift)) - T(kRoundShift);
}

/// 2^n for an integer-valued n in [-1022, 1023], built from the exponent bits (exact).
template <Plain T>
T PowerOfTwo(const T& n) {
  const T biased = n + T(kTwoTo52 + 1023.0);  // 2^52 + (n + 1023): the integer in the low bits
  if constexpr (kIsPack<T>) {
    using U = typename T::UBits;
    return T::FromVec((typename T::Vec)((U)biased.v << 52));  // NOLINT: vector bit casts
  } else {
    return std::bit_cast<double>(std::bit_cast<std::uint64_t>(biased) << 52);
  }
}

/// floor(log2 x) for a positive normal x, from its exponent bits (exact).
template <Plain T>
T ExponentOf(const T& x) {
  constexpr std::int64_t kTwoTo52Bits = 0x4330000000000000LL;
  if constexpr (kIsPack<T>) {
    using B = typename T::Bits;
    const B biased = ((B)x.v >> 52) & (B{} + 0x7ff);                               // NOLINT
    return T::FromVec((typename T::Vec)(biased | (B{} + kTwoTo52Bits))) - T(kTwoTo52 + 1023.0);  // NOLINT
  } else {
    const std::int64_t biased = (std::bit_cast<std::int64_t>(x) >> 52) & 0x7ff;
    return std::bit_cast<double>(biased | kTwoTo52Bits) - (kTwoTo52 + 1023.0);
  }
}

template <Plain T>
T Negate(const T& x, const auto& mask) {
  return Select(mask, -x, x);
}

template <Plain T>
void SinCos(const T& x, T& sin_x, T& cos_x) {
  const T n = Round(x * T(kTwoOverPi));
  const T r = ((x - n * T(kPiOver2Hi)) - n * T(kPiOver2Mid)) - n * T(kPiOver2Lo);
  const T r2 = r * r;
  T ps = T(-7.647163731819816e-13);
  ps = ps * r2 + T(1.6059043836821613e-10);
  ps = ps * r2 + T(-2.505210838544172e-08);
  ps = ps * r2 + T(2.7557319223985893e-06);
  ps = ps * r2 + T(-0.0001984126984126984);
  ps = ps * r2 + T(0.008333333333333333);
  ps = ps * r2 + T(-0.16666666666666666);
  const T sin_r = r + r * r2 * ps;
  T pc = T(4.779477332387385e-14);
  pc = pc * r2 + T(-1.1470745597729725e-11);
  pc = pc * r2 + T(2.08767569878681e-09);
  pc = pc * r2 + T(-2.755731922398589e-07);
  pc = pc * r2 + T(2.48015873015873e-05);
  pc = pc * r2 + T(-0.001388888888888889);
  pc = pc * r2 + T(0.041666666666666664);
  pc = pc * r2 + T(-0.5);
  const T cos_r = T(1) + r2 * pc;
  // q = n - 4 round(n / 4) in {-2, -1, 0, 1, 2} is the quadrant n mod 4 (q = -1: 3, q = +-2: 2). Odd
  // quadrants swap sin and cos; sin is negative in quadrants 2 and 3 (q -2, -1, 2), cos in quadrants
  // 1 and 2 (q -2, 1, 2). Each test is one comparison of a square: branch-free in every lane.
  const T q = n - T(4) * Round(n * T(0.25));
  const T q_square = q * q;                          // 1 in the odd quadrants, 0 or 4 in the even
  const T sin_key = (q - T(0.5)) * (q - T(0.5));     // >= 2.25 for q in {-2, -1, 2}, 0.25 otherwise
  const T cos_key = (q + T(0.5)) * (q + T(0.5));     // >= 2.25 for q in {-2, 1, 2}, 0.25 otherwise
  const auto odd = Both(AtLeast(q_square, 0.5), LessThan(q_square, 1.5));
  sin_x = Negate(Select(odd, cos_r, sin_r), AtLeast(sin_key, 1.0));
  cos_x = Negate(Select(odd, sin_r, cos_r), AtLeast(cos_key, 1.0));
}

template <Plain T>
T Atan(const T& x) {
  using simd::abs;
  using std::abs;
  const T a = abs(x);
  const auto inv = GreaterThan(a, 1.0);
  const T z = Select(inv, T(1) / a, a);
  const auto mid = AtLeast(z, kTanPiOver16), high = AtLeast(z, kTan3PiOver16);
  const T tan_c = Select(high, T(1), Select(mid, T(kTanPiOver8), T(0)));
  const T c = Select(high, T(kPiOver4), Select(mid, T(kPiOver8), T(0)));
  const T t = (z - tan_c) / (T(1) + z * tan_c);
  const T t2 = t * t;
  T p = T(-0.043478260869565216);
  p = p * t2 + T(0.047619047619047616);
  p = p * t2 + T(-0.05263157894736842);
  p = p * t2 + T(0.058823529411764705);
  p = p * t2 + T(-0.06666666666666667);
  p = p * t2 + T(0.07692307692307693);
  p = p * t2 + T(-0.09090909090909091);
  p = p * t2 + T(0.1111111111111111);
  p = p * t2 + T(-0.14285714285714285);
  p = p * t2 + T(0.2);
  p = p * t2 + T(-0.3333333333333333);
  const T atan_z = c + (t + t * t2 * p);
  return Negate(Select(inv, T(kPiOver2) - atan_z, atan_z), LessThan(x, 0.0));
}

template <Plain T>
T Atan2(const T& y, const T& x) {
  T r = Atan(y / x);
  r = Select(LessThan(x, 0.0), r + Select(LessThan(y, 0.0), T(-kPi), T(kPi)), r);
  // x = 0 (y / x is +-inf, or NaN for y = 0): +-pi/2 by the sign of y, 0 for y = 0.
  const auto x_zero = IsZero(x);
  const T on_axis = Select(LessThan(y, 0.0), T(-kPiOver2), Select(GreaterThan(y, 0.0), T(kPiOver2), T(0)));
  return Select(x_zero, on_axis, r);
}

template <Plain T>
T Exp(const T& x) {
  T xc = Select(GreaterThan(x, 709.0), T(709), x);
  xc = Select(LessThan(xc, -708.0), T(-708), xc);
  const T n = Round(xc * T(kInvLn2));
  const T r = (xc - n * T(kLn2Hi)) - n * T(kLn2Lo);
  T p = T(1.6059043836821613e-10);
  p = p * r + T(2.08767569878681e-09);
  p = p * r + T(2.505210838544172e-08);
  p = p * r + T(2.755731922398589e-07);
  p = p * r + T(2.7557319223985893e-06);
  p = p * r + T(2.48015873015873e-05);
  p = p * r + T(0.0001984126984126984);
  p = p * r + T(0.001388888888888889);
  p = p * r + T(0.008333333333333333);
  p = p * r + T(0.041666666666666664);
  p = p * r + T(0.16666666666666666);
  p = p * r + T(0.5);
  p = p * r + T(1);
  p = p * r + T(1);
  return Select(LessThan(x, -708.0), T(0), p * PowerOfTwo(n));
}

template <Plain T>
T Log(const T& x) {
  const T xc = Select(LessThan(x, kMinNormal), T(kMinNormal), x);
  T e = ExponentOf(xc);
  T m = (xc * PowerOfTwo(T(1) - e)) * T(0.5);  // in [1, 2), exact (2^(1-e) stays normal for every e)
  const auto big = AtLeast(m, kSqrt2);
  m = Select(big, m * T(0.5), m);
  e = Select(big, e + T(1), e);
  const T s = (m - T(1)) / (m + T(1));
  const T s2 = s * s;
  T p = T(0.09523809523809523);
  p = p * s2 + T(0.10526315789473684);
  p = p * s2 + T(0.11764705882352941);
  p = p * s2 + T(0.13333333333333333);
  p = p * s2 + T(0.15384615384615385);
  p = p * s2 + T(0.18181818181818182);
  p = p * s2 + T(0.2222222222222222);
  p = p * s2 + T(0.2857142857142857);
  p = p * s2 + T(0.4);
  p = p * s2 + T(0.6666666666666666);
  p = p * s2 + T(2);
  const T log_x = e * T(kLn2Hi) + (e * T(kLn2Lo) + s * p);
  // Zero, negative and subnormal x have no logarithm here (NaN); NaN stays NaN.
  return Select(LessThan(x, kMinNormal), T(std::numeric_limits<double>::quiet_NaN()), log_x);
}

template <Plain T>
T Pow(const T& x, const T& y) {
  const T r = Exp(y * Log(x));
  return Select(Both(AtLeast(x, 0.0), LessThan(x, kMinNormal)), T(0), r);
}

template <Plain T>
T Tanh(const T& x) {
  using simd::abs;
  using std::abs;
  const T e = Exp(T(-2) * abs(x));
  return Negate((T(1) - e) / (T(1) + e), LessThan(x, 0.0));
}

// A Jet with value `value` and derivative `slope` times x's.
template <typename J>
J ChainRule(const J& x, double value, double slope) {
  J r = x;
  r.a = value;
  r.v = slope * x.v;
  return r;
}

}  // namespace detail

template <typename T>
T Sin(const T& x) {
  if constexpr (JetLike<T>) {
    double s, c;
    detail::SinCos(x.a, s, c);
    return detail::ChainRule(x, s, c);
  } else {
    T s, c;
    detail::SinCos(x, s, c);
    return s;
  }
}

template <typename T>
T Cos(const T& x) {
  if constexpr (JetLike<T>) {
    double s, c;
    detail::SinCos(x.a, s, c);
    return detail::ChainRule(x, c, -s);
  } else {
    T s, c;
    detail::SinCos(x, s, c);
    return c;
  }
}

/// sin x and cos x with one argument reduction.
template <typename T>
void SinCos(const T& x, T& sin_x, T& cos_x) {
  if constexpr (JetLike<T>) {
    sin_x = Sin(x);
    cos_x = Cos(x);
  } else {
    detail::SinCos(x, sin_x, cos_x);
  }
}

template <typename T>
T Sqrt(const T& x) {
  using simd::sqrt;
  using std::sqrt;
  return sqrt(x);  // IEEE correctly rounded (ceres::Jet: std::sqrt of the value, analytic derivative)
}

/// sqrt(x^2 + y^2) from the correctly rounded square root (the same bits on every platform, unlike
/// the libm's hypot, whose algorithm changed between glibc versions); no rescaling, so for
/// |x|, |y| < 1e150.
template <typename T>
T Hypot(const T& x, const T& y) {
  return Sqrt(x * x + y * y);
}

template <typename T>
T Atan(const T& x) {
  if constexpr (JetLike<T>) {
    return detail::ChainRule(x, detail::Atan(x.a), 1.0 / (1.0 + x.a * x.a));
  } else {
    return detail::Atan(x);
  }
}

template <typename T>
T Atan2(const T& y, const T& x) {
  if constexpr (JetLike<T>) {
    // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)
    const double r2 = x.a * x.a + y.a * y.a;
    T r = y;
    r.a = detail::Atan2(y.a, x.a);
    r.v = (x.a / r2) * y.v - (y.a / r2) * x.v;
    return r;
  } else {
    return detail::Atan2(y, x);
  }
}

template <typename T>
T Asin(const T& x) {
  if constexpr (JetLike<T>) {
    const double c = std::sqrt((1.0 - x.a) * (1.0 + x.a));
    return detail::ChainRule(x, detail::Atan2(x.a, c), 1.0 / c);
  } else {
    return detail::Atan2(x, Sqrt((T(1) - x) * (T(1) + x)));
  }
}

template <typename T>
T Exp(const T& x) {
  if constexpr (JetLike<T>) {
    const double e = detail::Exp(x.a);
    return detail::ChainRule(x, e, e);
  } else {
    return detail::Exp(x);
  }
}

template <typename T>
T Log(const T& x) {
  if constexpr (JetLike<T>) {
    return detail::ChainRule(x, detail::Log(x.a), 1.0 / x.a);
  } else {
    return detail::Log(x);
  }
}

/// x^y for a constant exponent y (x > 0; 0 for x = 0).
template <typename T>
T Pow(const T& x, double y) {
  if constexpr (JetLike<T>) {
    const double p = detail::Pow(x.a, y);
    return detail::ChainRule(x, p, x.a > 0 ? y * p / x.a : 0.0);
  } else {
    return detail::Pow(x, T(y));
  }
}

template <typename T>
T Tanh(const T& x) {
  if constexpr (JetLike<T>) {
    const double t = detail::Tanh(x.a);
    return detail::ChainRule(x, t, 1.0 - t * t);
  } else {
    return detail::Tanh(x);
  }
}

}  // namespace deckwake::math
