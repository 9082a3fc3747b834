#include "fits/pilot_loop_analysis.h"

#include <algorithm>
#include <cmath>

#include "engine/core/demand.h"
#include "engine/core/units.h"
#include "engine/frames/rotation.h"
#include "engine/rotorcraft/rotorcraft_model.h"
#include "fits/dense_solvers.h"

namespace deckwake::fits {
namespace {

using Complex = std::complex<double>;

// Linear-state indices (fits/linearization.h: u v w p q r phi theta psi, then the rotor states).
constexpr int kLinearStates = 20, kPlantStates = 23;
// Plant outputs.
enum Output { kPx, kPy, kPz, kVx, kVy, kVz, kPhi, kTheta, kPsi, kP, kQ, kR };
// The signal a stick is (kStickNames order: lateral, longitudinal, collective, pedal).
constexpr int kSignalOfStick[rotorcraft::kStickCount] = {static_cast<int>(PilotLoop::kRollAttitude),
                                                         static_cast<int>(PilotLoop::kPitchAttitude),
                                                         static_cast<int>(PilotLoop::kVerticalSpeed),
                                                         static_cast<int>(PilotLoop::kHeading)};

constexpr int S(PilotLoop l) { return static_cast<int>(l); }

// The pilot's linear laws at frequency w: signal_k = F_k y + G_k signals (docs/pilot_model.md; the
// same structure as pilot::PilotCommand, references and feed-forward at zero).
void PilotRows(const PilotGainPoint& g, const pilot::HumanOperatorParameters& human, double w,
               Eigen::Matrix<Complex, kPilotLoopCount, kPlantOutputCount>& F,
               Eigen::Matrix<Complex, kPilotLoopCount, kPilotLoopCount>& G) {
  using namespace pilot::gain;
  const Complex jw(0.0, w);
  const Complex H = std::exp(-jw * human.delay_s) / (1.0 + jw * human.neuromuscular_lag_s);
  auto pi = [&](int integral) { return 1.0 + g[integral] / jw; };  // (1 + Ki / s)
  const double g0 = rotorcraft::kGravity_mps2;
  F.setZero();
  G.setZero();
  // Longitudinal.
  F(S(PilotLoop::kLongitudinalPosition), kPx) = -g[kPositionX];
  const Complex kvx = g[kVelocityX] * pi(kVelocityIntegralX) / g0;
  G(S(PilotLoop::kLongitudinalVelocity), S(PilotLoop::kLongitudinalPosition)) = kvx;
  F(S(PilotLoop::kLongitudinalVelocity), kVx) = -kvx - g[kVelocityX] * g[kVelocityLeadX] * jw / g0;
  G(S(PilotLoop::kPitchAttitude), S(PilotLoop::kLongitudinalVelocity)) = H * g[kPitch] * pi(kPitchIntegral);
  F(S(PilotLoop::kPitchAttitude), kTheta) = -H * g[kPitch] * pi(kPitchIntegral);
  F(S(PilotLoop::kPitchAttitude), kQ) = -H * g[kPitch] * g[kPitchLead];
  // Lateral.
  F(S(PilotLoop::kLateralPosition), kPy) = -g[kPositionY];
  const Complex kvy = g[kVelocityY] * pi(kVelocityIntegralY) / g0;
  G(S(PilotLoop::kLateralVelocity), S(PilotLoop::kLateralPosition)) = kvy;
  F(S(PilotLoop::kLateralVelocity), kVy) = -kvy - g[kVelocityY] * g[kVelocityLeadY] * jw / g0;
  G(S(PilotLoop::kRollAttitude), S(PilotLoop::kLateralVelocity)) = H * g[kRoll] * pi(kRollIntegral);
  F(S(PilotLoop::kRollAttitude), kPhi) = -H * g[kRoll] * pi(kRollIntegral);
  F(S(PilotLoop::kRollAttitude), kP) = -H * g[kRoll] * g[kRollLead];
  // Vertical.
  F(S(PilotLoop::kHeight), kPz) = -g[kPositionZ];
  const Complex kw = H * g[kVerticalSpeed] * pi(kVerticalSpeedIntegral);
  G(S(PilotLoop::kVerticalSpeed), S(PilotLoop::kHeight)) = kw;
  F(S(PilotLoop::kVerticalSpeed), kVz) = -kw;
  // Heading.
  F(S(PilotLoop::kHeading), kPsi) = -H * g[kHeading] * pi(kHeadingIntegral);
  F(S(PilotLoop::kHeading), kR) = -H * g[kHeading] * g[kHeadingLead];
}

}  // namespace

LinearPilotPlant MakeLinearPilotPlant(const rotorcraft::Aircraft& aircraft, const Linearization& lin, const TrimResult& trim,
                                      double airspeed_mps) {
  LinearPilotPlant p;
  p.airspeed_mps = airspeed_mps;
  p.A = Eigen::MatrixXd::Zero(kPlantStates, kPlantStates);
  Eigen::MatrixXd B_blade = Eigen::MatrixXd::Zero(kPlantStates, 4);
  for (int i = 0; i < kLinearStates; ++i) {
    for (int j = 0; j < kLinearStates; ++j) p.A(i, j) = lin.A[i][j];
    for (int j = 0; j < 4; ++j) B_blade(i, j) = lin.B[i][j];
  }
  // CG position in W (trim heading 0): p' = R_WB(phi, theta, psi) v_B, linearised about the trim
  // (central differences of the rotation in the Euler angles, exact to ~1e-10).
  double xe[kLinearStates];
  EulerStateOfTrim(trim, xe);
  const Vec3d v0{xe[0], xe[1], xe[2]};
  const frames::Rotation<double> R0 = frames::RotationFromEuler321(xe[6], xe[7], xe[8]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.A(kLinearStates + i, j) = R0.m[i][j];
  for (int e = 0; e < 3; ++e) {
    const double h = 1e-6;
    double plus[3] = {xe[6], xe[7], xe[8]}, minus[3] = {xe[6], xe[7], xe[8]};
    plus[e] += h;
    minus[e] -= h;
    const Vec3d a = frames::RotationFromEuler321(plus[0], plus[1], plus[2]) * v0;
    const Vec3d b = frames::RotationFromEuler321(minus[0], minus[1], minus[2]) * v0;
    for (int i = 0; i < 3; ++i) p.A(kLinearStates + i, 6 + e) = (a[i] - b[i]) / (2 * h);
  }
  // Sticks: d(blade angles)/d(sticks) is the stick map's matrix.
  const rotorcraft::StickMap map = rotorcraft::EffectiveStickMap(aircraft.controls);
  Eigen::MatrixXd M(4, rotorcraft::kStickCount);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < rotorcraft::kStickCount; ++j) M(i, j) = map.rad_per_pct[i][j];
  p.B = B_blade * M;
  Eigen::MatrixXd B_rigid(8, 4);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 4; ++j) B_rigid(i, j) = lin.B_rigid[i][j];
  p.B_quasi_steady = B_rigid * M;
  p.C = Eigen::MatrixXd::Zero(kPlantOutputCount, kPlantStates);
  for (int i = 0; i < 3; ++i) {
    p.C(kPx + i, kLinearStates + i) = 1;
    p.C.row(kVx + i) = p.A.row(kLinearStates + i);
    p.C(kPhi + i, 6 + i) = 1;
    p.C(kP + i, 3 + i) = 1;
  }
  const Eigen::HessenbergDecomposition<Eigen::MatrixXd> hessenberg(p.A);
  const Eigen::MatrixXd Q = hessenberg.matrixQ();
  p.hessenberg_A = hessenberg.matrixH();
  p.hessenberg_B = Q.transpose() * p.B;
  p.hessenberg_C = p.C * Q;
  return p;
}

