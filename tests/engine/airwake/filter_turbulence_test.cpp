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
  FilterTurbulence turbulence(model, state, {dt, 7, 3, 1, false});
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
  FilterTurbulence same(model, state, {0.05, 1, 0, 2, true}), apart(model, state, {0.05, 1, 0, 2, false});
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

}  // namespace
}  // namespace deckwake::airwake
