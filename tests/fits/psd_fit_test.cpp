// PSD model identification: the cost function's derivatives, the models' closed forms, and recovery of
// known spectra from simulated estimates.
//
// Statistical bounds. A simulated estimate is S(f_k) chi2_nu / nu at each of N points, independent
// (nu = 28, N = 63, as the shipped tables). In log space each point has standard deviation
// sigma = sqrt(psi'(nu / 2)) (0.27, or 1.17 dB). A least-squares fit with k parameters leaves a mean
// squared error of the fitted curve at the data points of sigma^2 k / N (the trace of the hat matrix
// over N); the Huber loss costs a few per cent of efficiency. Each bound is three times that rms, which
// a fixed seed passes unless the fit is wrong.
#include "fits/psd_fit.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "engine/core/input_error.h"
#include "fits/chi_square.h"
#include "fits/psd_model.h"

namespace deckwake::fits {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegreesOfFreedom = 28;
constexpr double kDbPerNeper = 10.0 / std::numbers::ln10;
constexpr double kBoundFactor = 3.0;
constexpr double kFiniteDifferenceTolerance = 1e-6;  ///< relative, central differences with h = 1e-5

/// N(0,1) by Box-Muller from the raw output of a fixed-seed std::mt19937_64 (its sequence is fixed by
/// the standard; std::normal_distribution's is not).
class Normals {
 public:
  explicit Normals(std::uint64_t seed) : engine_(seed) {}
  double Next() {
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

/// The shipped tables' frequencies: Welch bins 1..63 of 128-sample segments at 8 Hz.
std::vector<double> TableFrequencies() {
  std::vector<double> f;
  for (int k = 1; k < 64; ++k) f.push_back(k * 8.0 / 128.0);
  return f;
}

/// S(f_k) chi2_nu / nu at every table frequency.
MeasuredPsd SimulatedEstimate(const PsdModelShape& shape, const std::vector<double>& truth, std::uint64_t seed) {
  Normals normals(seed);
  MeasuredPsd psd;
  psd.frequency_hz = TableFrequencies();
  psd.degrees_of_freedom = kDegreesOfFreedom;
  for (double f : psd.frequency_hz) {
    double chi2 = 0;
    for (int i = 0; i < static_cast<int>(kDegreesOfFreedom); ++i) {
      const double z = normals.Next();
      chi2 += z * z;
    }
    psd.density.push_back(Psd(shape, truth, f) * chi2 / kDegreesOfFreedom);
  }
  return psd;
}

/// rms over the table of 10 log10(fitted / truth) [dB].
double RmsErrorAgainstTruthDb(const PsdFit& fit, const PsdModelShape& shape, const std::vector<double>& truth) {
  double sum = 0;
  const std::vector<double> f = TableFrequencies();
  for (double fk : f) {
    const double e = kDbPerNeper * (LogPsd(fit.shape, fit.parameters.data(), fk) - LogPsd(shape, truth.data(), fk));
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(f.size()));
}

double RecoveryBoundDb(const PsdFit& fit) {
  const double sigma_db = kDbPerNeper * std::sqrt(Trigamma(0.5 * kDegreesOfFreedom));
  return kBoundFactor * sigma_db * std::sqrt(fit.shape.ParameterCount() / 63.0);
}

// A peaked spectrum of order 3: a real pole at 0.3 Hz, a resonant pair at 0.8 Hz (zeta 0.3), a double
// real zero at 1.5 Hz (zeta 1). Parameters: ln g, ln f_pair, ln zeta, ln f_real, ln f_zero, ln zeta_zero.
const PsdModelShape kRational3{PsdFamily::kRational, 3, false};
std::vector<double> Rational3Truth() {
  return {std::log(0.02), std::log(0.8), std::log(0.3), std::log(0.3), std::log(1.5), 0.0};
}

TEST(PsdModel, EveryCostFunctionMatchesCentralDifferences) {
  std::vector<std::pair<PsdModelShape, std::vector<double>>> cases = {
      {{PsdFamily::kVonKarman, 1, false}, {std::log(0.01), std::log(0.5)}},
      {{PsdFamily::kVonKarman, 1, true}, {std::log(0.02), std::log(1.5)}},
      {{PsdFamily::kPeaks, 2, false}, {std::log(0.05), std::log(0.2), std::log(0.01), std::log(0.6), std::log(0.3),
                                       std::log(0.002), std::log(2.0), std::log(0.5)}}};
  for (int n = 1; n <= kMaxRationalOrder; ++n) {
    std::vector<double> p{std::log(0.1)};
    for (int i = 1; i < 2 * n; ++i) p.push_back(std::log(0.2 + 0.37 * i));
    cases.push_back({{PsdFamily::kRational, n, false}, p});
  }
  for (const auto& [shape, p] : cases) {
    for (double f : {0.07, 0.9, 3.1}) {
      const auto cost = MakeLogPsdCostFunction(shape, f, 0.003, -0.03);
      const int k = shape.ParameterCount();
      std::vector<double> jacobian(k);
      double residual = 0;
      const double* blocks[] = {p.data()};
      double* jacobians[] = {jacobian.data()};
      ASSERT_TRUE(cost->Evaluate(blocks, &residual, jacobians));
      EXPECT_NEAR(residual, LogPsd(shape, p.data(), f) - 0.03 - std::log(0.003), 1e-12);
      for (int i = 0; i < k; ++i) {
        std::vector<double> up = p, down = p;
        const double h = 1e-5;
        up[i] += h;
        down[i] -= h;
        const double numeric = (LogPsd(shape, up.data(), f) - LogPsd(shape, down.data(), f)) / (2 * h);
        EXPECT_NEAR(jacobian[i], numeric, kFiniteDifferenceTolerance * std::max(1.0, std::abs(numeric)))
            << PsdModelName(shape) << " parameter " << i << " at " << f << " Hz";
      }
    }
  }
}

TEST(PsdModel, VonKarmanIntegratesToItsVariance) {
  // With y = sqrt(70.8) f T and int_0^inf (1 + y^2)^-p dy = sqrt(pi) Gamma(p - 1/2) / (2 Gamma(p)),
  // int_0^inf y^2 (1 + y^2)^-p dy = sqrt(pi) Gamma(p - 3/2) / (4 Gamma(p)), the integrals are s2 times
  // these factors, which differ from 1 only by the rounding of ESDU's 70.8 (by 1.5e-4 and 5.8e-4).
  auto beta_like = [](double p, double shift, double divisor) {
    return std::sqrt(kPi) * std::exp(std::lgamma(p - shift) - std::lgamma(p)) / divisor;
  };
  const double a = kVonKarmanA, b = kVonKarmanB;
  const double factor[2] = {4.0 / std::sqrt(a) * beta_like(5.0 / 6, 0.5, 2),
                            2.0 / std::sqrt(a) * (beta_like(11.0 / 6, 0.5, 2) + b / a * beta_like(11.0 / 6, 1.5, 4))};
  for (bool transverse : {false, true}) {
    EXPECT_NEAR(factor[transverse], 1.0, 1e-3);
    // Substitute f = tan(theta) / T over (0, pi/2) and integrate by the midpoint rule.
    const PsdModelShape shape{PsdFamily::kVonKarman, 1, transverse};
    const std::vector<double> p{std::log(0.013), std::log(0.7)};
    double sum = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const double theta = (i + 0.5) * (kPi / 2) / n;
      const double f = std::tan(theta) / 0.7;
      sum += Psd(shape, p, f) / (0.7 * std::cos(theta) * std::cos(theta)) * (kPi / 2) / n;
    }
    // The midpoint rule converges slowly at theta = pi/2, where the integrand grows like cos^(-1/3).
    EXPECT_NEAR(sum / (0.013 * factor[transverse]), 1.0, 3e-5) << transverse;
  }
}

TEST(PsdModel, RationalIsTheSquaredGainOfItsPolesAndZeros) {
  const std::vector<double> p = Rational3Truth();
  const double g = 0.02, wp = 2 * kPi * 0.8, zeta = 0.3, wr = 2 * kPi * 0.3, wz = 2 * kPi * 1.5;
  for (double f : {0.01, 0.3, 0.8, 2.0, 10.0}) {
    const std::complex<double> s(0, 2 * kPi * f);
    const std::complex<double> h = g * (s + wz) * (s + wz) / ((s * s + 2 * zeta * wp * s + wp * wp) * (s + wr));
    EXPECT_NEAR(Psd(kRational3, p, f) / std::norm(h), 1.0, 1e-12) << f;
  }
}

TEST(PsdFit, TwoDbFractionAndFloorFollowTheChiSquare) {
  // Direct numerical integral of the chi2_28 density over [28 / 10^0.2, 28 x 10^0.2].
  const double nu = kDegreesOfFreedom, lo = nu / std::pow(10.0, 0.2), hi = nu * std::pow(10.0, 0.2);
  double sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = lo + (i + 0.5) * (hi - lo) / n;
    sum += std::exp((nu / 2 - 1) * std::log(x) - x / 2 - (nu / 2) * std::log(2.0) - std::lgamma(nu / 2)) * (hi - lo) / n;
  }
  EXPECT_NEAR(Within2dbExpectedFraction(nu), sum, 1e-8);
  EXPECT_NEAR(Within2dbExpectedFraction(nu), 0.909, 0.001);  // "about 91 %" for the shipped tables
  const double p = Within2dbExpectedFraction(nu);
  EXPECT_NEAR(Within2dbFloor(nu, 63), p - 3 * std::sqrt(p * (1 - p) / 31.5), 1e-12);
}

TEST(PsdFit, RecoversAKnownRationalSpectrum) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const MeasuredPsd psd = SimulatedEstimate(kRational3, Rational3Truth(), seed);
    const PsdFit fit = FitPsd(psd, PsdModelChoice::kRational, false);
    EXPECT_TRUE(fit.passed) << fit.failure;
    EXPECT_EQ(fit.termination, "CONVERGENCE");
    EXPECT_LE(RmsErrorAgainstTruthDb(fit, kRational3, Rational3Truth()), RecoveryBoundDb(fit)) << PsdModelName(fit.shape);
    EXPECT_GE(fit.variance_ratio, 0.8);
    EXPECT_LE(fit.variance_ratio, 1.25);
  }
}

