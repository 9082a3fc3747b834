#include "fits/psd_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "engine/core/demand.h"
#include "engine/core/format.h"
#include "engine/core/input_error.h"
#include "engine/core/interpolation.h"
#include "fits/chi_square.h"

namespace deckwake::fits {
namespace {

constexpr double kWithinDb = 2.0;
constexpr double kVarianceRatioLow = 0.8, kVarianceRatioHigh = 1.25;
constexpr int kMaxIterations = 300;
constexpr double kDefaultDamping = 0.7;  ///< start of every second-order section
constexpr double kPeakDamping = 0.25;    ///< start of a section or peak placed on the data's peak

// What each unconstrained parameter stands for: sets its bounds and its starting value.
enum class ParameterKind { kLogLevel, kLogFrequency, kLogDamping, kLogTime };

std::vector<ParameterKind> ParameterKinds(const PsdModelShape& s) {
  using K = ParameterKind;
  std::vector<K> kinds;
  switch (s.family) {
    case PsdFamily::kVonKarman:
      return {K::kLogLevel, K::kLogTime};
    case PsdFamily::kRational: {
      kinds.push_back(K::kLogLevel);
      auto sections = [&](int quadratics, bool linear) {
        for (int q = 0; q < quadratics; ++q) kinds.insert(kinds.end(), {K::kLogFrequency, K::kLogDamping});
        if (linear) kinds.push_back(K::kLogFrequency);
      };
      sections(s.PoleQuadratics(), s.PoleLinear());
      sections(s.ZeroQuadratics(), s.ZeroLinear());
      return kinds;
    }
    case PsdFamily::kPeaks:
      kinds = {K::kLogLevel, K::kLogFrequency};
      for (int k = 0; k < s.order; ++k) kinds.insert(kinds.end(), {K::kLogLevel, K::kLogFrequency, K::kLogDamping});
      return kinds;
  }
  return kinds;
}

// One point of the log-space fit: r = ln S_model(f) + bias - ln S_measured(f).
struct LogPsdResidual {
  PsdModelShape shape;
  double f_hz, log_measured_minus_bias;
  template <typename T>
  bool operator()(T const* const* parameters, T* residual) const {
    residual[0] = LogPsd(shape, parameters[0], f_hz) - log_measured_minus_bias;
    return true;
  }
};

// The data summarised for starting values.
struct DataSummary {
  double f_low = 0, f_high = 0;   ///< [Hz] first and last frequency
  double variance = 0;            ///< trapezoid integral of the data
  double level_low = 0;           ///< mean density of the three lowest positive points
  double corner_hz = 0;           ///< of a first-order spectrum with that level and variance
  double peak_hz = 0;             ///< where f S(f) is largest
  double level_min = 0, level_max = 0;  ///< smallest positive and largest density
};


DataSummary Summarise(const MeasuredPsd& psd) {
  DataSummary d;
  d.f_low = psd.frequency_hz.front();
  d.f_high = psd.frequency_hz.back();
  d.variance = TrapezoidIntegral(psd.frequency_hz, psd.density);
  int n = 0;
  double best = -1;
  d.level_min = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < psd.density.size(); ++k) {
    if (psd.density[k] <= 0) continue;
    d.level_min = std::min(d.level_min, psd.density[k]);
    d.level_max = std::max(d.level_max, psd.density[k]);
    if (n < 3) d.level_low += psd.density[k], ++n;
    if (psd.frequency_hz[k] * psd.density[k] > best) best = psd.frequency_hz[k] * psd.density[k], d.peak_hz = psd.frequency_hz[k];
  }
  d.level_low /= std::max(n, 1);
  // S = c / (1 + (f / fc)^2) integrates to c fc pi / 2.
  d.corner_hz = std::clamp(2.0 * d.variance / (units::kPi * d.level_low), 0.1 * d.f_low, d.f_high);
  return d;
}

// Mean of ln(data) - bias - ln(model with unit level): the exact least-squares level in log space.
double BestLogLevelOffset(const MeasuredPsd& psd, const PsdModelShape& shape, const std::vector<double>& p, double bias) {
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < psd.density.size(); ++k) {
    if (psd.density[k] <= 0) continue;
    sum += std::log(psd.density[k]) - bias - LogPsd(shape, p.data(), psd.frequency_hz[k]);
    ++n;
  }
  return sum / std::max(n, 1);
}

