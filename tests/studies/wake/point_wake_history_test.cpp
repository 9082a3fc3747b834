// Both turbulence methods of a point's wake history reproduce the same target PSD (Welch), between
// nodes of the filtered test database (tests/support/test_database.h).
//
// Bounds per band of M = 16 Welch bins. Filters: a Gaussian record, so the band mean's relative
// standard deviation is sqrt(2 / (nu M) x 35/18) (tests/fits/welch_test.cpp): 5 of those. Cosines:
// deterministic amplitudes, so the band power is the terms' inside it; the error is the one or two
// terms straddling each band edge (>= 140 terms a band here, < 1.5 %) plus the Hann window's leakage:
// 10 %.
#include "studies/wake/point_wake_history.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/airwake/database_io.h"
#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "fits/welch.h"
#include "tests/support/temporary_directory.h"
#include "tests/support/test_database.h"

namespace deckwake::wake {
namespace {

TEST(PointWakeHistory, CosinesAndFiltersReproduceTheSameTargetPsd) {
  testing::TemporaryDirectory dir;
  const airwake::ShipDatabase db = testing::LoadFilteredTestDatabase(dir.Sub("db"));
  const airwake::AirwakeModel model(db);
  PointWakeRequest r;
  r.condition = {units::KnotsToMps(50), units::DegToRad(10), 0.0};
  r.p_SQ_S = {-9.0, 1.5, -5.0};
  r.rate_hz = 16;
  r.duration_s = (1 << 15) / 16.0 - 1.0 / 16.0;  // 2^15 samples
  r.term_count = 2048;
  fits::WelchOptions welch;
  welch.sample_rate_hz = r.rate_hz;
  welch.segment_length = 1024;
  const std::size_t m = 16;
  for (auto method : {turbulence::TurbulenceMethod::kCosines, turbulence::TurbulenceMethod::kFilters}) {
    r.method = method;
    const PointWakeHistory h = ComputePointWakeHistory(model, r);
    ASSERT_EQ(h.samples.size(), 1u << 15);
    for (int i = 0; i < 3; ++i) {
      std::vector<double> record;
      for (const PointWakeSample& s : h.samples) record.push_back(s.va_S[i] - s.mean_S[i]);
      const fits::PsdEstimate e = fits::EstimatePsdWelch(record, welch);
      std::vector<double> target(e.frequency_hz.size());
      const ship::ShipPose pose = ship::ShipPose::AtRest(db.geometry.deck_height_m, 0.0);
      model.PsdComponent(h.initial_state, r.p_SQ_S, model.Stencil(r.p_SQ_S), pose, i, e.frequency_hz, target);
      const double bound = method == turbulence::TurbulenceMethod::kFilters
                               ? 5 * std::sqrt(2.0 / (e.equivalent_degrees_of_freedom * m) * 35.0 / 18.0)
                               : 0.10;
      for (std::size_t first = 7; first + m < 250; first += m) {
        double measured = 0, expected = 0;
        for (std::size_t k = first; k < first + m; ++k) measured += e.density[k], expected += target[k];
        EXPECT_NEAR(measured / expected, 1.0, bound) << turbulence::kTurbulenceMethodNames[static_cast<int>(method)] << " component "
                                                     << i << " band from " << e.frequency_hz[first] << " Hz";
      }
    }
  }
}

TEST(PointWakeHistory, FiltersNeedAFittedDatabaseAndRefuseZones) {
  testing::TemporaryDirectory dir;
  const std::string path = testing::WriteTestDatabase(dir.Sub("db"));
  const airwake::ShipDatabase db = airwake::LoadShipDatabase(path);
  const airwake::AirwakeModel model(db);
  PointWakeRequest r;
  r.condition = {units::KnotsToMps(50), 0.0, 0.0};
  r.duration_s = 1;
  r.method = turbulence::TurbulenceMethod::kFilters;
  try {
    ComputePointWakeHistory(model, r);
    FAIL() << "filters ran on a database without fits";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("v50_b0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("db fit"), std::string::npos) << e.what();
  }
  const airwake::ShipDatabase fitted = testing::LoadFilteredTestDatabase(dir.Sub("fitted"));
  const airwake::AirwakeModel fitted_model(fitted);
  r.psd_mode = PsdMode::kZones;
  EXPECT_THROW(ComputePointWakeHistory(fitted_model, r), InputError);
}

}  // namespace
}  // namespace deckwake::wake