TEST(PsdFit, RecoversAKnownVonKarmanSpectrum) {
  const PsdModelShape shape{PsdFamily::kVonKarman, 1, true};
  const std::vector<double> truth{std::log(0.012), std::log(0.9)};
  const MeasuredPsd psd = SimulatedEstimate(shape, truth, 7);
  const PsdFit fit = FitPsd(psd, PsdModelChoice::kVonKarman, true);
  ASSERT_TRUE(fit.passed) << fit.failure;
  EXPECT_LE(RmsErrorAgainstTruthDb(fit, shape, truth), RecoveryBoundDb(fit));
}

TEST(PsdFit, RecoversAKnownPeakSpectrum) {
  const PsdModelShape shape{PsdFamily::kPeaks, 1, false};
  const std::vector<double> truth{std::log(0.02), std::log(0.15), std::log(0.01), std::log(0.7), std::log(0.25)};
  const MeasuredPsd psd = SimulatedEstimate(shape, truth, 11);
  const PsdFit fit = FitPsd(psd, PsdModelChoice::kPeaks, false);
  ASSERT_TRUE(fit.passed) << fit.failure;
  EXPECT_LE(RmsErrorAgainstTruthDb(fit, shape, truth), RecoveryBoundDb(fit));
}

TEST(PsdFit, AutoPrefersAPassingModelAndTheRationalFitsAVonKarmanToo) {
  const PsdModelShape shape{PsdFamily::kVonKarman, 1, false};
  const std::vector<double> truth{std::log(0.01), std::log(1.2)};
  const MeasuredPsd psd = SimulatedEstimate(shape, truth, 5);
  const PsdFit fit = FitPsd(psd, PsdModelChoice::kAuto, false);
  EXPECT_TRUE(fit.passed) << fit.failure;
  const PsdFit rational = FitPsd(psd, PsdModelChoice::kRational, false);
  EXPECT_TRUE(rational.passed) << rational.failure;
}