// Starting layouts: the interleaved log-spaced poles and zeros (or peaks), and the same with the first
// resonant section (or peak) on the peak of f S(f).
std::vector<std::vector<double>> StartingPoints(const MeasuredPsd& psd, const DataSummary& d, const PsdModelShape& shape, double bias) {
  std::vector<std::vector<double>> starts;
  switch (shape.family) {
    case PsdFamily::kVonKarman: {
      const double variance = std::max(d.variance, std::numeric_limits<double>::min());
      const double time_s = d.level_low / ((shape.transverse ? 2.0 : 4.0) * variance);
      starts.push_back({std::log(variance), std::log(std::clamp(time_s, 0.01 / d.f_high, 100.0 / d.f_low))});
      break;
    }
    case PsdFamily::kRational: {
      const int pole_sections = shape.PoleQuadratics() + (shape.PoleLinear() ? 1 : 0);
      const int zero_sections = shape.ZeroQuadratics() + (shape.ZeroLinear() ? 1 : 0);
      const int total = pole_sections + zero_sections;
      for (int layout = 0; layout < 2; ++layout) {
        if (layout == 1 && shape.PoleQuadratics() == 0) break;
        // Section m of the interleaved sequence pole, zero, pole, ... sits at corner (high/corner)^(m/(total-1)).
        auto section_hz = [&](int m) {
          return total == 1 ? d.corner_hz : d.corner_hz * std::pow(d.f_high / d.corner_hz, static_cast<double>(m) / (total - 1));
        };
        std::vector<double> p{0.0};
        auto add = [&](int quadratics, bool linear, int first_slot, bool peak_first) {
          int slot = first_slot;
          for (int q = 0; q < quadratics; ++q, slot += 2) {
            const bool on_peak = peak_first && q == 0;
            p.push_back(std::log(on_peak ? d.peak_hz : section_hz(slot)));
            p.push_back(std::log(on_peak ? kPeakDamping : kDefaultDamping));
          }
          if (linear) p.push_back(std::log(section_hz(slot)));
        };
        add(shape.PoleQuadratics(), shape.PoleLinear(), 0, layout == 1);
        add(shape.ZeroQuadratics(), shape.ZeroLinear(), 1, false);
        p[0] = 0.5 * BestLogLevelOffset(psd, shape, p, bias);
        starts.push_back(std::move(p));
      }
      break;
    }
    case PsdFamily::kPeaks: {
      for (int layout = 0; layout < 2; ++layout) {
        std::vector<double> p{std::log(d.level_low), std::log(d.corner_hz)};
        // Layout 0: peaks log-spaced over [corner, high]; layout 1: the first on the peak of f S(f).
        for (int k = 0; k < shape.order; ++k) {
          double f = d.corner_hz * std::pow(d.f_high / d.corner_hz, (k + 1.0) / (shape.order + 1.0));
          if (layout == 1 && k == 0) f = d.peak_hz;
          // Height: a tenth of the data near f.
          std::size_t nearest = 0;
          for (std::size_t j = 0; j < psd.frequency_hz.size(); ++j)
            if (std::abs(std::log(psd.frequency_hz[j] / f)) < std::abs(std::log(psd.frequency_hz[nearest] / f))) nearest = j;
          const double height = std::max(0.3 * psd.density[nearest], 1e-3 * d.level_low);
          p.insert(p.end(), {std::log(height), std::log(f), std::log(layout == 1 && k == 0 ? kPeakDamping : kDefaultDamping)});
        }
        starts.push_back(std::move(p));
      }
      break;
    }
  }
  return starts;
}

struct Solution {
  std::vector<double> parameters;
  double cost = std::numeric_limits<double>::infinity();
  std::string termination;
  bool converged = false;
};

ceres::CostFunction* NewLogPsdCost(const PsdModelShape& shape, double f_hz, double measured, double bias) {
  auto* cost = new ceres::DynamicAutoDiffCostFunction<LogPsdResidual, 8>(
      new LogPsdResidual{shape, f_hz, std::log(measured) - bias});
  cost->AddParameterBlock(shape.ParameterCount());
  cost->SetNumResiduals(1);
  return cost;
}

