// Tests fits/linearization.h: A and B against central differences, the quasi-steady rigid-body
// model against the full model's rigid-body modes, and the signs of the classic derivatives.
#include "fits/linearization.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/units.h"
#include "engine/rotorcraft/quaternion.h"
#include "tests/support/test_aircraft.h"

namespace deckwake::fits {
namespace {

using namespace rotorcraft;

using testing::Level;

TEST(Linearization, MatricesMatchCentralDifferences) {
  const Aircraft a = testing::MakeTestAircraft();
  for (double v : {0.0, 100.0}) {
    const FlightCondition c = Level(v);
    const TrimResult t = Trim(a, c);
    ASSERT_TRUE(t.converged) << t.failure;
    const Linearization L = Linearize(a, c, t);
    ASSERT_EQ(L.A.size(), 20u);
    double x[20], u[4];
    EulerStateOfTrim(t, x);
    for (int i = 0; i < 4; ++i) u[i] = t.controls[i];
    // h = 1e-6 relative: truncation O(h^2) and round-off O(eps / h) below 1e-6 relative.
    for (int j = 0; j < 24; ++j) {
      double xp[20], xm[20], up[4], um[4], fp[20], fm[20];
      std::copy(x, x + 20, xp);
      std::copy(x, x + 20, xm);
      std::copy(u, u + 4, up);
      std::copy(u, u + 4, um);
      double* target_p = j < 20 ? &xp[j] : &up[j - 20];
      double* target_m = j < 20 ? &xm[j] : &um[j - 20];
      const double h = 1e-6 * std::max(1.0, std::abs(*target_p));
      *target_p += h;
      *target_m -= h;
      EvaluateEulerStateModel(a, c, xp, up, fp);
      EvaluateEulerStateModel(a, c, xm, um, fm);
      for (int i = 0; i < 20; ++i) {
        const double numeric = (fp[i] - fm[i]) / (2 * h);
        const double analytic = j < 20 ? L.A[i][j] : L.B[i][j - 20];
        EXPECT_NEAR(analytic, numeric, 1e-5 * (1 + std::abs(numeric))) << v << " kt: d " << L.state_names[i] << " / d " << j;
      }
    }
  }
}

TEST(Linearization, QuasiSteadyRotorKeepsTheRigidBodyModes) {
  // Residualising the fast rotor states (flapping ~Omega, inflow ~10/s) leaves the oscillatory
  // rigid-body modes (phugoid, Dutch roll, hover oscillations) and the spiral nearly unchanged: a
  // full-model eigenvalue within 10 % (+ 0.02/s). The roll and heave subsidences (real, faster than
  // 0.5/s) couple with the regressing flap and the dynamic inflow, which the quasi-steady rotor drops
  // (Padfield ch. 4: roll-flap coupling; dynamic inflow and heave damping): within 40 % for those.
  const Aircraft a = testing::MakeTestAircraft();
  for (double v : {0.0, 80.0}) {
    const FlightCondition c = Level(v);
    const Linearization L = Linearize(a, c, Trim(a, c));
    ASSERT_EQ(L.eigenvalues_rigid.size(), 8u);
    for (const auto& e : L.eigenvalues_rigid) {
      double nearest = 1e9;
      for (const auto& f : L.eigenvalues_full) nearest = std::min(nearest, std::abs(e - f));
      const bool subsidence = e.imag() == 0.0 && std::abs(e) > 0.5;
      const double bound = subsidence ? 0.4 * std::abs(e) : 0.1 * std::abs(e) + 0.02;
      EXPECT_LT(nearest, bound) << v << " kt: " << e;
    }
  }
}

TEST(Linearization, ModesAreEigenvectors) {
  // A v = lambda v for every reported mode, rigid and full (relative to the largest component, 1).
  const Aircraft a = testing::MakeTestAircraft();
  const FlightCondition c = Level(60);
  const Linearization L = Linearize(a, c, Trim(a, c));
  auto check = [](const std::vector<std::vector<double>>& A, const std::vector<std::complex<double>>& values,
                  const std::vector<std::vector<std::complex<double>>>& vectors) {
    ASSERT_EQ(values.size(), vectors.size());
    for (std::size_t k = 0; k < values.size(); ++k) {
      const auto& v = vectors[k];
      double largest = 0;
      for (const auto& x : v) largest = std::max(largest, std::abs(x));
      EXPECT_NEAR(largest, 1.0, 1e-12);
      for (std::size_t i = 0; i < v.size(); ++i) {
        std::complex<double> Av = 0;
        for (std::size_t j = 0; j < v.size(); ++j) Av += A[i][j] * v[j];
        EXPECT_LT(std::abs(Av - values[k] * v[i]), 1e-8 * (1 + std::abs(values[k]))) << k << " " << i;
      }
    }
  };
  check(L.A_rigid, L.eigenvalues_rigid, L.modes_rigid);
  check(L.A, L.eigenvalues_full, L.modes_full);
}

TEST(Linearization, ClassicDerivativesHaveThePhysicalSigns) {
  // Padfield ch. 4: speed and heave damping, pitch and roll damping, yaw damping are negative;
  // collective raises thrust (Z_theta0 < 0, up is -z).
  const Aircraft a = testing::MakeTestAircraft();
  for (double v : {0.0, 80.0}) {
    const FlightCondition c = Level(v);
    const Linearization L = Linearize(a, c, Trim(a, c));
    const auto& d = L.derivatives;
    EXPECT_LT(d.at("Xu"), 0) << v;
    EXPECT_LT(d.at("Zw"), 0) << v;
    EXPECT_LT(d.at("Mq"), 0) << v;
    EXPECT_LT(d.at("Lp"), 0) << v;
    EXPECT_LT(d.at("Nr"), 0) << v;
    EXPECT_LT(d.at("Yv"), 0) << v;
    EXPECT_LT(d.at("Z_theta0"), 0) << v;
  }
}

// The quasi-steady response of the nonlinear model to a body-state perturbation, found without the
// Jacobian algebra of Linearize: the body state is moved by `delta` along linear state j, the
// residualised rotor states are solved by Newton (finite-difference Jacobian) so that their rates
// vanish, the states in `held` stay at trim, and the body accelerations are returned.
std::vector<double> QuasiSteadyBodyRates(const Aircraft& a, const FlightCondition& c, const TrimResult& t, int j, double delta,
                                         const std::vector<int>& held) {
  double x[20], u[4], f[20];
  EulerStateOfTrim(t, x);
  for (int i = 0; i < 4; ++i) u[i] = t.controls[i];
  x[j] += delta;
  std::vector<int> rotor;
  for (int i = 9; i < 20; ++i)
    if (std::find(held.begin(), held.end(), i) == held.end()) rotor.push_back(i);
  const int n = static_cast<int>(rotor.size());
  auto residual = [&](Eigen::VectorXd& r) {
    EvaluateEulerStateModel(a, c, x, u, f);
    for (int k = 0; k < n; ++k) r[k] = f[rotor[k]];
  };
  Eigen::VectorXd r(n), rp(n);
  for (int iteration = 0; iteration < 20; ++iteration) {
    residual(r);
    Eigen::MatrixXd J(n, n);
    for (int k = 0; k < n; ++k) {
      const double h = 1e-7 * std::max(1.0, std::abs(x[rotor[k]]));
      x[rotor[k]] += h;
      residual(rp);
      x[rotor[k]] -= h;
      J.col(k) = (rp - r) / h;
    }
    const Eigen::VectorXd step = J.fullPivLu().solve(-r);
    for (int k = 0; k < n; ++k) x[rotor[k]] += step[k];
    if (step.norm() < 1e-13) break;
  }
  EvaluateEulerStateModel(a, c, x, u, f);
  return std::vector<double>(f, f + 6);
}

TEST(Linearization, BothDerivativeBasesAreTheQuasiSteadyResponseOfTheNonlinearModel) {
  // Each basis (linearization.h) against central differences of the nonlinear model with its rotor
  // states re-solved to their quasi-steady values: the model's own basis re-solves all of them,
  // the other holds lambda_s and lambda_c at trim. Tolerance: the difference quotient's O(h^2)
  // truncation and the Newton solve's round-off, well below 1e-4 relative at h = 1e-4. Both are
  // residualised from the low-frequency limit, the blades riding with the airframe: the model with
  // the hub's angular accelerations out of the flapping (linearization.h).
  const Aircraft a = testing::MakeTestAircraft();
  ASSERT_TRUE(a.main_rotor.flap_terms.hub_angular_acceleration);
  Aircraft slow = a;
  slow.main_rotor.flap_terms.hub_angular_acceleration = false;
  const char* names[6] = {"u", "v", "w", "p", "q", "r"};
  const char* rows[6] = {"X", "Y", "Z", "L", "M", "N"};
  for (double v : {0.0, 80.0}) {
    const FlightCondition c = Level(v);
    const TrimResult t = Trim(a, c);
    ASSERT_TRUE(t.converged) << t.failure;
    const Linearization L = Linearize(a, c, t);
    double xe[20];
    EulerStateOfTrim(t, xe);
    for (const bool held : {false, true}) {
      const std::vector<int> held_states = held ? std::vector<int>{16, 17} : std::vector<int>{};
      const auto& derivatives = held ? L.derivatives_harmonics_held : L.derivatives;
      for (int j : {3, 4, 5}) {  // p, q, r: where the inflow harmonics matter most
        const double h = 1e-4;
        const std::vector<double> fp = QuasiSteadyBodyRates(slow, c, t, j, h, held_states);
        const std::vector<double> fm = QuasiSteadyBodyRates(slow, c, t, j, -h, held_states);
        for (int i = 3; i < 6; ++i) {
          const double numeric = (fp[i] - fm[i]) / (2 * h);
          const double analytic = derivatives.at(std::string(rows[i]) + names[j]);
          EXPECT_NEAR(analytic, numeric, 1e-4 * (0.1 + std::abs(numeric)))
              << v << " kt, " << (held ? "harmonics held" : "own basis") << ": " << rows[i] << names[j];
        }
      }
    }
    // The bases differ: the residualised harmonics lower the effective Lock number, and a disc with
    // less aerodynamic damping lags a roll rate further (beta_1s ~ -16 p / (gamma Omega)), so its
    // hub spring resists harder: the own basis has the larger hover roll damping.
    if (v == 0) {
      EXPECT_LT(L.derivatives.at("Lp"), L.derivatives_harmonics_held.at("Lp"));
    }
  }
}

}  // namespace
}  // namespace deckwake::fits
