#include "engine/turbulence/spectral_filter.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include "engine/core/demand.h"

namespace deckwake::turbulence {
namespace {

constexpr double kWhiteNoiseDensity = 0.5;  ///< two-sided, so the output's one-sided PSD is |H|^2

using Matrix = Eigen::MatrixXd;

Matrix ToMatrix(const std::array<double, kMaxFilterOrder * kMaxFilterOrder>& a, int n) {
  Matrix m(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m(i, j) = a[i * kMaxFilterOrder + j];
  return m;
}

void FromMatrix(const Matrix& m, std::array<double, kMaxFilterOrder * kMaxFilterOrder>& a) {
  a.fill(0.0);
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) a[i * kMaxFilterOrder + j] = m(i, j);
}

// A factor F with F F^T = S for a symmetric positive semi-definite S: the symmetric square root
// V diag(sqrt(max(lambda, 0))) V^T (a Cholesky factor fails on the nearly singular covariances of
// smooth, slowly sampled filters; rounding can make their smallest eigenvalues slightly negative).
Matrix SquareRoot(const Matrix& s) {
  const Matrix symmetric = 0.5 * (s + s.transpose());
  Eigen::SelfAdjointEigenSolver<Matrix> eig(symmetric);
  const Eigen::VectorXd root = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return eig.eigenvectors() * root.asDiagonal() * eig.eigenvectors().transpose();
}

// Stationary covariance: A P + P A^T + Q = 0, solved as (I kron A + A kron I) vec(P) = -vec(Q).
Matrix StationaryCovariance(const Matrix& a, const Matrix& q) {
  const int n = static_cast<int>(a.rows());
  const Matrix identity = Matrix::Identity(n, n);
  Matrix kron(n * n, n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      kron.block(i * n, j * n, n, n) = a(i, j) * identity + (i == j ? a : Matrix::Zero(n, n));
  // vec is column-major: vec(A P) = (I kron A) vec(P), vec(P A^T) = (A kron I) vec(P).
  const Eigen::VectorXd vec_q = Eigen::Map<const Eigen::VectorXd>(q.data(), n * n);
  const Eigen::VectorXd vec_p = kron.fullPivLu().solve(-vec_q);
  return Eigen::Map<const Matrix>(vec_p.data(), n, n);
}

}  // namespace

double ContinuousFilter::Psd(double f_hz) const {
  const int n = order;
  Eigen::MatrixXcd m = -ToMatrix(A, n).cast<std::complex<double>>();
  m.diagonal().array() += std::complex<double>(0.0, 2.0 * 3.14159265358979323846 * f_hz);
  Eigen::VectorXcd b(n);
  for (int i = 0; i < n; ++i) b(i) = B[i];
  const Eigen::VectorXcd x = m.partialPivLu().solve(b);
  std::complex<double> h = 0;
  for (int i = 0; i < n; ++i) h += C[i] * x(i);
  return std::norm(h);
}

double StationaryVariance(const ContinuousFilter& filter) {
  const int n = filter.order;
  DECKWAKE_DEMAND(n >= 1 && n <= kMaxFilterOrder);
  Eigen::VectorXd b(n), c(n);
  for (int i = 0; i < n; ++i) b(i) = filter.B[i], c(i) = filter.C[i];
  const Matrix p = StationaryCovariance(ToMatrix(filter.A, n), kWhiteNoiseDensity * b * b.transpose());
  return c.dot(p * c);
}

std::complex<double> LeastStablePole(const ContinuousFilter& filter) {
  DECKWAKE_DEMAND(filter.order >= 1 && filter.order <= kMaxFilterOrder);
  const Eigen::VectorXcd poles = ToMatrix(filter.A, filter.order).eigenvalues();
  std::complex<double> least = poles(0);
  for (Eigen::Index i = 1; i < poles.size(); ++i)
    if (!(poles(i).real() <= least.real())) least = poles(i);  // a NaN pole wins: it is not stable
  return least;
}

DiscreteFilter Discretise(const ContinuousFilter& filter, double time_step_s, double time_scale, double output_scale) {
  if (!(time_step_s > 0) || !std::isfinite(time_step_s))
    throw std::invalid_argument("spectral filter: time step " + std::to_string(time_step_s) + " must be > 0");
  if (!(time_scale > 0) || !std::isfinite(time_scale) || !std::isfinite(output_scale))
    throw std::invalid_argument("spectral filter: time scale " + std::to_string(time_scale) + " must be > 0");
  const int n = filter.order;
  DECKWAKE_DEMAND(n >= 1 && n <= kMaxFilterOrder);
  const Matrix a = time_scale * ToMatrix(filter.A, n);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b(i) = time_scale * filter.B[i];
  // Time compression by kappa > 0 scales the poles and keeps their signs.
  const std::complex<double> pole = LeastStablePole(filter);
  if (!(pole.real() < 0))
    throw std::invalid_argument("spectral filter: pole " + std::to_string(pole.real()) + " + " + std::to_string(pole.imag()) +
                                "i is not stable (real part must be < 0)");
  const Matrix q = kWhiteNoiseDensity * b * b.transpose();
  // Van Loan: exp([[-A, Q], [0, A^T]] h) = [[., G12], [0, G22]]; Phi = G22^T, Qd = Phi G12. The block
  // e^(-A h) grows like e^(|Re pole| h), so h = dt / 2^k keeps the exponent near one, and the step is
  // doubled k times exactly: Phi(2h) = Phi(h)^2, Qd(2h) = Phi(h) Qd(h) Phi(h)^T + Qd(h).
  const double norm = (a * time_step_s).cwiseAbs().rowwise().sum().maxCoeff();
  const int doublings = norm > 1.0 ? static_cast<int>(std::ceil(std::log2(norm))) : 0;
  const double h = std::ldexp(time_step_s, -doublings);
  Matrix m = Matrix::Zero(2 * n, 2 * n);
  m.topLeftCorner(n, n) = -a * h;
  m.topRightCorner(n, n) = q * h;
  m.bottomRightCorner(n, n) = a.transpose() * h;
  const Matrix e = m.exp();
  Matrix phi = e.bottomRightCorner(n, n).transpose();
  Matrix qd = phi * e.topRightCorner(n, n);
  for (int k = 0; k < doublings; ++k) {
    qd = phi * qd * phi.transpose() + qd;
    phi = phi * phi;
  }
  if (!phi.allFinite() || !qd.allFinite())
    throw std::invalid_argument("spectral filter: the discretisation is not finite (a pole too fast for the step?)");
  const Matrix p = StationaryCovariance(a, q);
  DiscreteFilter d;
  d.order = n;
  FromMatrix(phi, d.Phi);
  FromMatrix(SquareRoot(qd), d.noise);
  FromMatrix(SquareRoot(p), d.stationary);
  for (int i = 0; i < n; ++i) d.C[i] = output_scale * filter.C[i];
  return d;
}

std::vector<double> Autocovariance(const DiscreteFilter& d, int lags) {
  const int n = d.order, K = kMaxFilterOrder;
  // v = P C^T with P = F F^T; then R(l) = C Phi^l v.
  double ft_c[K] = {}, v[K] = {};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) ft_c[j] += d.stationary[i * K + j] * d.C[i];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) v[i] += d.stationary[i * K + j] * ft_c[j];
  std::vector<double> r(static_cast<std::size_t>(lags));
  for (int l = 0; l < lags; ++l) {
    double y = 0;
    for (int i = 0; i < n; ++i) y += d.C[i] * v[i];
    r[static_cast<std::size_t>(l)] = y;
    double next[K] = {};
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) next[i] += d.Phi[i * K + j] * v[j];
    for (int i = 0; i < n; ++i) v[i] = next[i];
  }
  return r;
}

