// Special functions against published values (Abramowitz & Stegun tables 6.1, 6.3 and 26.7) and exact
// identities.
#include "fits/chi_square.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace deckwake::fits {
namespace {

constexpr double kTight = 1e-12;

TEST(ChiSquare, DigammaMatchesKnownValues) {
  // psi(1) = -gamma (Euler-Mascheroni), psi(1/2) = -gamma - 2 ln 2, psi(n + 1) = psi(n) + 1/n.
  EXPECT_NEAR(Digamma(1.0), -std::numbers::egamma, kTight);
  EXPECT_NEAR(Digamma(0.5), -std::numbers::egamma - 2.0 * std::log(2.0), kTight);
  EXPECT_NEAR(Digamma(14.0), -std::numbers::egamma + [] { double h = 0; for (int k = 1; k < 14; ++k) h += 1.0 / k; return h; }(), kTight);
}

TEST(ChiSquare, TrigammaMatchesKnownValues) {
  // psi'(1) = pi^2 / 6, psi'(1/2) = pi^2 / 2.
  const double pi2 = std::numbers::pi * std::numbers::pi;
  EXPECT_NEAR(Trigamma(1.0), pi2 / 6.0, kTight);
  EXPECT_NEAR(Trigamma(0.5), pi2 / 2.0, kTight);
  EXPECT_NEAR(Trigamma(20.0), Trigamma(21.0) + 1.0 / 400.0, kTight);
}

TEST(ChiSquare, RegularisedGammaMatchesClosedForms) {
  // a = 1: P = 1 - e^-x; a = 1/2: P = erf(sqrt(x)); chi2 with 2 dof: 1 - e^(-x/2).
  for (double x : {0.01, 0.5, 1.0, 2.0, 5.0, 30.0}) {
    EXPECT_NEAR(RegularisedLowerGamma(1.0, x), 1.0 - std::exp(-x), kTight) << x;
    EXPECT_NEAR(RegularisedLowerGamma(0.5, x), std::erf(std::sqrt(x)), kTight) << x;
    // a = 2: P = 1 - (1 + x) e^-x (series and continued-fraction branches both).
    EXPECT_NEAR(RegularisedLowerGamma(2.0, x), 1.0 - (1.0 + x) * std::exp(-x), kTight) << x;
  }
  EXPECT_EQ(RegularisedLowerGamma(3.0, 0.0), 0.0);
  // A & S table 26.7: chi-square upper 5 % point for 28 dof is 41.337.
  EXPECT_NEAR(RegularisedLowerGamma(14.0, 41.337 / 2.0), 0.95, 1e-4);
}

}  // namespace
}  // namespace deckwake::fits
