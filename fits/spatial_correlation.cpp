#include "fits/spatial_correlation.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "engine/core/input_error.h"

namespace deckwake::fits {
namespace {

constexpr double kMinLength_m = 1e-3, kMaxLength_m = 1e4;

// r = exp(-d / L) - rho, with L = exp(ln L).
struct ExponentialResidual {
  double separation_m, rho;
  template <typename T>
  bool operator()(const T* log_length, T* residual) const {
    residual[0] = exp(-separation_m / exp(log_length[0])) - rho;
    return true;
  }
};

}  // namespace

std::unique_ptr<ceres::CostFunction> MakeCorrelationCostFunction(double separation_m, double rho) {
  return std::make_unique<ceres::AutoDiffCostFunction<ExponentialResidual, 1, 1>>(new ExponentialResidual{separation_m, rho});
}

double CorrelationCoefficient(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < n; ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(n);
  mb /= static_cast<double>(n);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

turbulence::CorrelationModel FitCorrelationModel(const std::vector<airwake::CorrelationPair>& pairs, const std::string& where) {
  turbulence::CorrelationModel model;
  for (int c = 0; c < 3; ++c)
    for (int a = 0; a < 3; ++a) {
      // Start from the mean of -d / ln(rho) over the positive coefficients.
      double start = 0;
      int positive = 0;
      for (const airwake::CorrelationPair& p : pairs)
        if (p.axis == a && p.rho[c] > 0 && p.rho[c] < 1) start += -p.separation_m / std::log(p.rho[c]), ++positive;
      if (positive == 0) {
        model.length_m[c][a] = kMinLength_m;
        continue;
      }
      double log_length = std::log(std::clamp(start / positive, kMinLength_m, kMaxLength_m));
      ceres::Problem problem;
      for (const airwake::CorrelationPair& p : pairs)
        if (p.axis == a)
          problem.AddResidualBlock(MakeCorrelationCostFunction(p.separation_m, p.rho[c]).release(), nullptr, &log_length);
      problem.SetParameterLowerBound(&log_length, 0, std::log(kMinLength_m));
      problem.SetParameterUpperBound(&log_length, 0, std::log(kMaxLength_m));
      ceres::Solver::Options options;
      options.linear_solver_type = ceres::DENSE_QR;
      options.logging_type = ceres::SILENT;
      options.num_threads = 1;
      ceres::Solver::Summary summary;
      ceres::Solve(options, &problem, &summary);
      if (summary.termination_type != ceres::CONVERGENCE)
        throw InputError(where, ceres::TerminationTypeToString(summary.termination_type),
                         "the correlation length of component " + std::string(1, "uvw"[c]) + " along " + std::string(1, "xyz"[a]) +
                             " did not converge");
      model.length_m[c][a] = std::exp(log_length);
    }
  return model;
}

}  // namespace deckwake::fits
