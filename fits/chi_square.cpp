#include "fits/chi_square.h"

#include <cmath>

#include "engine/core/demand.h"

namespace deckwake::fits {
namespace {
constexpr double kAsymptoticFrom = 16.0;  ///< recur upward until x >= this, then the asymptotic series
constexpr double kEpsilon = 1e-15;
constexpr int kMaxTerms = 10000;
}  // namespace

double Digamma(double x) {
  DECKWAKE_DEMAND(x > 0);
  double value = 0;
  for (; x < kAsymptoticFrom; x += 1.0) value -= 1.0 / x;  // psi(x) = psi(x + 1) - 1/x
  const double r = 1.0 / (x * x);
  return value + std::log(x) - 0.5 / x - r * (1.0 / 12 - r * (1.0 / 120 - r * (1.0 / 252 - r * (1.0 / 240))));
}

double Trigamma(double x) {
  DECKWAKE_DEMAND(x > 0);
  double value = 0;
  for (; x < kAsymptoticFrom; x += 1.0) value += 1.0 / (x * x);  // psi'(x) = psi'(x + 1) + 1/x^2
  const double r = 1.0 / (x * x);
  return value + 1.0 / x + 0.5 * r + (1.0 / x) * r * (1.0 / 6 - r * (1.0 / 30 - r * (1.0 / 42 - r * (1.0 / 30))));
}

double RegularisedLowerGamma(double a, double x) {
  DECKWAKE_DEMAND(a > 0 && x >= 0);
  if (x == 0) return 0.0;
  const double log_prefactor = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    // Series: P = x^a e^-x / Gamma(a + 1) sum_n x^n / ((a + 1) ... (a + n)).
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < kMaxTerms && std::abs(term) > kEpsilon * std::abs(sum); ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return std::exp(log_prefactor) * sum;
  }
  // Continued fraction for Q = 1 - P (modified Lentz).
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int i = 1; i < kMaxTerms; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEpsilon) break;
  }
  return 1.0 - std::exp(log_prefactor) * h;
}

}  // namespace deckwake::fits
