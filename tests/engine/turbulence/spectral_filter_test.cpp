// Spectral filters: exact discretisation against the closed form of a first-order filter, stationary
// variance against the PSD integral, and the PSD of a long record against the filter's (Welch).
//
// Statistical bound for the Welch comparison: a band mean of M Hann bins with nu dof each has relative
// standard deviation sqrt(2 / (nu M) x 35/18) (tests/fits/welch_test.cpp); the bound is 5 of those.
#include "engine/turbulence/spectral_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "fits/psd_model.h"
#include "fits/spectral_filter_realization.h"
#include "fits/welch.h"
#include "tests/support/allocation_counter.h"

namespace deckwake::turbulence {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTight = 1e-12;

ContinuousFilter FirstOrder(double a, double b, double c) {
  ContinuousFilter f;
  f.order = 1;
  f.A[0] = -a;
  f.B[0] = b;
  f.C[0] = c;
  return f;
}

// The order-3 peaked model of tests/fits/psd_fit_test.cpp, realised.
ContinuousFilter PeakedFilter() {
  const fits::PsdModelShape shape{fits::PsdFamily::kRational, 3, false};
  return fits::RealiseRationalFilter(shape, {std::log(0.02), std::log(0.8), std::log(0.3), std::log(0.3), std::log(1.5), 0.0});
}

TEST(SpectralFilter, FirstOrderDiscretisationIsTheClosedForm) {
  // dx = -a x dt + b w, w of two-sided density 1/2: Phi = e^(-a dt), Qd = b^2 (1 - e^(-2 a dt)) / (4 a),
  // P = b^2 / (4 a).
  const double a = 3.0, b = 2.0, dt = 0.05;
  const DiscreteFilter d = Discretise(FirstOrder(a, b, 1.0), dt);
  EXPECT_NEAR(d.Phi[0], std::exp(-a * dt), kTight);
  EXPECT_NEAR(d.noise[0] * d.noise[0], b * b * (1 - std::exp(-2 * a * dt)) / (4 * a), kTight);
  EXPECT_NEAR(d.stationary[0] * d.stationary[0], b * b / (4 * a), kTight);
  // The one-sided PSD b^2 / (a^2 + w^2) integrates over f >= 0 to b^2 / (4 a): the same variance.
  EXPECT_NEAR(FirstOrder(a, b, 1.0).Psd(0.7), b * b / (a * a + std::pow(2 * kPi * 0.7, 2)), kTight);
}

TEST(SpectralFilter, AFastPoleIsDiscretisedByRepeatedDoubling) {
  // a dt = 2000: e^(a dt) overflows a direct Van Loan exponential; the doubled steps stay exact.
  const double a = 40000.0, b = 3.0, dt = 0.05;
  const DiscreteFilter d = Discretise(FirstOrder(a, b, 1.0), dt);
  EXPECT_NEAR(d.Phi[0], 0.0, kTight);
  EXPECT_NEAR(d.noise[0] * d.noise[0] / (b * b / (4 * a)), 1.0, 1e-9);  // (1 - e^(-2 a dt)) = 1
  const DiscreteFilter slow = Discretise(FirstOrder(3.0, b, 1.0), dt);
  EXPECT_NEAR(slow.noise[0] * slow.noise[0], b * b * (1 - std::exp(-2 * 3.0 * dt)) / 12.0, kTight);
}

TEST(SpectralFilter, StationaryVarianceIsThePsdIntegral) {
  const ContinuousFilter f = PeakedFilter();
  // Midpoint rule on f = tan(theta) over (0, pi/2); the integrand falls like f^-2.
  double integral = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double theta = (i + 0.5) * (kPi / 2) / n;
    integral += f.Psd(std::tan(theta)) / (std::cos(theta) * std::cos(theta)) * (kPi / 2) / n;
  }
  const DiscreteFilter d = Discretise(f, 0.02);
  EXPECT_NEAR(OutputVariance(d) / integral, 1.0, 1e-6);
  // Compressing time by kappa turns the PSD into |H(f / kappa)|^2, whose integral is kappa times as
  // large; the output scale multiplies it by scale^2. (With kappa = V / V_c and scale^2 = V V_c this is
  // V^2 times the normalised variance, as Strouhal similarity requires.)
  EXPECT_NEAR(OutputVariance(Discretise(f, 0.02, 2.5, 3.0)) / (2.5 * 9.0 * integral), 1.0, 1e-6);
}