Solution Solve(const MeasuredPsd& psd, const DataSummary& d, const PsdModelShape& shape, std::vector<double> start, double bias,
               double loss_corner) {
  const std::vector<ParameterKind> kinds = ParameterKinds(shape);
  ceres::Problem problem;
  double* block = start.data();
  const int n = static_cast<int>(start.size());
  for (std::size_t k = 0; k < psd.density.size(); ++k) {
    if (psd.density[k] <= 0) continue;
    problem.AddResidualBlock(NewLogPsdCost(shape, psd.frequency_hz[k], psd.density[k], bias), new ceres::HuberLoss(loss_corner),
                             block);
  }
  // Bounds keep frequencies within two decades of the table, dampings in [0.01, 100] and the von Karman
  // time scale within two decades of the band: beyond them a parameter no longer changes the model
  // inside the table and the problem would be singular.
  for (int i = 0; i < n; ++i) {
    switch (kinds[i]) {
      case ParameterKind::kLogFrequency:
        problem.SetParameterLowerBound(block, i, std::log(d.f_low / 100.0));
        problem.SetParameterUpperBound(block, i, std::log(d.f_high * 100.0));
        break;
      case ParameterKind::kLogDamping:
        problem.SetParameterLowerBound(block, i, std::log(0.01));
        problem.SetParameterUpperBound(block, i, std::log(100.0));
        break;
      case ParameterKind::kLogTime:
        problem.SetParameterLowerBound(block, i, std::log(0.01 / d.f_high));
        problem.SetParameterUpperBound(block, i, std::log(100.0 / d.f_low));
        break;
      case ParameterKind::kLogLevel:
        // Peak heights and the von Karman variance within three decades of the data (a peak far
        // outside the band could otherwise trade an unbounded height against its skirt).
        if (shape.family != PsdFamily::kRational) {
          problem.SetParameterLowerBound(block, i, std::log(d.level_min * 1e-3));
          problem.SetParameterUpperBound(block, i, std::log(d.level_max * 1e3 * (d.f_high - d.f_low)));
        }
        break;
    }
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = kMaxIterations;
  options.function_tolerance = 1e-10;
  options.gradient_tolerance = 1e-12;
  options.parameter_tolerance = 1e-10;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  const std::vector<double> initial = start;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  Solution s;
  s.parameters = std::move(start);
  s.cost = summary.final_cost;
  s.termination = ceres::TerminationTypeToString(summary.termination_type);
  s.converged = summary.termination_type == ceres::CONVERGENCE && std::isfinite(summary.final_cost);
  for (double v : s.parameters) s.converged = s.converged && std::isfinite(v);
  // A solver that wandered off to non-finite values leaves the (finite) start as the reported model.
  for (double v : s.parameters)
    if (!std::isfinite(v)) {
      s.parameters = initial;
      s.converged = false;
      s.cost = std::numeric_limits<double>::infinity();
      break;
    }
  return s;
}

double Bic(const MeasuredPsd& psd, const PsdFit& fit, double bias) {
  double rss = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < psd.density.size(); ++k) {
    if (psd.density[k] <= 0) continue;
    const double r = LogPsd(fit.shape, fit.parameters.data(), psd.frequency_hz[k]) + bias - std::log(psd.density[k]);
    rss += r * r;
    ++n;
  }
  const double points = static_cast<double>(n);
  return points * std::log(std::max(rss, 1e-300) / points) + fit.shape.ParameterCount() * std::log(points);
}

}  // namespace

std::unique_ptr<ceres::CostFunction> MakeLogPsdCostFunction(const PsdModelShape& shape, double f_hz, double measured,
                                                            double bias) {
  return std::unique_ptr<ceres::CostFunction>(NewLogPsdCost(shape, f_hz, measured, bias));
}

int PsdModelShape::ParameterCount() const {
  switch (family) {
    case PsdFamily::kVonKarman: return 2;
    case PsdFamily::kRational: return 1 + order + (order - 1);
    case PsdFamily::kPeaks: return 2 + 3 * order;
  }
  return 0;
}

std::vector<RationalSection> RationalSections(const PsdModelShape& shape, const std::vector<double>& p) {
  DECKWAKE_DEMAND(shape.family == PsdFamily::kRational && static_cast<int>(p.size()) == shape.ParameterCount());
  std::vector<RationalSection> sections;
  int i = 1;
  for (bool pole : {true, false}) {
    for (int q = 0; q < (pole ? shape.PoleQuadratics() : shape.ZeroQuadratics()); ++q, i += 2)
      sections.push_back({pole, true, std::exp(p[i]), std::exp(p[i + 1])});
    if (pole ? shape.PoleLinear() : shape.ZeroLinear()) sections.push_back({pole, false, std::exp(p[i++]), 0.0});
  }
  return sections;
}

std::string PsdModelName(const PsdModelShape& shape) {
  const std::string name = kPsdFamilyNames[static_cast<int>(shape.family)];
  if (shape.family == PsdFamily::kVonKarman) return name + (shape.transverse ? "(transverse)" : "(longitudinal)");
  return name + "(" + std::to_string(shape.order) + ")";
}