PlantResponseMatrix PlantResponse(const LinearPilotPlant& plant, double w) {
  // (j w I - H) Y = Q^T B by Gaussian elimination with partial pivoting, which on a Hessenberg matrix
  // only ever pivots between neighbouring rows; then P = C Q Y. Fixed sizes: nothing allocated.
  constexpr int n = kPlantStates, m = rotorcraft::kStickCount;
  DECKWAKE_DEMAND(plant.hessenberg_A.rows() == n);
  Eigen::Matrix<Complex, n, n> T = -plant.hessenberg_A.cast<Complex>();
  T.diagonal().array() += Complex(0.0, w);
  Eigen::Matrix<Complex, n, m> Y = plant.hessenberg_B.cast<Complex>();
  for (int k = 0; k + 1 < n; ++k) {
    if (std::norm(T(k + 1, k)) > std::norm(T(k, k))) {
      T.row(k).tail(n - k).swap(T.row(k + 1).tail(n - k));
      Y.row(k).swap(Y.row(k + 1));
    }
    if (T(k + 1, k) == 0.0) continue;
    const Complex factor = T(k + 1, k) / T(k, k);
    T.row(k + 1).tail(n - k - 1) -= factor * T.row(k).tail(n - k - 1);
    Y.row(k + 1) -= factor * Y.row(k);
  }
  T.template triangularView<Eigen::Upper>().solveInPlace(Y);
  return plant.hessenberg_C.cast<Complex>().lazyProduct(Y);
}