double OutputVariance(const DiscreteFilter& filter) { return Autocovariance(filter, 1).front(); }

void StationaryState(const DiscreteFilter& filter, const double* normals, double* state) {
  for (int i = 0; i < filter.order; ++i) {
    state[i] = 0.0;
    for (int j = 0; j < filter.order; ++j) state[i] += filter.stationary[i * kMaxFilterOrder + j] * normals[j];
  }
}

void FilterNormals(std::uint64_t seed, std::uint64_t trial_id, std::uint32_t slot, std::uint32_t draw, int count,
                   double* out) {
  for (int i = 0, block = 0; i < count; i += 2, ++block) {
    const random::NormalPair z = random::NormalsFromWords(random::PhiloxWords(
        seed, trial_id, random::Stream::kFilterNoise, slot, draw * 4u + static_cast<std::uint32_t>(block)));
    out[i] = z.first;
    if (i + 1 < count) out[i + 1] = z.second;
  }
}

std::size_t FilterSynthesizer::AddChannel(std::uint32_t slot, const DiscreteFilter& filter) {
  DECKWAKE_DEMAND_MSG(step_ == 0, "filter channels are added before the first step");
  slots_.push_back(slot);
  filters_.push_back(filter);
  state_.resize(state_.size() + kMaxFilterOrder, 0.0);
  double z[kMaxFilterOrder];
  FilterNormals(seed_, trial_, slot, 0, filter.order, z);
  StationaryState(filter, z, state_.data() + (slots_.size() - 1) * kMaxFilterOrder);
  return slots_.size() - 1;
}

void FilterSynthesizer::Step(std::span<double> out) {
  DECKWAKE_DEMAND(out.size() == slots_.size());
  ++step_;
  double z[kMaxFilterOrder];
  for (std::size_t c = 0; c < slots_.size(); ++c) {
    FilterNormals(seed_, trial_, slots_[c], step_, filters_[c].order, z);
    out[c] = StepFilter(filters_[c], state_.data() + c * kMaxFilterOrder, z);
  }
}

}  // namespace deckwake::turbulence