TEST(SpectralFilter, AutocovarianceIsTheFirstOrderClosedForm) {
  // R(l) = P e^(-a l dt) for a first-order filter.
  const double a = 2.0, b = 1.5, dt = 0.1;
  const std::vector<double> r = Autocovariance(Discretise(FirstOrder(a, b, 1.0), dt), 20);
  for (int l = 0; l < 20; ++l) EXPECT_NEAR(r[l], b * b / (4 * a) * std::exp(-a * l * dt), kTight) << l;
}

TEST(SpectralFilter, TimeScaleCompressesTheSpectrum) {
  // The filter with A and B scaled by kappa has the PSD |H(f / kappa)|^2.
  ContinuousFilter f = PeakedFilter(), g = f;
  const double kappa = 1.7;
  for (double& v : g.A) v *= kappa;
  for (double& v : g.B) v *= kappa;
  for (double fr : {0.1, 0.5, 1.3}) EXPECT_NEAR(g.Psd(fr) / f.Psd(fr / kappa), 1.0, 1e-12) << fr;
  // Discretise applies the same compression: Phi(kappa, dt) = Phi(1, kappa dt).
  const DiscreteFilter d1 = Discretise(f, 0.05 * kappa), d2 = Discretise(f, 0.05, kappa);
  for (int i = 0; i < kMaxFilterOrder * kMaxFilterOrder; ++i) EXPECT_NEAR(d1.Phi[i], d2.Phi[i], 1e-12);
}

TEST(SpectralFilter, RecordHasTheFilterPsd) {
  if (!testing::AllocationsCounted()) GTEST_SKIP() << "a ThreadSanitizer build keeps no allocation count";
  const ContinuousFilter f = PeakedFilter();
  const double dt = 1.0 / 16.0;
  const DiscreteFilter d = Discretise(f, dt);
  FilterSynthesizer synth(42, 7);
  synth.AddChannel(3, d);
  const std::size_t n = 1 << 17;
  std::vector<double> record(n);
  double value[1];
  const long before = testing::AllocationCount();
  for (std::size_t k = 0; k < n; ++k) {
    synth.Step(value);
    record[k] = value[0];
  }
  EXPECT_EQ(testing::AllocationCount(), before) << "Step allocated";
  fits::WelchOptions welch;
  welch.sample_rate_hz = 1.0 / dt;
  welch.segment_length = 1024;
  const fits::PsdEstimate estimate = fits::EstimatePsdWelch(record, welch);
  // Bands of M = 16 bins from 0.1 Hz to 4 Hz (Nyquist 8 Hz: aliasing adds < 1 % there, see below).
  const std::size_t m = 16;
  const double sigma = std::sqrt(2.0 / (estimate.equivalent_degrees_of_freedom * m) * 35.0 / 18.0);
  for (std::size_t first = 7; first + m < estimate.frequency_hz.size() / 2; first += m) {
    double measured = 0, expected = 0;
    for (std::size_t k = first; k < first + m; ++k) {
      measured += estimate.density[k];
      // The sampled process's PSD: the continuous one folded about the Nyquist frequency.
      const double fk = estimate.frequency_hz[k], fs = 1.0 / dt;
      double folded = 0;
      for (int alias = 0; alias < 50; ++alias) folded += f.Psd(alias * fs + fk) + (alias > 0 ? f.Psd(alias * fs - fk) : 0.0);
      expected += folded;
    }
    EXPECT_NEAR(measured / expected, 1.0, 5 * sigma) << "band from " << estimate.frequency_hz[first] << " Hz";
  }
}

TEST(SpectralFilter, DrawsDependOnlyOnSeedTrialSlotAndStep) {
  const DiscreteFilter d = Discretise(PeakedFilter(), 0.05);
  FilterSynthesizer a(1, 2), b(1, 2), c(1, 3);
  a.AddChannel(5, d);
  b.AddChannel(9, d);
  b.AddChannel(5, d);  // same slot as a's channel 0, added second
  c.AddChannel(5, d);
  double ya[1], yb[2], yc[1];
  for (int k = 0; k < 100; ++k) {
    a.Step(ya);
    b.Step(yb);
    c.Step(yc);
    EXPECT_EQ(ya[0], yb[1]);
    EXPECT_NE(ya[0], yc[0]);
    EXPECT_NE(yb[0], yb[1]);
  }
}

TEST(SpectralFilter, RefusesAnUnstableFilter) {
  EXPECT_THROW(Discretise(FirstOrder(-1.0, 1.0, 1.0), 0.05), std::invalid_argument);
  EXPECT_THROW(Discretise(FirstOrder(1.0, 1.0, 1.0), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace deckwake::turbulence