AccelerationSensitivity AcceleratedTrimSensitivity(const LinearPilotPlant& plant) {
  // Unknowns: the 20 linear states' changes and the 4 sticks'. Equations (24): the CG velocity in W
  // unchanged (3; the plant's position rows), its acceleration in W the unit one (3; R_WB times the
  // body-velocity rows, rates and Euler rates being zero), no angular acceleration (3), no body rates
  // (3), the heading held (1), every rotor state in equilibrium (11).
  constexpr int n = kLinearStates + rotorcraft::kStickCount;
  static_assert(n == 24);
  Eigen::MatrixXd dynamics(kLinearStates, n);  // [A | B] of the linear states
  dynamics << plant.A.topLeftCorner(kLinearStates, kLinearStates), plant.B.topRows(kLinearStates);
  const Eigen::Matrix3d R_WB = plant.A.block(kLinearStates, 0, 3, 3);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n), rhs = Eigen::MatrixXd::Zero(n, 3);
  m.topLeftCorner(3, kLinearStates) = plant.A.block(kLinearStates, 0, 3, kLinearStates);
  m.block(3, 0, 3, n) = R_WB * dynamics.topRows(3);
  rhs.block(3, 0, 3, 3).setIdentity();
  m.block(6, 0, 3, n) = dynamics.middleRows(3, 3);
  for (int i = 0; i < 3; ++i) m(9 + i, 3 + i) = 1;  // p, q, r
  m(12, 8) = 1;                                     // psi
  m.bottomRows(kLinearStates - 9) = dynamics.bottomRows(kLinearStates - 9);
  int rank = 0;
  const Eigen::MatrixXd x = FullPivLuSolve(m, rhs, &rank);
  DECKWAKE_DEMAND(rank == n);
  AccelerationSensitivity s;
  s.row(0) = x.row(6);  // phi
  s.row(1) = x.row(7);  // theta
  s.bottomRows(rotorcraft::kStickCount) = x.bottomRows(rotorcraft::kStickCount);
  return s;
}

namespace {

using LoopMatrix = ComplexMatrix9;
static_assert(kPilotLoopCount == LoopMatrix::RowsAtCompileTime);

// The signals computed from the signals used at w: M = F P E + G (E: the sticks are four of the signals).
LoopMatrix SignalMap(const PlantResponseMatrix& P, const PilotGainPoint& gains, const pilot::HumanOperatorParameters& human, double w) {
  Eigen::Matrix<Complex, kPilotLoopCount, kPlantOutputCount> F;
  LoopMatrix M;
  PilotRows(gains, human, w, F, M);
  const Eigen::Matrix<Complex, kPilotLoopCount, rotorcraft::kStickCount> FP = F.lazyProduct(P);
  for (int j = 0; j < rotorcraft::kStickCount; ++j) M.col(kSignalOfStick[j]) += FP.col(j);
  return M;
}

// The signals used with the loop broken at signal k and a unit signal injected there: used = Z M used
// + e_k (Z zeroes row k, so M's own row k never enters). L = -(M used)_k.
Eigen::Matrix<Complex, kPilotLoopCount, 1> UsedWhenBrokenAt(const LoopMatrix& M, int k) {
  LoopMatrix system = -M;
  system.row(k).setZero();
  system += LoopMatrix::Identity();
  return LuSolve(system, ComplexVector9::Unit(k));
}

Complex BrokenAt(const LoopMatrix& M, int k) { return -(M.row(k) * UsedWhenBrokenAt(M, k))(0); }

}  // namespace

