// The engine's von Karman filters are the fits this module makes, and they carry the spectra.
#include "fits/von_karman_filter_design.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/airwake/boundary_layer.h"
#include "engine/turbulence/von_karman_filter.h"
#include "fits/spectral_filter_realization.h"

namespace deckwake::fits {
namespace {

constexpr double kConstantTolerance = 1e-6;  ///< relative: a refit on another platform may round differently

std::string Initialiser(const turbulence::ContinuousFilter& f) {
  std::string s;
  char buf[64];
  for (int k = 0; k < 4; ++k) std::snprintf(buf, sizeof buf, " a%d %.17g", k, f.A[3 * turbulence::kMaxFilterOrder + k]), s += buf;
  for (int k = 0; k < 4; ++k) std::snprintf(buf, sizeof buf, " c%d %.17g", k, f.C[k]), s += buf;
  std::snprintf(buf, sizeof buf, " w %.17g", f.B[3]);
  return s + buf;
}

TEST(VonKarmanFilterDesign, EngineConstantsAreTheFit) {
  for (bool transverse : {false, true}) {
    const PsdFit fit = FitVonKarmanShape(transverse, 4);
    ASSERT_TRUE(fit.converged) << fit.termination;
    const turbulence::ContinuousFilter refit = RealiseRationalFilter(fit.shape, fit.parameters);
    const turbulence::ContinuousFilter engine = turbulence::VonKarmanFilter(transverse);
    for (int i = 0; i < turbulence::kMaxFilterOrder * turbulence::kMaxFilterOrder; ++i)
      EXPECT_NEAR(engine.A[i], refit.A[i], kConstantTolerance * std::max(1.0, std::abs(refit.A[i])))
          << "update engine/turbulence/von_karman_filter.h:" << Initialiser(refit);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(engine.B[i], refit.B[i], kConstantTolerance * std::max(1.0, std::abs(refit.B[i])));
      EXPECT_NEAR(engine.C[i], refit.C[i], kConstantTolerance * std::max(1.0, std::abs(refit.C[i])));
    }
  }
}

TEST(VonKarmanFilterDesign, FiltersCarryTheAtmosphereSpectra) {
  // Against the engine's own von Karman PSD (ESDU 74031 forms) at sigma = 1.3 m/s, L = 25 m, U = 20 m/s,
  // over the design band in physical frequency: within the stated 0.22 / 0.40 dB.
  const double sigma = 1.3, length = 25, speed = 20;
  for (int component : {0, 1}) {
    const bool transverse = component == 1;
    const double t = turbulence::VonKarmanTimeScale(transverse, length, speed);
    turbulence::ContinuousFilter f = turbulence::VonKarmanFilter(transverse);
    for (double& v : f.A) v /= t;
    for (double& v : f.B) v /= t;
    for (double& v : f.C) v *= sigma * std::sqrt(t);
    double worst = 0;
    for (double x = kVonKarmanDesignLowHz; x <= kVonKarmanDesignHighHz; x *= 1.05) {
      const double freq = x / t;
      worst = std::max(worst, std::abs(10 * std::log10(f.Psd(freq) / airwake::VonKarmanPsd(component, freq, sigma, length, speed))));
    }
    EXPECT_LE(worst, transverse ? 0.41 : 0.23) << "transverse " << transverse;
  }
}

}  // namespace
}  // namespace deckwake::fits
