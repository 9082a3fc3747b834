// Tests fits/pilot_loop_analysis.h: the loop-breaking algebra against transfer functions written out
// by hand for one loop and for an inner/outer pair, the crossover search, the closed-loop eigenvalues
// with no pilot (the aircraft's own, plus the pilot's integrators and the human's poles) and their
// convergence in the number of delay sections; the accelerated trim's hover limit.
#include "fits/pilot_loop_analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/rotorcraft/aircraft_io.h"
#include "fits/dense_solvers.h"
#include "fits/pilot_gain_synthesis.h"
#include "fits/trim.h"

namespace deckwake::fits {
namespace {

using Complex = std::complex<double>;
using namespace pilot::gain;

class PilotLoopAnalysisTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    aircraft_ = new rotorcraft::Aircraft(rotorcraft::LoadAircraft(std::string(DECKWAKE_SOURCE_DIR) + "/studies/aircraft/lynx.json"));
    const FlightCondition hover;
    const TrimResult trim = Trim(*aircraft_, hover);
    plant_ = new LinearPilotPlant(MakeLinearPilotPlant(*aircraft_, Linearize(*aircraft_, hover, trim), trim, 0.0));
  }
  static void TearDownTestSuite() {
    delete plant_;
    delete aircraft_;
  }
  static rotorcraft::Aircraft* aircraft_;
  static LinearPilotPlant* plant_;
};
rotorcraft::Aircraft* PilotLoopAnalysisTest::aircraft_ = nullptr;
LinearPilotPlant* PilotLoopAnalysisTest::plant_ = nullptr;

// Plant outputs and sticks, as in pilot_loop_analysis.h.
constexpr int kVx = 3, kTheta = 7, kPsi = 8, kQ = 10, kR = 11;
constexpr int kLon = 1, kPed = 3;

TEST_F(PilotLoopAnalysisTest, TheHessenbergResponseIsTheDenseSolve) {
  // PlantResponse works in the plant's Hessenberg coordinates; C (j w I - A)^-1 B solved densely is
  // the definition it must equal, down to rounding.
  const int n = static_cast<int>(plant_->A.rows());
  for (double w : {0.01, 0.3, 2.0, 9.0, 50.0}) {
    const Eigen::MatrixXcd jwI_A = Complex(0, w) * Eigen::MatrixXcd::Identity(n, n) - plant_->A.cast<Complex>();
    const Eigen::MatrixXcd dense = plant_->C.cast<Complex>() * jwI_A.fullPivLu().solve(plant_->B.cast<Complex>());
    const Eigen::MatrixXcd P = PlantResponse(*plant_, w);
    // Both are backward stable: they agree to the rounding error times the condition of j w I - A
    // (large near w = 0, where the CG position and heading are pure integrators).
    const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXcd>(jwI_A).singularValues();
    const double condition = sigma(0) / sigma(n - 1);
    EXPECT_LT((P - dense).norm(), 10 * n * std::numeric_limits<double>::epsilon() * condition * dense.norm()) << w << " condition " << condition;
  }
}

TEST_F(PilotLoopAnalysisTest, AllLoopsAtOnceEqualEachLoopBrokenAlone) {
  pilot::HumanOperatorParameters human;
  PilotGainPoint g{};
  g[kPitch] = 40.0, g[kPitchLead] = 0.6, g[kPitchIntegral] = 0.5;
  g[kVelocityX] = -0.3, g[kVelocityIntegralX] = 0.05, g[kVelocityLeadX] = 0.3, g[kPositionX] = 0.2;
  g[kHeading] = 30.0, g[kHeadingLead] = 0.4, g[kHeadingIntegral] = 0.2;
  g[kRoll] = 20.0, g[kRollLead] = 0.3, g[kVerticalSpeed] = 5.0, g[kPositionZ] = 0.5;
  for (double w : {0.1, 0.7, 2.0}) {
    const std::array<Complex, kPilotLoopCount> all = LoopTransfers(PlantResponse(*plant_, w), g, human, w);
    for (int k = 0; k < kPilotLoopCount; ++k) {
      const Complex alone = LoopTransfer(*plant_, g, human, static_cast<PilotLoop>(k), w);
      EXPECT_LE(std::abs(all[k] - alone), 1e-12 * (1.0 + std::abs(alone))) << kPilotLoopNames[k] << " at " << w;
    }
  }
}