std::complex<double> LoopTransfer(const PlantResponseMatrix& P, const PilotGainPoint& gains, const pilot::HumanOperatorParameters& human,
                                  PilotLoop loop, double w) {
  return BrokenAt(SignalMap(P, gains, human, w), S(loop));
}

std::array<std::complex<double>, 2> LoopTransferPair(const PlantResponseMatrix& P, const PilotGainPoint& gains,
                                                     const PilotGainPoint& other_own_gains, const pilot::HumanOperatorParameters& human,
                                                     PilotLoop loop, double w) {
  const int k = S(loop);
  const LoopMatrix M = SignalMap(P, gains, human, w), other = SignalMap(P, other_own_gains, human, w);
  const Eigen::Matrix<Complex, kPilotLoopCount, 1> used = UsedWhenBrokenAt(M, k);
  return {-(M.row(k) * used)(0), -(other.row(k) * used)(0)};
}

std::array<std::complex<double>, kPilotLoopCount> LoopTransfers(const PlantResponseMatrix& P, const PilotGainPoint& gains,
                                                                const pilot::HumanOperatorParameters& human, double w) {
  // One factorisation for the nine: with every loop closed an input r added at signal k gives
  // s_k = r / (1 + L_k), so 1 + L_k = 1 / [(I - M)^-1]_kk. (Where |L_k| << 1 this loses the digits
  // below 1e-16 / |L_k| of L_k; the crossings |L| = 1 that use it keep them all.)
  const LoopMatrix inverse = LuInverse(LoopMatrix::Identity() - SignalMap(P, gains, human, w));
  std::array<Complex, kPilotLoopCount> L;
  for (int k = 0; k < kPilotLoopCount; ++k) L[k] = 1.0 / inverse(k, k) - 1.0;
  return L;
}

std::complex<double> LoopTransfer(const LinearPilotPlant& plant, const PilotGainPoint& gains, const pilot::HumanOperatorParameters& human,
                                  PilotLoop loop, double w) {
  return LoopTransfer(PlantResponse(plant, w), gains, human, loop, w);
}

PlantScan ScanPlant(const LinearPilotPlant& plant) {
  constexpr int kPoints = 400;
  const double lo = std::log(0.01), hi = std::log(50.0);
  PlantScan scan;
  scan.log_w.resize(kPoints);
  scan.response.resize(kPoints);
  for (int i = 0; i < kPoints; ++i) {
    scan.log_w[i] = lo + (hi - lo) * i / (kPoints - 1);
    scan.response[i] = PlantResponse(plant, std::exp(scan.log_w[i]));
  }
  return scan;
}

std::array<LoopMeasurement, kPilotLoopCount> MeasureLoops(const LinearPilotPlant& plant, const PilotGainPoint& gains,
                                                          const pilot::HumanOperatorParameters& human) {
  return MeasureLoops(plant, ScanPlant(plant), gains, human);
}