double Within2dbExpectedFraction(double nu) {
  const double ratio = std::pow(10.0, kWithinDb / 10.0);
  // chi2_nu is Gamma(nu/2, scale 2): P(chi2 < x) = P(nu/2, x/2).
  return RegularisedLowerGamma(0.5 * nu, 0.5 * nu * ratio) - RegularisedLowerGamma(0.5 * nu, 0.5 * nu / ratio);
}

double Within2dbFloor(double nu, std::size_t points) {
  const double p = Within2dbExpectedFraction(nu);
  const double effective_points = std::max(static_cast<double>(points) / 2.0, 1.0);
  return std::max(p - 3.0 * std::sqrt(p * (1.0 - p) / effective_points), 0.0);
}

void ValidateMeasuredPsd(const MeasuredPsd& psd, const std::string& where) {
  if (psd.frequency_hz.size() != psd.density.size())
    throw InputError(where, std::to_string(psd.density.size()) + " densities",
                     "must have one per frequency (" + std::to_string(psd.frequency_hz.size()) + ")");
  if (psd.frequency_hz.size() < 4)
    throw InputError(where, std::to_string(psd.frequency_hz.size()) + " frequencies", "must have at least 4 to fit a model");
  if (!(psd.degrees_of_freedom > 0) || !std::isfinite(psd.degrees_of_freedom))
    throw InputError(where + ": degrees of freedom", FormatNumber(psd.degrees_of_freedom), "must be a finite number > 0");
  std::size_t positive = 0;
  for (std::size_t k = 0; k < psd.frequency_hz.size(); ++k) {
    const double f = psd.frequency_hz[k], s = psd.density[k];
    const std::string at = where + ": point " + std::to_string(k + 1);
    if (!(f > 0) || !std::isfinite(f)) throw InputError(at + " f_hz", FormatNumber(f), "must be a finite frequency > 0");
    if (k > 0 && !(f > psd.frequency_hz[k - 1]))
      throw InputError(at + " f_hz", FormatNumber(f), "must be greater than the previous frequency " + FormatNumber(psd.frequency_hz[k - 1]));
    if (!(s >= 0) || !std::isfinite(s)) throw InputError(at + " density", FormatNumber(s), "must be a finite number >= 0");
    positive += s > 0 ? 1 : 0;
  }
  if (positive < 4) throw InputError(where, std::to_string(positive) + " positive densities", "must have at least 4 to fit a model");
}

void EvaluateFitQuality(const MeasuredPsd& psd, PsdFit& fit) {
  const std::size_t n = psd.frequency_hz.size();
  std::vector<double> model(n);
  for (std::size_t k = 0; k < n; ++k) model[k] = Psd(fit.shape, fit.parameters, psd.frequency_hz[k]);
  std::size_t within = 0, positive = 0;
  double sum2 = 0;
  fit.bands.clear();
  for (std::size_t k = 0; k < n; ++k) {
    if (psd.density[k] <= 0) continue;
    const double error_db = 10.0 * std::log10(model[k] / psd.density[k]);
    within += std::abs(error_db) <= kWithinDb ? 1 : 0;
    sum2 += error_db * error_db;
    ++positive;
    // Octave bands from the lowest table frequency.
    const int band = static_cast<int>(std::floor(std::log2(psd.frequency_hz[k] / psd.frequency_hz.front()) + 1e-12));
    while (static_cast<int>(fit.bands.size()) <= band) {
      const double low = psd.frequency_hz.front() * std::ldexp(1.0, static_cast<int>(fit.bands.size()));
      fit.bands.push_back({low, 2.0 * low, 0, 0.0, 0.0});
    }
    BandError& b = fit.bands[band];
    ++b.points;
    b.mean_db += error_db;
    b.rms_db += error_db * error_db;
  }
  for (BandError& b : fit.bands) {
    if (b.points == 0) continue;
    b.mean_db /= static_cast<double>(b.points);
    b.rms_db = std::sqrt(b.rms_db / static_cast<double>(b.points));
  }
  fit.within_2db_fraction = static_cast<double>(within) / static_cast<double>(n);
  fit.within_2db_floor = Within2dbFloor(psd.degrees_of_freedom, n);
  fit.rms_db = std::sqrt(sum2 / static_cast<double>(std::max<std::size_t>(positive, 1)));
  const double data_variance = TrapezoidIntegral(psd.frequency_hz, psd.density);
  fit.variance_ratio = data_variance > 0 ? TrapezoidIntegral(psd.frequency_hz, model) / data_variance : 0.0;
  if (!std::isfinite(fit.variance_ratio)) fit.variance_ratio = 0.0;

  fit.failure.clear();
  if (!fit.converged)
    fit.failure = "Ceres did not converge (" + fit.termination + ")";
  else if (fit.variance_ratio < kVarianceRatioLow || fit.variance_ratio > kVarianceRatioHigh)
    fit.failure = "variance ratio " + FormatNumber(fit.variance_ratio) + " outside [0.8, 1.25]";
  else if (fit.within_2db_fraction < fit.within_2db_floor)
    fit.failure = "within-2-dB fraction " + FormatNumber(fit.within_2db_fraction) + " below the floor " +
                  FormatNumber(fit.within_2db_floor) + " for " + FormatNumber(psd.degrees_of_freedom) + " degrees of freedom";
  fit.passed = fit.failure.empty();
}