TEST(PsdFit, AComblikeSpectrumFailsAndSaysWhy) {
  // Every point 2.04 dB above or below a smooth spectrum: the variance ratio stays near 0.9, but no
  // model can come within 2 dB of the points.
  MeasuredPsd psd;
  psd.frequency_hz = TableFrequencies();
  psd.degrees_of_freedom = kDegreesOfFreedom;
  for (std::size_t k = 0; k < psd.frequency_hz.size(); ++k)
    psd.density.push_back(Psd(kRational3, Rational3Truth(), psd.frequency_hz[k]) * (k % 2 == 0 ? 1.6 : 1.0 / 1.6));
  const PsdFit fit = FitPsd(psd, PsdModelChoice::kRational, false);
  EXPECT_FALSE(fit.passed);
  EXPECT_NE(fit.failure.find("within-2-dB fraction"), std::string::npos) << fit.failure;
  EXPECT_LT(fit.within_2db_fraction, fit.within_2db_floor);
}

TEST(PsdFit, ReportsPerOctaveErrors) {
  const MeasuredPsd psd = SimulatedEstimate(kRational3, Rational3Truth(), 4);
  const PsdFit fit = FitPsd(psd, PsdModelChoice::kRational, false);
  // 0.0625 .. 3.9375 Hz: octaves from 0.0625 Hz, the last [2, 4) Hz.
  ASSERT_EQ(fit.bands.size(), 6u);
  std::size_t points = 0;
  for (const BandError& b : fit.bands) points += b.points;
  EXPECT_EQ(points, 63u);
  EXPECT_EQ(fit.bands[5].points, 32u);
  EXPECT_DOUBLE_EQ(fit.bands[5].low_hz, 2.0);
}

TEST(PsdFit, TooFewPointsForAFamilyIsAnInputError) {
  MeasuredPsd psd;
  psd.frequency_hz = {0.1, 0.2, 0.3, 0.4, 0.5};
  psd.density = {1, 0.8, 0.5, 0.3, 0.2};
  psd.degrees_of_freedom = 28;
  EXPECT_THROW(FitPsd(psd, PsdModelChoice::kPeaks, false), InputError);  // peaks(1) has 5 parameters
  EXPECT_NO_THROW(FitPsd(psd, PsdModelChoice::kRational, false));
}

TEST(PsdFit, RejectsMalformedData) {
  MeasuredPsd psd;
  psd.frequency_hz = {0.1, 0.2, 0.2, 0.4};
  psd.density = {1, 1, 1, 1};
  psd.degrees_of_freedom = 10;
  EXPECT_THROW(ValidateMeasuredPsd(psd, "x.csv"), InputError);
  psd.frequency_hz = {0.1, 0.2, 0.3, 0.4};
  psd.density = {1, -1, 1, 1};
  try {
    ValidateMeasuredPsd(psd, "x.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace deckwake::fits