std::array<LoopMeasurement, kPilotLoopCount> MeasureLoops(const LinearPilotPlant& plant, const PlantScan& scan, const PilotGainPoint& gains,
                                                          const pilot::HumanOperatorParameters& human) {
  const std::vector<double>& log_w = scan.log_w;
  const int kPoints = static_cast<int>(log_w.size());
  // |L| of every loop at every scan frequency, the pilot's laws built once per frequency.
  std::vector<std::array<double, kPilotLoopCount>> scanned(kPoints);
  for (int i = 0; i < kPoints; ++i) {
    const std::array<Complex, kPilotLoopCount> L = LoopTransfers(scan.response[i], gains, human, std::exp(log_w[i]));
    for (int k = 0; k < kPilotLoopCount; ++k) scanned[i][k] = std::abs(L[k]);
  }
  std::array<LoopMeasurement, kPilotLoopCount> out;
  for (int k = 0; k < kPilotLoopCount; ++k) {
    const PilotLoop loop = static_cast<PilotLoop>(k);
    auto magnitude = [&](double lw) { return std::abs(LoopTransfer(plant, gains, human, loop, std::exp(lw))); };
    LoopMeasurement& m = out[k];
    double previous = scanned[0][k];
    for (int i = 1; i < kPoints; ++i) {
      const double current = scanned[i][k];
      if ((previous >= 1.0) != (current >= 1.0)) {
        // The crossing of log|L| through 0 on log w, by regula falsi with the Illinois step (bracket
        // kept; superlinear, a few evaluations) until |log|L|| < 1e-12 or the bracket is under 1e-9
        // in log w; a step the secant cannot place (an infinite end) bisects.
        double a = log_w[i - 1], b = log_w[i], fa = std::log(previous), fb = std::log(current);
        int side = 0;
        for (int iteration = 0; iteration < 200 && b - a > 1e-9; ++iteration) {
          double mid = (a * fb - b * fa) / (fb - fa);
          if (!(mid > a && mid < b)) mid = 0.5 * (a + b);
          const double fm = std::log(magnitude(mid));
          if ((fm > 0) == (fa > 0)) {
            a = mid, fa = fm;
            if (side == -1) fb *= 0.5;
            side = -1;
          } else {
            b = mid, fb = fm;
            if (side == 1) fa *= 0.5;
            side = 1;
          }
          if (std::abs(fm) < 1e-12) {
            a = b = mid;
            break;
          }
        }
        const bool falling = previous >= 1.0;
        const double w = std::exp(0.5 * (a + b));
        const double margin = units::RadToDeg(std::arg(-LoopTransfer(plant, gains, human, loop, w)));
        if (m.crossings == 0 || margin < m.worst_phase_margin_deg) m.worst_phase_margin_deg = margin;
        if (falling) m.falling_rad_s.push_back(w);
        if (falling && m.crossover_rad_s == 0) {
          m.crossover_rad_s = w;
          m.phase_margin_deg = margin;
        }
        ++m.crossings;
      }
      previous = current;
    }
  }
  return out;
}

namespace {

// The delay e^{-s tau} as n first-order Pade sections in cascade, ((1 - s a) / (1 + s a))^n with
// a = tau / (2n): unlike a single high-order Pade approximant it stays well conditioned for any n,
// and its phase error at frequency w is about (w tau)^3 / (12 n^2). Each section is
// x' = (u - x) / a, y = 2x - u. Returns the state-space model (A, B; y = C x + D u).
void DelaySections(double tau, int n, Eigen::MatrixXd& A, Eigen::VectorXd& B, Eigen::RowVectorXd& C, double& D) {
  const double a = tau / (2.0 * n);
  A = Eigen::MatrixXd::Zero(n, n);
  B = Eigen::VectorXd::Zero(n);
  // The input of section i over (x_1..x_n) and u: starts as u itself.
  Eigen::RowVectorXd in_x = Eigen::RowVectorXd::Zero(n);
  double in_u = 1.0;
  for (int i = 0; i < n; ++i) {
    A.row(i) = in_x / a;
    A(i, i) -= 1.0 / a;
    B(i) = in_u / a;
    // Output of section i = 2 x_i - input: the next section's input.
    in_x = -in_x;
    in_x(i) += 2.0;
    in_u = -in_u;
  }
  C = in_x;
  D = in_u;
}

}  // namespace