PsdFit FitPsdShape(const MeasuredPsd& psd, const PsdModelShape& shape) {
  const double nu = psd.degrees_of_freedom;
  const double bias = Digamma(0.5 * nu) - std::log(0.5 * nu);
  const double loss_corner = 2.0 * std::sqrt(Trigamma(0.5 * nu));
  Solution best;
  const DataSummary d = Summarise(psd);
  for (std::vector<double>& start : StartingPoints(psd, d, shape, bias)) {
    Solution s = Solve(psd, d, shape, std::move(start), bias, loss_corner);
    // A converged solution beats any that did not; then the lower cost wins.
    if ((s.converged && !best.converged) || (s.converged == best.converged && s.cost < best.cost)) best = std::move(s);
  }
  PsdFit fit;
  fit.shape = shape;
  fit.parameters = std::move(best.parameters);
  fit.termination = best.termination;
  fit.converged = best.converged;
  fit.bic = Bic(psd, fit, bias);
  EvaluateFitQuality(psd, fit);
  return fit;
}

PsdFit FitPsd(const MeasuredPsd& psd, PsdModelChoice choice, bool transverse) {
  std::vector<PsdModelShape> shapes;
  if (choice == PsdModelChoice::kVonKarman || choice == PsdModelChoice::kAuto)
    shapes.push_back({PsdFamily::kVonKarman, 1, transverse});
  if (choice == PsdModelChoice::kRational || choice == PsdModelChoice::kAuto)
    for (int n = 1; n <= kMaxRationalOrder; ++n) shapes.push_back({PsdFamily::kRational, n, false});
  if (choice == PsdModelChoice::kPeaks || choice == PsdModelChoice::kAuto)
    for (int k = 1; k <= kMaxPeakCount; ++k) shapes.push_back({PsdFamily::kPeaks, k, false});
  // A shape with more parameters than the data has points is not identifiable.
  std::size_t positive = 0;
  for (double s : psd.density) positive += s > 0 ? 1 : 0;
  // Orders of a family are tried upward; the search stops once two successive orders have not lowered
  // the family's least BIC (higher orders only add parameters the data do not support).
  std::vector<PsdFit> fits;
  PsdFamily family = shapes.front().family;
  double family_best_bic = std::numeric_limits<double>::infinity();
  int orders_without_gain = 0;
  for (const PsdModelShape& shape : shapes) {
    if (shape.family != family) family = shape.family, family_best_bic = std::numeric_limits<double>::infinity(), orders_without_gain = 0;
    if (orders_without_gain >= 2) continue;
    if (static_cast<std::size_t>(shape.ParameterCount()) >= positive) continue;
    fits.push_back(FitPsdShape(psd, shape));
    const PsdFit& f = fits.back();
    if (f.converged && f.bic < family_best_bic) {
      family_best_bic = f.bic;
      orders_without_gain = 0;
    } else {
      ++orders_without_gain;
    }
  }
  if (fits.empty())
    throw InputError("PSD fit", std::to_string(positive) + " positive densities",
                     "too few for any " + std::string(kPsdModelChoiceNames[static_cast<int>(choice)]) + " model (the smallest has " +
                         std::to_string(shapes.front().ParameterCount()) + " parameters; a fit needs more points than parameters)");
  // Order by: passed, then converged, then BIC.
  auto rank = [](const PsdFit& f) { return f.passed ? 0 : (f.converged ? 1 : 2); };
  const auto best = std::min_element(fits.begin(), fits.end(), [&](const PsdFit& a, const PsdFit& b) {
    if (choice == PsdModelChoice::kAuto && rank(a) != rank(b)) return rank(a) < rank(b);
    if (a.converged != b.converged) return a.converged;
    return a.bic < b.bic;
  });
  return *best;
}

}  // namespace deckwake::fits
