#pragma once
// Mathematical models S(f) of a one-sided power spectral density, fitted to measured PSDs (seed 000
// sec. 3.1 b, step b: "identification of a mathematical model (S) fitting the experimental PSD") and,
// for the rational family, realised as a spectral filter (seed 001, "Database Implementation Issues").
//
// Every family is written as log S(f) of unconstrained parameters, so that a fit in log space keeps
// S > 0 by construction and the same templated code serves double and ceres::Jet (exact Jacobians).
// Units follow the data: with fluctuations normalised by the free stream (u / V) S is in 1/Hz.
//
// Families (docs/psd_identification.md gives each formula with its source):
// - von Karman (ESDU 85020; the atmosphere model of engine/airwake/boundary_layer.h): with T = L / U,
//     longitudinal S(f) = 4 s2 T / (1 + 70.8 (f T)^2)^(5/6),
//     transverse   S(f) = 2 s2 T (1 + 188.7 (f T)^2) / (1 + 70.8 (f T)^2)^(11/6),
//   whose integral over f >= 0 is exactly the variance s2. Parameters: ln s2, ln T.
// - rational of order n: S(f) = |H(j 2 pi f)|^2, H(s) = g N(s) / D(s), deg D = n, deg N = n - 1, D and
//   N products of second-order sections s^2 + 2 zeta w s + w^2 (and one first-order section s + w when
//   the degree is odd), w = 2 pi f_n. With f_n > 0 and zeta > 0 by construction (log parameters) every
//   pole and zero lies in the open left half-plane: H is stable and minimum-phase, so each fitted model is
//   also a filter (fits/spectral_filter_realization.h). A lightly damped pole pair carries a shedding
//   peak; zeta > 1 gives two real poles. Parameters: ln g, then per pole section ln f_n [, ln zeta],
//   then per zero section the same.
// - peaks with K band-limited peaks: a low-frequency plateau A0 / (1 + (f / f0)^2) plus K second-order
//   band-pass peaks A_k (2 zeta_k x)^2 / ((1 - x^2)^2 + (2 zeta_k x)^2), x = f / f_k, each of height A_k at
//   f_k. Parameters: ln A0, ln f0, then per peak ln A_k, ln f_k, ln zeta_k.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/core/units.h"

namespace deckwake::fits {

enum class PsdFamily { kVonKarman = 0, kRational, kPeaks };
inline constexpr const char* kPsdFamilyNames[3] = {"vonkarman", "rational", "peaks"};

/// Which member of a family: its order, and the von Karman form.
struct PsdModelShape {
  PsdFamily family = PsdFamily::kRational;
  int order = 1;             ///< rational: poles n (1..kMaxRationalOrder); peaks: peak count K; von Karman: 1
  bool transverse = false;   ///< von Karman only: the v / w form instead of the u form

  int ParameterCount() const;
  /// Rational only: the sections of D (poles, degree n) and N (zeros, degree n - 1).
  int PoleQuadratics() const { return order / 2; }
  bool PoleLinear() const { return order % 2 == 1; }
  int ZeroQuadratics() const { return (order - 1) / 2; }
  bool ZeroLinear() const { return (order - 1) % 2 == 1; }
};

inline constexpr int kMaxRationalOrder = 6;
inline constexpr int kMaxPeakCount = 4;
inline constexpr double kVonKarmanA = 70.8;   ///< (2 pi 1.339)^2, ESDU's von Karman constant
inline constexpr double kVonKarmanB = 188.7;  ///< transverse numerator constant (8/3 x 70.8)

namespace detail {
// ln |j w + w1|^2 and ln |(j w)^2 + 2 zeta w0 (j w) + w0^2|^2 for w0 = exp(ln_w0), zeta = exp(ln_zeta).
template <typename T>
T LogLinearSection(const T& ln_w0, double w) {
  using std::exp;
  using std::log;
  const T w0 = exp(ln_w0);
  return log(w0 * w0 + w * w);
}
template <typename T>
T LogQuadraticSection(const T& ln_w0, const T& ln_zeta, double w) {
  using std::exp;
  using std::log;
  const T w0 = exp(ln_w0), zeta = exp(ln_zeta);
  const T real = w0 * w0 - w * w;
  const T imag = 2.0 * zeta * w0 * w;
  return log(real * real + imag * imag);
}
}  // namespace detail

/// ln S(f) of the model with parameters p (shape.ParameterCount() of them). Frequencies of the rational
/// sections are parametrised in Hz (ln f_n) and used as w = 2 pi f_n.
template <typename T>
T LogPsd(const PsdModelShape& shape, const T* p, double f_hz) {
  using std::exp;
  using std::log;
  switch (shape.family) {
    case PsdFamily::kVonKarman: {
      const T time_s = exp(p[1]);
      const T x2 = (f_hz * time_s) * (f_hz * time_s);
      if (!shape.transverse) return log(4.0) + p[0] + p[1] - (5.0 / 6.0) * log(1.0 + kVonKarmanA * x2);
      return log(2.0) + p[0] + p[1] + log(1.0 + kVonKarmanB * x2) - (11.0 / 6.0) * log(1.0 + kVonKarmanA * x2);
    }
    case PsdFamily::kRational: {
      const double w = 2.0 * units::kPi * f_hz;
      const T ln_two_pi = T(std::log(2.0 * units::kPi));
      T value = 2.0 * p[0];
      int i = 1;
      // Poles, then zeros: quadratic sections first, then the first-order one.
      for (int s = 0; s < shape.PoleQuadratics(); ++s, i += 2)
        value -= detail::LogQuadraticSection(T(p[i] + ln_two_pi), p[i + 1], w);
      if (shape.PoleLinear()) value -= detail::LogLinearSection(T(p[i++] + ln_two_pi), w);
      for (int s = 0; s < shape.ZeroQuadratics(); ++s, i += 2)
        value += detail::LogQuadraticSection(T(p[i] + ln_two_pi), p[i + 1], w);
      if (shape.ZeroLinear()) value += detail::LogLinearSection(T(p[i++] + ln_two_pi), w);
      return value;
    }
    case PsdFamily::kPeaks: {
      const T x0 = f_hz / exp(p[1]);
      T sum = exp(p[0]) / (1.0 + x0 * x0);
      for (int k = 0; k < shape.order; ++k) {
        const T* q = p + 2 + 3 * k;
        const T x = f_hz / exp(q[1]);
        const T two_zeta_x = 2.0 * exp(q[2]) * x;
        const T one_minus = 1.0 - x * x;
        sum += exp(q[0]) * two_zeta_x * two_zeta_x / (one_minus * one_minus + two_zeta_x * two_zeta_x);
      }
      return log(sum);
    }
  }
  return T(0);
}

/// A rational model's sections, in parameter order: pole quadratics, the pole first-order section, zero
/// quadratics, the zero first-order section. `zeta` is 0 for a first-order section.
struct RationalSection {
  bool pole = true;
  bool quadratic = true;
  double f_hz = 0;  ///< [Hz] natural (or corner) frequency
  double zeta = 0;  ///< [-] damping ratio of a quadratic
};
std::vector<RationalSection> RationalSections(const PsdModelShape& shape, const std::vector<double>& p);

/// S(f) for double parameters.
inline double Psd(const PsdModelShape& shape, const std::vector<double>& p, double f_hz) {
  return std::exp(LogPsd(shape, p.data(), f_hz));
}

/// Display name: "vonkarman", "rational(4)", "peaks(2)".
std::string PsdModelName(const PsdModelShape& shape);

}  // namespace deckwake::fits