TEST_F(PilotLoopAnalysisTest, OneLoopAloneIsItsPilotRowTimesThePlant) {
  pilot::HumanOperatorParameters human;
  PilotGainPoint g{};
  g[kHeading] = 30.0;
  g[kHeadingLead] = 0.4;
  g[kHeadingIntegral] = 0.2;
  for (double w : {0.1, 0.7, 2.0, 6.0}) {
    const Eigen::MatrixXcd P = PlantResponse(*plant_, w);
    const Complex jw(0, w), H = std::exp(-jw * human.delay_s) / (1.0 + jw * human.neuromuscular_lag_s);
    const Complex expected = H * g[kHeading] * ((1.0 + g[kHeadingIntegral] / jw) * P(kPsi, kPed) + g[kHeadingLead] * P(kR, kPed));
    const Complex L = LoopTransfer(*plant_, g, human, PilotLoop::kHeading, w);
    EXPECT_NEAR(std::abs(L - expected), 0.0, 1e-10 * std::abs(expected)) << w;
  }
}

TEST_F(PilotLoopAnalysisTest, AnOuterLoopSeesItsInnerLoopClosed) {
  // Pitch attitude inside the longitudinal velocity loop: L_v = Kv (1 + Ki/s + Td s) / g x
  // (v per pitch command with the attitude loop closed).
  pilot::HumanOperatorParameters human;
  PilotGainPoint g{};
  g[kPitch] = 40.0;
  g[kPitchLead] = 0.6;
  g[kPitchIntegral] = 0.5;
  g[kVelocityX] = -0.3;
  g[kVelocityIntegralX] = 0.05;
  g[kVelocityLeadX] = 0.3;
  const double g0 = rotorcraft::kGravity_mps2;
  for (double w : {0.2, 0.6, 1.5}) {
    const Eigen::MatrixXcd P = PlantResponse(*plant_, w);
    const Complex jw(0, w), H = std::exp(-jw * human.delay_s) / (1.0 + jw * human.neuromuscular_lag_s);
    const Complex pi_theta = 1.0 + g[kPitchIntegral] / jw;
    // stick = H Ktheta (pi (theta_c - theta) - T q), theta = P_theta stick, q = P_q stick.
    const Complex stick_per_command = H * g[kPitch] * pi_theta / (1.0 + H * g[kPitch] * (pi_theta * P(kTheta, kLon) + g[kPitchLead] * P(kQ, kLon)));
    const Complex expected = g[kVelocityX] * (1.0 + g[kVelocityIntegralX] / jw + g[kVelocityLeadX] * jw) / g0 * P(kVx, kLon) * stick_per_command;
    const Complex L = LoopTransfer(*plant_, g, human, PilotLoop::kLongitudinalVelocity, w);
    EXPECT_NEAR(std::abs(L - expected), 0.0, 1e-9 * std::abs(expected)) << w;
  }
}

