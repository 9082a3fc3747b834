// Filter turbulence at a point between nodes reproduces the target PSD (Welch), including at beta 20
// deg where extrapolation gives one configuration a negative weight.
//
// The database (tests/support/test_database.h, LoadFilteredTestDatabase): the test database's layout
// with PSD tables that are exactly the spectra of known filters, and those filters attached as its
// fits, so the check isolates the blending rule from the fitting.
// Every configuration has the same shape at a node, so the negative-weight rule (drop and rescale to
// the target variance) is exact here; with differing shapes it keeps the variance, not the shape.
//
// Bounds: a band mean of M Welch bins has relative standard deviation sqrt(2 / (nu M) x 35/18)
// (tests/fits/welch_test.cpp); each band is within 5 of those plus 10 % for the atmosphere's share,
// whose von Karman filter is within 0.4 dB (tests/fits/von_karman_filter_design_test.cpp).
#include "engine/airwake/filter_turbulence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/airwake/database_io.h"
#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "fits/psd_model.h"
#include "fits/spatial_correlation.h"
#include "fits/spectral_filter_realization.h"
#include "fits/welch.h"
#include "tests/support/temporary_directory.h"
#include "tests/support/test_database.h"

namespace deckwake::airwake {
namespace {

void ExpectRecordHasTargetPsd(double beta_deg) {
  testing::TemporaryDirectory dir;
  const ShipDatabase db = testing::LoadFilteredTestDatabase(dir.Sub("db"));
  const AirwakeModel model(db);
  const WindCondition condition{units::KnotsToMps(50), units::DegToRad(beta_deg), 0.0};
  const ship::ShipPose pose = ship::ShipPose::AtRest(db.geometry.deck_height_m, 0.0);
  const WakeState state = model.Resolve(condition, pose);
  const Vec3d p{-9.0, 1.5, -5.0};  // between nodes: x in [-12, -6], y in [0, 6], z in [-8, -2]
  const PointStencil stencil = model.Stencil(p);
  const double dt = 1.0 / 16.0;
  FilterTurbulence turbulence(model, state, {dt, 7, 3, 1, false, false, {}});
  const std::size_t n = 1 << 17;
  std::vector<double> record[3];
  for (auto& r : record) r.resize(n);
  Vec3d out[1];
  for (std::size_t k = 0; k < n; ++k) {
    turbulence.Step(state, {&p, 1}, {&stencil, 1}, pose, out);
    for (int i = 0; i < 3; ++i) record[i][k] = out[0][i];
  }
  fits::WelchOptions welch;
  welch.sample_rate_hz = 1.0 / dt;
  welch.segment_length = 1024;
  const std::size_t m = 16;
  for (int i = 0; i < 3; ++i) {
    const fits::PsdEstimate e = fits::EstimatePsdWelch(record[i], welch);
    const double sigma = std::sqrt(2.0 / (e.equivalent_degrees_of_freedom * m) * 35.0 / 18.0);
    std::vector<double> target(e.frequency_hz.size());
    std::vector<double> f = e.frequency_hz;
    model.PsdComponent(state, p, stencil, pose, i, f, target);
    // Bands from 0.1 Hz to the table's top (3.94 Hz): above it the tables, and so the target, stop.
    int bands = 0;
    for (std::size_t first = 7; first + m < 250; first += m, ++bands) {
      double measured = 0, expected = 0;
      for (std::size_t k = first; k < first + m; ++k) measured += e.density[k], expected += target[k];
      EXPECT_NEAR(measured / expected, 1.0, 5 * sigma + 0.1) << "component " << i << ", band from " << f[first] << " Hz, beta " << beta_deg;
    }
    EXPECT_GE(bands, 14);
  }
}

TEST(FilterTurbulence, RecordHasTheInterpolatedPsdBetweenNodes) { ExpectRecordHasTargetPsd(10.0); }

TEST(FilterTurbulence, RecordHasTheTargetPsdWithANegativeWeightAtBeta20) {
  // At 20 deg the rules weight v50_b15 by 0.889 and v50_b0 by -0.222 (docs/ship_database_format.md sec. 7).
  testing::TemporaryDirectory dir;
  const ShipDatabase db = testing::LoadFilteredTestDatabase(dir.Sub("db"));
  const AirwakeModel model(db);
  const WakeState state = model.Resolve({units::KnotsToMps(50), units::DegToRad(20.0), 0.0},
                                        ship::ShipPose::AtRest(db.geometry.deck_height_m, 0.0));
  bool negative = false;
  for (int k = 0; k < state.answer.count; ++k) negative = negative || state.answer.weights[k].weight < 0;
  ASSERT_TRUE(negative);
  ExpectRecordHasTargetPsd(20.0);
}

TEST(FilterTurbulence, RefusesADatabaseWithoutFitsAndAFailedNode) {
  testing::TemporaryDirectory dir;
  ShipDatabase db = testing::LoadFilteredTestDatabase(dir.Sub("db"));
  const ship::ShipPose pose = ship::ShipPose::AtRest(db.geometry.deck_height_m, 0.0);
  const WindCondition head{units::KnotsToMps(50), 0.0, 0.0};
  {
    ShipDatabase unfitted = db;
    for (auto& c : unfitted.configurations) c.filters.reset();
    const AirwakeModel model(unfitted);
    EXPECT_THROW(FilterTurbulence(model, model.Resolve(head, pose), {}), InputError);
  }
  const AirwakeModel probe(db);
  const Vec3d p{-9.0, 1.5, -5.0};
  const PointStencil stencil = probe.Stencil(p);
  db.configurations[0].filters->node[stencil.cell[0].node[0] * 3 + 2].passed = false;
  db.configurations[0].filters->node[stencil.cell[0].node[0] * 3 + 2].failure = "test failure";
  const AirwakeModel model(db);
  const WakeState state = model.Resolve(head, pose);
  FilterTurbulence turbulence(model, state, {});
  Vec3d out[1];
  try {
    turbulence.Step(state, {&p, 1}, {&stencil, 1}, pose, out);
    FAIL() << "a failed node was used";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("component w"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test failure"), std::string::npos) << e.what();
  }
}

TEST(FilterTurbulence, IdenticalPhasesShareProcessesAndIndependentOnesDoNot) {
  testing::TemporaryDirectory dir;
  const ShipDatabase db = testing::LoadFilteredTestDatabase(dir.Sub("db"));
  const AirwakeModel model(db);
  const ship::ShipPose pose = ship::ShipPose::AtRest(db.geometry.deck_height_m, 0.0);
  const WakeState state = model.Resolve({units::KnotsToMps(50), 0.0, 0.0}, pose);
  // Two points in the same cell, at the same position: identical phases give the same signal.
  const Vec3d points[2] = {{-9.0, 1.5, -5.0}, {-9.0, 1.5, -5.0}};
  const PointStencil stencils[2] = {model.Stencil(points[0]), model.Stencil(points[1])};
  FilterTurbulence same(model, state, {0.05, 1, 0, 2, true, false, {}}), apart(model, state, {0.05, 1, 0, 2, false, false, {}});
  Vec3d a[2], b[2];
  for (int k = 0; k < 50; ++k) {
    same.Step(state, points, stencils, pose, a);
    apart.Step(state, points, stencils, pose, b);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(a[0][i], a[1][i]);
      EXPECT_NE(b[0][i], b[1][i]);
    }
  }
  EXPECT_EQ(2 * same.active_process_count(), apart.active_process_count());
}

TEST(FilterTurbulence, CorrelatedPhasesGiveTheModelsCorrelationBetweenPoints) {
  // Two points 3 m apart along x in one cell; every component's model has L = 8 m on each axis, so the
  // points' filtered fluctuations have the correlation exp(-3 / 8) = 0.687.
  //
  // Bound: Bartlett's formula for the sample correlation of two series with the same autocorrelation
  // r(l): var(rho_hat) = (1 - rho^2)^2 / N x sum_l r(l)^2 (the sum over all lags, here to 2000 steps,
  // from the filter's exact autocovariance); 5 standard deviations.
  testing::TemporaryDirectory dir;
  ShipDatabase db = testing::LoadFilteredTestDatabase(dir.Sub("db"));
  for (Configuration& c : db.configurations) {
    c.correlation.emplace();
    for (auto& row : c.correlation->model.length_m) row = {8.0, 8.0, 8.0};
  }
  const AirwakeModel model(db);
  const ship::ShipPose pose = ship::ShipPose::AtRest(db.geometry.deck_height_m, 0.0);
  const WakeState state = model.Resolve({units::KnotsToMps(50), 0.0, 0.0}, pose);
  const Vec3d points[2] = {{-10.5, 1.5, -5.0}, {-7.5, 1.5, -5.0}};
  const PointStencil stencils[2] = {model.Stencil(points[0]), model.Stencil(points[1])};
  const double dt = 1.0 / 16.0;
  FilterTurbulence correlated(model, state, {dt, 3, 0, 2, false, true, {}});
  const std::size_t n = 1 << 17;
  std::vector<double> a(n), b(n);
  Vec3d out[2];
  for (std::size_t k = 0; k < n; ++k) {
    correlated.Step(state, points, stencils, pose, out);
    a[k] = out[0].z, b[k] = out[1].z;
  }
  const double rho = std::exp(-3.0 / 8.0);
  // The autocorrelation of the w filter, sampled at dt.
  const std::vector<double> r = turbulence::Autocovariance(turbulence::Discretise(db.configurations[0].filters->filters[2], dt), 2000);
  double sum_r2 = 0;
  for (std::size_t l = 0; l < r.size(); ++l) sum_r2 += (l == 0 ? 1.0 : 2.0) * (r[l] / r[0]) * (r[l] / r[0]);
  const double sigma = (1 - rho * rho) * std::sqrt(sum_r2 / n);
  EXPECT_NEAR(fits::CorrelationCoefficient(a, b), rho, 5 * sigma);
  // Without a model, correlated phases are refused.
  ShipDatabase plain = testing::LoadFilteredTestDatabase(dir.Sub("plain"));
  const AirwakeModel plain_model(plain);
  EXPECT_THROW(FilterTurbulence(plain_model, state, {dt, 3, 0, 2, false, true, {}}), InputError);
}

TEST(FilterTurbulence, TheHighFrequencyCorrectionAddsItsBandPassProcess) {
  // The band-pass filter's variance is sigma^2 exactly; with the correction on, the record is the same
  // record plus an independent band-pass process (it draws on its own Philox slots), whose variance is
  // (sigma_ratio V)^2 within 5 Bartlett standard deviations and whose Welch PSD peaks at the centre.
  EXPECT_NEAR(turbulence::StationaryVariance(turbulence::BandPassFilter(2.5, 0.4, 1.3)), 1.69, 1e-9);
  testing::TemporaryDirectory dir;
  const ShipDatabase db = testing::LoadFilteredTestDatabase(dir.Sub("db"));
  const AirwakeModel model(db);
  const ship::ShipPose pose = ship::ShipPose::AtRest(db.geometry.deck_height_m, 0.0);
  const WakeState state = model.Resolve({units::KnotsToMps(50), 0.0, 0.0}, pose);
  const Vec3d p{-9.0, 1.5, -5.0};
  const PointStencil stencil = model.Stencil(p);
  const double dt = 1.0 / 32.0, ratio = 0.02;
  FilterTurbulence plain(model, state, {dt, 5, 0, 1, false, false, {}});
  FilterTurbulence corrected(model, state, {dt, 5, 0, 1, false, false, {2.5, 0.4, {ratio, ratio, ratio}}});
  const std::size_t n = 1 << 16;
  std::vector<double> difference(n);
  Vec3d a[1], b[1];
  for (std::size_t k = 0; k < n; ++k) {
    plain.Step(state, {&p, 1}, {&stencil, 1}, pose, a);
    corrected.Step(state, {&p, 1}, {&stencil, 1}, pose, b);
    difference[k] = b[0].x - a[0].x;
  }
  double var = 0;
  for (double d : difference) var += d * d;
  var /= n;
  const double sigma = ratio * state.relative.speed_mps;
  // Bartlett for a variance estimate: var(s^2 / sigma^2) = 2 / N x sum_l r(l)^2, r the band-pass's
  // exact normalised autocorrelation.
  const std::vector<double> r = turbulence::Autocovariance(turbulence::Discretise(turbulence::BandPassFilter(2.5, 0.4, 1.0), dt), 4096);
  double sum_r2 = 0;
  for (std::size_t l = 0; l < r.size(); ++l) sum_r2 += (l == 0 ? 1.0 : 2.0) * (r[l] / r[0]) * (r[l] / r[0]);
  EXPECT_NEAR(var / (sigma * sigma), 1.0, 5 * std::sqrt(2.0 * sum_r2 / n));
  fits::WelchOptions welch;
  welch.sample_rate_hz = 1.0 / dt;
  welch.segment_length = 512;
  const fits::PsdEstimate e = fits::EstimatePsdWelch(difference, welch);
  std::size_t peak = 1;
  for (std::size_t k = 1; k < e.density.size(); ++k)
    if (e.density[k] > e.density[peak]) peak = k;
  EXPECT_NEAR(e.frequency_hz[peak], 2.5, 0.5);  // a broad peak (zeta 0.4): its maximum within the half-power band
}

}  // namespace
}  // namespace deckwake::airwake