Eigen::MatrixXd ClosedLoopMatrix(const LinearPilotPlant& plant, const PilotGainPoint& g, const pilot::HumanOperatorParameters& human,
                                 int delay_sections) {
  using namespace pilot::gain;
  const double g0 = rotorcraft::kGravity_mps2;
  // The pilot's algebraic law (pilot::PilotCommand with references and feed-forward at zero):
  // commands c = Cy y + CI I and integrator rates I' = Ey y + EI I, over the plant outputs y and the
  // integrators I (x, y velocity, vertical speed, heading, pitch, roll errors).
  constexpr int kIntegrators = 6;
  Eigen::MatrixXd Ey = Eigen::MatrixXd::Zero(kIntegrators, kPlantOutputCount), EI = Eigen::MatrixXd::Zero(kIntegrators, kIntegrators);
  Eigen::MatrixXd Cy = Eigen::MatrixXd::Zero(rotorcraft::kStickCount, kPlantOutputCount),
                  CI = Eigen::MatrixXd::Zero(rotorcraft::kStickCount, kIntegrators);
  // Velocity errors ex = -Kp px - vx (rows of Ey 0..2), heading error -psi (row 3).
  Ey(0, kPx) = -g[kPositionX], Ey(0, kVx) = -1;
  Ey(1, kPy) = -g[kPositionY], Ey(1, kVy) = -1;
  Ey(2, kPz) = -g[kPositionZ], Ey(2, kVz) = -1;
  Ey(3, kPsi) = -1;
  // Attitude errors: pitch_cmd - theta = Kvx (ex + Kix Ivx) / g - theta; roll likewise.
  Ey.row(4) = g[kVelocityX] / g0 * Ey.row(0);
  Ey(4, kTheta) -= 1;
  EI(4, 0) = g[kVelocityX] * g[kVelocityIntegralX] / g0;
  Ey.row(5) = g[kVelocityY] / g0 * Ey.row(1);
  Ey(5, kPhi) -= 1;
  EI(5, 1) = g[kVelocityY] * g[kVelocityIntegralY] / g0;
  const int lat = 0, lon = 1, col = 2, ped = 3;  // kStickNames order
  Cy.row(lon) = g[kPitch] * Ey.row(4);
  Cy(lon, kQ) -= g[kPitch] * g[kPitchLead];
  CI.row(lon) = g[kPitch] * EI.row(4);
  CI(lon, 4) += g[kPitch] * g[kPitchIntegral];
  Cy.row(lat) = g[kRoll] * Ey.row(5);
  Cy(lat, kP) -= g[kRoll] * g[kRollLead];
  CI.row(lat) = g[kRoll] * EI.row(5);
  CI(lat, 5) += g[kRoll] * g[kRollIntegral];
  Cy.row(col) = g[kVerticalSpeed] * Ey.row(2);
  CI(col, 2) = g[kVerticalSpeed] * g[kVerticalSpeedIntegral];
  Cy.row(ped) = g[kHeading] * Ey.row(3);
  Cy(ped, kR) -= g[kHeading] * g[kHeadingLead];
  CI(ped, 3) = g[kHeading] * g[kHeadingIntegral];

  // The acceleration lead: Kv Td (-v') / g in the attitude errors, with v' = C_v (A x + B sticks): its
  // state part now, its stick part once the sticks are states (below).
  const double lead_x = g[kVelocityX] * g[kVelocityLeadX] / g0, lead_y = g[kVelocityY] * g[kVelocityLeadY] / g0;
  // Human: per stick, the delay (Pade sections) then the lag; the lag's output is the stick.
  Eigen::MatrixXd Ad;
  Eigen::VectorXd Bd;
  Eigen::RowVectorXd Cd;
  double Dd = 1;
  const int nd = human.delay_s > 0 ? delay_sections : 0;
  if (nd > 0) DelaySections(human.delay_s, nd, Ad, Bd, Cd, Dd);
  // The lag makes the sticks states; without one, a 1 ms lag stands in (the acceleration lead would
  // otherwise close an algebraic loop through the sticks).
  const double lag_s = human.neuromuscular_lag_s > 0 ? human.neuromuscular_lag_s : 1e-3;
  const bool lagged = true;
  const int n_plant = static_cast<int>(plant.A.rows()), per_stick = nd + (lagged ? 1 : 0);
  const int n = n_plant + kIntegrators + rotorcraft::kStickCount * per_stick;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  const int i0 = n_plant, h0 = n_plant + kIntegrators;
  // The commands as rows over the whole state: c = Cy C x + CI I, and the integrator rates; the
  // acceleration lead adds -lead v' = -lead C_v (A x + B sticks) to the attitude errors (rows 4, 5),
  // the sticks being the lag states (per_stick - 1 past each stick's block start).
  Eigen::MatrixXd accel = Eigen::MatrixXd::Zero(2, n);  // v_x', v_y' over the whole state
  for (int a = 0; a < 2; ++a) {
    accel.row(a).leftCols(n_plant) = plant.C.row(kVx + a) * plant.A;
    for (int j = 0; j < rotorcraft::kStickCount; ++j) accel(a, h0 + j * per_stick + per_stick - 1) += (plant.C.row(kVx + a) * plant.B.col(j))(0);
  }
  Eigen::MatrixXd errors = Eigen::MatrixXd::Zero(kIntegrators, n);  // integrator rates over the whole state
  errors.leftCols(n_plant) = Ey * plant.C;
  errors.middleCols(i0, kIntegrators) = EI;
  errors.row(4) -= lead_x * accel.row(0);
  errors.row(5) -= lead_y * accel.row(1);
  Eigen::MatrixXd command = Eigen::MatrixXd::Zero(rotorcraft::kStickCount, n);
  command.leftCols(n_plant) = Cy * plant.C;
  command.middleCols(i0, kIntegrators) = CI;
  command.row(lon) -= g[kPitch] * lead_x * accel.row(0);
  command.row(lat) -= g[kRoll] * lead_y * accel.row(1);
  A.topLeftCorner(n_plant, n_plant) = plant.A;
  A.middleRows(i0, kIntegrators) = errors;
  for (int j = 0; j < rotorcraft::kStickCount; ++j) {
    const int base = h0 + j * per_stick;
    // Delayed command d = Cd z + Dd c.
    Eigen::RowVectorXd delayed = Dd * command.row(j);
    if (nd > 0) {
      A.block(base, base, nd, nd) = Ad;
      A.block(base, 0, nd, n) += Bd * command.row(j);
      delayed.segment(base, nd) += Cd;
    }
    Eigen::RowVectorXd stick = delayed;
    if (lagged) {
      const int l = base + nd;
      A.row(l) = (delayed - Eigen::RowVectorXd::Unit(n, l)) / lag_s;
      stick = Eigen::RowVectorXd::Unit(n, l);
    }
    A.topRows(n_plant) += plant.B.col(j) * stick;
  }
  return A;
}