TEST_F(PilotLoopAnalysisTest, MeasuredCrossoversAreWhereTheLoopGainIsOne) {
  pilot::HumanOperatorParameters human;
  PilotGainPoint g{};
  g[kHeading] = 30.0;
  g[kHeadingLead] = 0.4;
  const std::array<LoopMeasurement, kPilotLoopCount> m = MeasureLoops(*plant_, g, human);
  const LoopMeasurement& heading = m[static_cast<int>(PilotLoop::kHeading)];
  ASSERT_GT(heading.crossover_rad_s, 0);
  const Complex L = LoopTransfer(*plant_, g, human, PilotLoop::kHeading, heading.crossover_rad_s);
  EXPECT_NEAR(std::abs(L), 1.0, 1e-10);
  EXPECT_NEAR(heading.phase_margin_deg, 180.0 + std::arg(L) * 180.0 / 3.141592653589793 - (std::arg(L) > 0 ? 360.0 : 0.0), 1e-9);
  ASSERT_FALSE(heading.falling_rad_s.empty());
  EXPECT_EQ(heading.falling_rad_s.front(), heading.crossover_rad_s);
  // Loops with no gain never reach |L| = 1.
  EXPECT_EQ(m[static_cast<int>(PilotLoop::kPitchAttitude)].crossings, 0);
}

TEST_F(PilotLoopAnalysisTest, TheAcceleratedTrimInHoverIsTheRigidBodysAttitudeAndTheHeaveControl) {
  // In hover a constant horizontal acceleration takes the attitude that tilts the thrust by a / g and
  // no stick (the thrust's tilt is all it needs: rates, so the hub moment, stay zero), to the model's
  // couplings; a vertical one takes the collective the quasi-steady heave control derivative gives,
  // Z_collective per % of stick with the rotor residualised (linearization.h: computed apart, from
  // the rotor's low-frequency limit), to its couplings. Lynx (the fixture's hover).
  const AccelerationSensitivity s = AcceleratedTrimSensitivity(*plant_);
  const double g0 = rotorcraft::kGravity_mps2;
  constexpr int kRoll = 0, kPitch = 1, kStick = 2, kCollective = 2;
  EXPECT_NEAR(s(kPitch, 0) * -g0, 1.0, 0.01);  // nose down accelerates forward
  EXPECT_NEAR(s(kRoll, 1) * g0, 1.0, 0.01);    // right wing down accelerates right
  EXPECT_LT(std::abs(s(kPitch, 1)) * g0, 0.01);
  EXPECT_LT(std::abs(s(kRoll, 0)) * g0, 0.01);
  for (int stick = 0; stick < rotorcraft::kStickCount; ++stick)
    for (int axis = 0; axis < 2; ++axis) EXPECT_LT(std::abs(s(kStick + stick, axis)), 0.05) << stick << " " << axis;
  const double z_collective_mps2_per_pct = plant_->B_quasi_steady(1, kCollective);  // rows u w q theta v p phi r
  EXPECT_LT(s(kStick + kCollective, 2), 0.0);  // accelerating down (z down): less collective
  EXPECT_NEAR(s(kStick + kCollective, 2) * z_collective_mps2_per_pct, 1.0, 0.02);
}

TEST_F(PilotLoopAnalysisTest, WithoutAPilotTheClosedLoopIsTheAircraftPlusIntegratorsAndHumanPoles) {
  pilot::HumanOperatorParameters human;
  const std::vector<Complex> closed = ClosedLoopEigenvalues(*plant_, PilotGainPoint{}, human, 4);
  const Eigen::VectorXcd open = Eigenvalues(plant_->A);
  EXPECT_EQ(closed.size(), static_cast<std::size_t>(plant_->A.rows() + 6 + 4 * (4 + 1)));
  // Every aircraft eigenvalue is there.
  for (int i = 0; i < open.size(); ++i) {
    double nearest = 1e9;
    for (const Complex& c : closed) nearest = std::min(nearest, std::abs(c - open[i]));
    EXPECT_LT(nearest, 1e-6 * std::max(1.0, std::abs(open[i]))) << open[i];
  }
  // The lag poles -1/T_N.
  int lags = 0;
  for (const Complex& c : closed) lags += std::abs(c - Complex(-1.0 / human.neuromuscular_lag_s, 0)) < 1e-3 ? 1 : 0;  // a fourfold pole
  EXPECT_EQ(lags, 4);
  // The hover's unstable phugoid is there: unflown, the aircraft is unstable.
  EXPECT_GT(UnstableCount(closed), 0);
}

