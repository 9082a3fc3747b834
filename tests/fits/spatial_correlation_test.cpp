// Spatial correlation: coefficients and the separable exponential model recovered from records of
// known coherence, made here independently of deckwake's synthesis: AR(1) series driven by innovations
// correlated across a grid by Cholesky of a separable exponential matrix, from a fixed-seed
// std::mt19937_64 (equal AR(1) filters keep the innovations' correlation in their outputs).
//
// Bounds: Bartlett's formula, var(rho_hat) = (1 - rho^2)^2 / N x sum_l r(l)^2, with
// sum_l r(l)^2 = (1 + phi^2) / (1 - phi^2) for AR(1); 5 standard deviations. A length L = -d / ln rho
// then has relative standard deviation sigma_rho / (rho |ln rho|) (not reduced for averaging over the
// pairs, which share nodes).
#include "fits/spatial_correlation.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

namespace deckwake::fits {
namespace {

TEST(SpatialCorrelation, CostFunctionMatchesCentralDifferences) {
  for (double d : {1.0, 3.0})
    for (double log_l : {0.5, 2.0}) {
      const auto cost = MakeCorrelationCostFunction(d, 0.4);
      double residual = 0, jacobian = 0;
      const double* blocks[] = {&log_l};
      double* jacobians[] = {&jacobian};
      ASSERT_TRUE(cost->Evaluate(blocks, &residual, jacobians));
      auto f = [&](double x) { return std::exp(-d / std::exp(x)) - 0.4; };
      EXPECT_NEAR(residual, f(log_l), 1e-14);
      EXPECT_NEAR(jacobian, (f(log_l + 1e-6) - f(log_l - 1e-6)) / 2e-6, 1e-8);
    }
}

TEST(SpatialCorrelation, RecoversAKnownSeparableExponentialModel) {
  // A 3 x 3 x 2 grid spaced 3, 2.5 and 2 m; lengths (u) 9, 5 and 4 m; AR(1) with phi = 0.9.
  const std::vector<double> axes[3] = {{0, 3, 6}, {0, 2.5, 5}, {0, 2}};
  const double length[3] = {9, 5, 4}, phi = 0.9;
  std::vector<Vec3d> nodes;
  for (double x : axes[0])
    for (double y : axes[1])
      for (double z : axes[2]) nodes.push_back({x, y, z});
  const int n = static_cast<int>(nodes.size());
  turbulence::CorrelationModel truth;
  for (auto& row : truth.length_m) row = {length[0], length[1], length[2]};
  Eigen::MatrixXd r(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) r(a, b) = truth.Rho(0, nodes[a] - nodes[b]);
  const Eigen::MatrixXd l = r.llt().matrixL();
  std::mt19937_64 engine(11);
  auto normal = [&] {
    const double u1 = (static_cast<double>(engine() >> 11) + 1.0) * 0x1.0p-53, u2 = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * 3.141592653589793 * u2);
  };
  const std::size_t samples = 200000;
  std::vector<std::vector<double>> records(n, std::vector<double>(samples));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), z(n);
  for (std::size_t k = 0; k < samples; ++k) {
    for (int a = 0; a < n; ++a) z(a) = normal();
    x = phi * x + l * z;
    for (int a = 0; a < n; ++a) records[a][k] = x(a);
  }
  // Pairs along each axis, u component only (v and w copy it: the fit is per component).
  std::vector<airwake::CorrelationPair> pairs;
  const double sum_r2 = (1 + phi * phi) / (1 - phi * phi);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const Vec3d d = nodes[b] - nodes[a];
      int axis = -1;
      for (int i = 0; i < 3; ++i)
        if (d[i] > 0 && d[(i + 1) % 3] == 0 && d[(i + 2) % 3] == 0 && d[i] < 3.1) axis = i;
      if (axis < 0) continue;
      const double rho = CorrelationCoefficient(records[a], records[b]);
      const double expected = truth.Rho(0, d);
      const double sigma = (1 - expected * expected) * std::sqrt(sum_r2 / samples);
      EXPECT_NEAR(rho, expected, 5 * sigma) << "pair " << a << "-" << b;
      pairs.push_back({static_cast<std::size_t>(a), axis, d[axis], {rho, rho, rho}});
    }
  const turbulence::CorrelationModel fitted = FitCorrelationModel(pairs, "test");
  for (int i = 0; i < 3; ++i) {
    const double spacing = axes[i][1] - axes[i][0];
    const double rho = std::exp(-spacing / length[i]);
    const double sigma_rho = (1 - rho * rho) * std::sqrt(sum_r2 / samples);
    EXPECT_NEAR(fitted.length_m[0][i] / length[i], 1.0, 5 * sigma_rho / (rho * std::abs(std::log(rho)))) << "axis " << i;
  }
}

TEST(SpatialCorrelation, UncorrelatedAxesGetTheShortestLength) {
  std::vector<airwake::CorrelationPair> pairs{{0, 0, 3.0, {-0.01, 0.02, 0.0}}, {1, 0, 3.0, {-0.02, -0.01, 0.0}}};
  const turbulence::CorrelationModel m = FitCorrelationModel(pairs, "test");
  EXPECT_DOUBLE_EQ(m.length_m[0][0], 1e-3);  // no positive coefficient
  EXPECT_LT(m.length_m[1][0], 1.0);          // one tiny positive one: a short length
}

}  // namespace
}  // namespace deckwake::fits