std::vector<std::complex<double>> ClosedLoopEigenvalues(const LinearPilotPlant& plant, const PilotGainPoint& gains,
                                                        const pilot::HumanOperatorParameters& human, int delay_sections) {
  const Eigen::VectorXcd e = Eigenvalues(ClosedLoopMatrix(plant, gains, human, delay_sections));
  return std::vector<std::complex<double>>(e.data(), e.data() + e.size());
}

int UnstableCount(const std::vector<std::complex<double>>& eigenvalues, double tolerance) {
  int n = 0;
  for (const std::complex<double>& e : eigenvalues) n += e.real() > tolerance ? 1 : 0;
  return n;
}

std::vector<ClosedLoopMode> ModesBelow(const std::vector<std::complex<double>>& eigenvalues, double max_frequency_rad_s) {
  std::vector<ClosedLoopMode> modes;
  for (const std::complex<double>& e : eigenvalues) {
    const double w = std::abs(e);
    // An integrator whose gain is zero (a design without that integral) leaves a pole at the origin
    // that no loop feeds back: not a mode of the loop.
    if (w >= max_frequency_rad_s || w < kUnusedIntegratorPole_rad_s || e.imag() < 0) continue;
    modes.push_back({e, w, -e.real() / w});
  }
  return modes;
}

ClosedLoopMode LeastDampedMode(const std::vector<std::complex<double>>& eigenvalues, double max_frequency_rad_s) {
  const std::vector<ClosedLoopMode> modes = ModesBelow(eigenvalues, max_frequency_rad_s);
  const auto least = std::min_element(modes.begin(), modes.end(),
                                      [](const ClosedLoopMode& a, const ClosedLoopMode& b) { return a.damping_ratio < b.damping_ratio; });
  return least == modes.end() ? ClosedLoopMode{} : *least;
}

}  // namespace deckwake::fits
