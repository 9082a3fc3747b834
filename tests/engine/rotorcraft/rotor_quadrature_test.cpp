// Tests engine/rotorcraft/rotor_quadrature.h: the nodes integrate what each rule is exact for.
#include "engine/rotorcraft/rotor_quadrature.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/units.h"

namespace deckwake::rotorcraft {
namespace {

constexpr double kRadius = 6.4, kRoot = 1.1, kTipLoss = 0.97;  // Lynx-like blade [m], [-]

RotorQuadrature Made(RotorQuadrature::RadialRule rule, int azimuth, int radial, double tip_loss = kTipLoss) {
  RotorQuadrature q;
  q.radial_rule = rule;
  q.azimuth_points = azimuth;
  q.radial_points = radial;
  MakeRotorQuadrature(q, kRadius, kRoot, tip_loss);
  return q;
}

TEST(RotorQuadrature, GaussIsExactForPolynomialsUpToDegreeTwoNMinusOneOverTheLiftingSpan) {
  const double b = kTipLoss * kRadius;
  for (int n = 1; n <= 16; ++n) {
    const RotorQuadrature q = Made(RotorQuadrature::RadialRule::kGauss, 8, n);
    ASSERT_EQ(q.radial_nodes, n + 1);  // B < 1: one drag-only node beyond B R
    for (int degree = 0; degree <= 2 * n - 1; ++degree) {
      double sum = 0;
      for (int j = 0; j < q.radial_nodes; ++j) sum += q.lifting[j] * q.width_m[j] * std::pow(q.r_m[j], degree);
      const double exact = (std::pow(b, degree + 1) - std::pow(kRoot, degree + 1)) / (degree + 1);
      EXPECT_NEAR(sum / exact, 1.0, 1e-12) << "n " << n << " degree " << degree;
    }
    for (int j = 0; j < n; ++j) {  // nodes inside the lifting span, increasing
      EXPECT_GT(q.r_m[j], kRoot);
      EXPECT_LT(q.r_m[j], b);
      if (j > 0) {
        EXPECT_GT(q.r_m[j], q.r_m[j - 1]);
      }
    }
    // The tip node carries drag over B R .. R and no lift; all widths cover root .. tip.
    EXPECT_EQ(q.lifting[n], 0.0);
    double span = 0;
    for (int j = 0; j < q.radial_nodes; ++j) span += q.width_m[j];
    EXPECT_NEAR(span, kRadius - kRoot, 1e-12);
  }
  // No tip loss: no extra node.
  EXPECT_EQ(Made(RotorQuadrature::RadialRule::kGauss, 8, 5, 1.0).radial_nodes, 5);
}

TEST(RotorQuadrature, MidpointsLiftOverTheLiftingSpanAndMatchTheEqualElements) {
  const RotorQuadrature q = Made(RotorQuadrature::RadialRule::kMidpoint, 16, 10);
  ASSERT_EQ(q.radial_nodes, 10);
  const double dr = (kRadius - kRoot) / 10;
  double lifting_span = 0;
  for (int j = 0; j < 10; ++j) {
    EXPECT_DOUBLE_EQ(q.r_m[j], kRoot + (j + 0.5) * dr);
    EXPECT_DOUBLE_EQ(q.width_m[j], dr);
    lifting_span += q.lifting[j] * q.width_m[j];
  }
  EXPECT_NEAR(lifting_span, kTipLoss * kRadius - kRoot, 1e-12);
  EXPECT_LT(q.lifting[9], 1.0);  // the tip element straddles B R
  EXPECT_EQ(q.lifting[8], 1.0);
}

TEST(RotorQuadrature, AzimuthAveragesHarmonicsBelowThePointCountToZero) {
  for (int n : {4, 8, 16, 64}) {
    const RotorQuadrature q = Made(RotorQuadrature::RadialRule::kGauss, n, 4);
    for (int harmonic = 1; harmonic < n; ++harmonic) {
      double c = 0, s = 0;
      for (int k = 0; k < n; ++k) {
        const double psi = std::atan2(q.sin_psi[k], q.cos_psi[k]);
        c += std::cos(harmonic * psi);
        s += std::sin(harmonic * psi);
      }
      EXPECT_NEAR(c / n, 0.0, 1e-13) << n << " points, harmonic " << harmonic;
      EXPECT_NEAR(s / n, 0.0, 1e-13) << n << " points, harmonic " << harmonic;
    }
    // ... and not the n-th (cos(n psi_k) = cos(pi (2k + 1)) = -1): the limit is stated, not hidden.
    double c = 0;
    for (int k = 0; k < n; ++k) c += std::cos(n * std::atan2(q.sin_psi[k], q.cos_psi[k]));
    EXPECT_NEAR(c / n, -1.0, 1e-12);
  }
}

TEST(RotorQuadrature, NamesTheRule) {
  EXPECT_EQ(RotorQuadratureName(Made(RotorQuadrature::RadialRule::kGauss, 8, 5)), "gauss 8 x 5");
  EXPECT_EQ(RotorQuadratureName(Made(RotorQuadrature::RadialRule::kMidpoint, 16, 10)), "midpoint 16 x 10");
}

}  // namespace
}  // namespace deckwake::rotorcraft