TEST_F(PilotLoopAnalysisTest, DelaySectionsDoNotMoveTheRightmostModes) {
  // The synthesised hover pilot (fits/pilot_gain_synthesis.h), every loop closed.
  const PilotDesignTargets targets;
  const pilot::HumanOperatorParameters& human = targets.human;
  const PilotGainPoint g = SolveLoopGains(*plant_, targets, targets.crossover_rad_s);
  // The rightmost eigenvalues (those that decide stability), apart from the unused integrators' zeros.
  auto rightmost = [&](int order) {
    std::vector<Complex> e = ClosedLoopEigenvalues(*plant_, g, human, order);
    std::vector<double> re;
    for (const Complex& c : e)
      if (std::abs(c) > 1e-6) re.push_back(c.real());
    std::sort(re.rbegin(), re.rend());
    re.resize(8);
    return re;
  };
  const std::vector<double> a = rightmost(8), b = rightmost(32);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 2e-3 * std::abs(b[i])) << i;
}

TEST(LeastDampedMode, PicksTheLeastDampedModeBelowTheCheckFrequency) {
  // Modes written out: a pair at 2 rad/s damped 0.3, a pair at 0.5 rad/s damped 0.6, a real mode, an
  // integrator without gain at the origin (left out), and a pair at 20 rad/s damped 0.05 (above the
  // check frequency: left out, as the delay sections' poles are).
  auto pair = [](double w, double zeta) { return Complex(-zeta * w, w * std::sqrt(1 - zeta * zeta)); };
  const std::vector<Complex> e = {pair(2, 0.3), std::conj(pair(2, 0.3)), pair(0.5, 0.6), std::conj(pair(0.5, 0.6)),
                                  Complex(-3, 0),  Complex(0, 0),          pair(20, 0.05), std::conj(pair(20, 0.05))};
  const std::vector<ClosedLoopMode> modes = ModesBelow(e);  // the two upper poles and the real one
  ASSERT_EQ(modes.size(), 3u);
  EXPECT_NEAR(modes[2].damping_ratio, 1.0, 1e-15);
  EXPECT_NEAR(modes[2].frequency_rad_s, 3.0, 1e-15);
  const ClosedLoopMode m = LeastDampedMode(e);
  EXPECT_NEAR(m.frequency_rad_s, 2.0, 1e-12);
  EXPECT_NEAR(m.damping_ratio, 0.3, 1e-12);
  EXPECT_GT(m.eigenvalue.imag(), 0.0);  // the upper one of the pair
  // An unstable pair has a negative damping ratio and is the least damped.
  std::vector<Complex> unstable = e;
  unstable.push_back(Complex(0.1, 1.0));
  EXPECT_LT(LeastDampedMode(unstable).damping_ratio, 0.0);
  // With nothing below the check frequency: a mode of damping 1.
  EXPECT_EQ(LeastDampedMode({pair(20, 0.05)}).damping_ratio, 1.0);
}

TEST_F(PilotLoopAnalysisTest, TheClosedLoopMatrixHasTheClosedLoopEigenvalues) {
  const PilotDesignTargets targets;
  const PilotGainPoint g = SolveLoopGains(*plant_, targets, targets.crossover_rad_s);
  const Eigen::MatrixXd A = ClosedLoopMatrix(*plant_, g, targets.human);
  ASSERT_EQ(A.rows(), plant_->A.rows() + 6 + 4 * (8 + 1));
  const Eigen::VectorXcd direct = Eigenvalues(A);
  const std::vector<Complex> e = ClosedLoopEigenvalues(*plant_, g, targets.human);
  ASSERT_EQ(e.size(), static_cast<std::size_t>(A.rows()));
  for (int i = 0; i < A.rows(); ++i) EXPECT_EQ(e[static_cast<std::size_t>(i)], direct[i]);
}

}  // namespace
}  // namespace deckwake::fits
