// The identification round trip: the filtered test database's wake synthesised at every node
// (studies/wake/grid_wake_history.h, spectral filters: Gaussian records of known spectrum), imported
// (studies/fit/database_import.h) and fitted, gives back the original means, spectra and models.
//
// Correlation between the nodes' independent records: 0 within 5 of Bartlett's standard deviation
// sqrt(sum_l r(l)^2 / N), r the exact normalised autocorrelation.
//
// Bounds. PSD: the expected Welch estimate is computed exactly from the sampled process's
// autocovariance R(l) = C Phi^l P C^T (the window's leakage, the segment's mean removal and aliasing
// included: E|X_k|^2 = sum_m,n v_m conj(v_n) R(m - n) with v the windowed, mean-removed DFT kernel);
// a band mean of M = 8 bins then has relative standard deviation sqrt(2 / (nu M) x 35/18)
// (tests/fits/welch_test.cpp), and each band is within 5 of those. Mean: the sample mean of a record
// of length T has variance S1(0) / (2 T) (S1 one-sided); within 5 standard deviations.
#include "studies/fit/database_import.h"

#include <gtest/gtest.h>

#include <cmath>

#include <complex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "engine/airwake/database_io.h"
#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "studies/wake/grid_wake_history.h"
#include "tests/support/temporary_directory.h"
#include "tests/support/test_database.h"

namespace deckwake::fit {
namespace {

constexpr double kRate_Hz = 16;
constexpr std::size_t kSamples = 1 << 14;

// The autocovariance of the filter's output sampled every dt (engine/turbulence/spectral_filter.h).
std::vector<double> Autocovariance(const turbulence::ContinuousFilter& filter, double dt, int lags) {
  return turbulence::Autocovariance(turbulence::Discretise(filter, dt), lags);
}

// The expected one-sided Welch density (Hann, segment L, constant detrend) of the filter's output
// sampled every dt, at bins 1 .. L/2 - 1.
std::vector<double> ExpectedWelch(const turbulence::ContinuousFilter& filter, double dt, int L) {
  const std::vector<double> r = Autocovariance(filter, dt, L);
  const double pi = std::numbers::pi;
  std::vector<double> w(L);
  double s2 = 0;
  for (int m = 0; m < L; ++m) w[m] = 0.5 - 0.5 * std::cos(2 * pi * m / L), s2 += w[m] * w[m];
  std::vector<double> out;
  for (int k = 1; k < L / 2; ++k) {
    std::vector<std::complex<double>> kernel(L);
    std::complex<double> mean = 0;
    for (int m = 0; m < L; ++m) mean += w[m] * std::polar(1.0, -2 * pi * k * m / L);
    mean /= static_cast<double>(L);
    for (int m = 0; m < L; ++m) kernel[m] = w[m] * std::polar(1.0, -2 * pi * k * m / L) - mean;
    double e = 0;
    for (int a = 0; a < L; ++a)
      for (int b = 0; b < L; ++b) e += (kernel[a] * std::conj(kernel[b])).real() * r[std::abs(a - b)];
    out.push_back(2 * e * dt / s2);
  }
  return out;
}

struct RoundTrip {
  std::string directory;
  airwake::ShipDatabase original;
  ProbeRecords records;
  ImportedDatabase imported;
};

RoundTrip RunRoundTrip(const testing::TemporaryDirectory& dir) {
  RoundTrip rt;
  rt.directory = dir.path().string();
  rt.original = testing::LoadFilteredTestDatabase(dir.Sub("db"));
  const airwake::AirwakeModel model(rt.original);
  wake::PointWakeRequest request;
  request.condition = {units::KnotsToMps(50), 0.0, 0.0};
  request.rate_hz = kRate_Hz;
  request.duration_s = (kSamples - 1) / kRate_Hz;
  request.method = turbulence::TurbulenceMethod::kFilters;
  rt.records = wake::ComputeGridWakeRecords(model, request, {});
  // The round trip on one cell's eight nodes (x -12..-6, y 0..6, z -8..-2): enough, and quick to fit.
  wake::GridRegion cell;
  cell.lo = {-12, 0, -8};
  cell.hi = {-6, 6, -2};
  const ProbeRecords cell_records = wake::ComputeGridWakeRecords(model, request, cell);
  ImportOptions o;
  o.free_stream_mps = units::KnotsToMps(50);
  o.wind_kt = 50;
  o.beta_deg = 0;
  o.ship = dir.Sub("db");
  o.name = "imported";
  o.segment = 256;  // 1/16 Hz: the original tables' spacing
  rt.imported = ImportProbeRecords(cell_records, o);
  return rt;
}

// One round trip (export, import, fit) serves every test.
class DatabaseImport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TemporaryDirectory;
    rt_ = new RoundTrip(RunRoundTrip(*dir_));
  }
  static void TearDownTestSuite() {
    delete rt_;
    delete dir_;
  }
  static testing::TemporaryDirectory* dir_;
  static RoundTrip* rt_;
};
testing::TemporaryDirectory* DatabaseImport::dir_ = nullptr;
RoundTrip* DatabaseImport::rt_ = nullptr;

TEST_F(DatabaseImport, RoundTripGivesBackTheMeansAndSpectra) {
  const RoundTrip& rt = *rt_;
  const airwake::Configuration& original = rt.original.configurations[0];  // v50_b0, what beta 0 at 50 kt answers
  const airwake::Configuration& imported = rt.imported.db.configurations.back();
  ASSERT_EQ(imported.psd.frequency_count(), 127u);  // bins 1..127 of 256 at 16 Hz
  EXPECT_DOUBLE_EQ(imported.psd.frequency_hz.front(), 1.0 / 16.0);
  const double nu = rt.imported.degrees_of_freedom;
  const std::size_t m = 8;
  const double sigma = std::sqrt(2.0 / (nu * m) * 35.0 / 18.0);
  const airwake::FilterTable& filters = *original.filters;
  const double v = units::KnotsToMps(50), T = (kSamples - 1) / kRate_Hz;
  std::vector<std::vector<double>> expected;
  for (const turbulence::ContinuousFilter& f : filters.filters) expected.push_back(ExpectedWelch(f, 1.0 / kRate_Hz, 256));
  ASSERT_EQ(rt.imported.db.grid.node_count(), 8u);
  for (std::size_t q = 0; q < 8; ++q) {
    const Vec3d p = rt.imported.db.grid.NodePosition(q);
    std::size_t n = 0;  // the original node at the same place
    while (rt.original.grid.NodePosition(n) != p) ++n;
    for (int i = 0; i < 3; ++i) {
      const airwake::NodeFilter& nf = filters.At(n, i);
      const std::vector<double>& expected_unit = expected[nf.filter];
      for (std::size_t first = 0; first + m <= 120; first += m) {
        double measured = 0, expected_band = 0;
        for (std::size_t k = first; k < first + m; ++k) {
          measured += imported.psd.Row(q, i)[k];
          expected_band += nf.gain * nf.gain * expected_unit[k];
        }
        EXPECT_NEAR(measured / expected_band, 1.0, 5 * sigma) << "node " << n << " component " << i << " band from "
                                                              << imported.psd.frequency_hz[first] << " Hz";
      }
      // The mean ratio: the original table's, within the sample mean's scatter.
      const double s0 = v * v * nf.gain * nf.gain * filters.filters[nf.filter].Psd(0.0);  // one-sided, at 0 Hz
      EXPECT_NEAR(imported.mean_ratio_S[q][i], original.mean_ratio_S[n][i], 5 * std::sqrt(s0 / (2 * T)) / v) << "node " << n;
    }
  }
  // Spatial correlation: the nodes' records are independent draws (trial id = node), so every
  // neighbour pair's coefficient is 0 within 5 Bartlett standard deviations (rho = 0: sqrt(sum r^2 / N)).
  ASSERT_TRUE(imported.correlation.has_value());
  EXPECT_EQ(imported.correlation->pairs.size(), 12u);  // 4 pairs along each axis of a 2 x 2 x 2 grid
  for (const airwake::CorrelationPair& pair : imported.correlation->pairs)
    for (int i = 0; i < 3; ++i) {
      // Bartlett's sum over lags of the normalised autocorrelation squared, from the exact autocovariance.
      const std::vector<double> r = Autocovariance(filters.filters[filters.At(0, i).filter], 1.0 / kRate_Hz, 4096);
      double sum_r2 = 0;
      for (std::size_t l = 0; l < r.size(); ++l) sum_r2 += (l == 0 ? 1.0 : 2.0) * (r[l] / r[0]) * (r[l] / r[0]);
      EXPECT_NEAR(pair.rho[i], 0.0, 5 * std::sqrt(sum_r2 / kSamples)) << "pair at node " << pair.node << " axis " << pair.axis;
    }
  // The fits of the imported tables pass (a perfect model fails 0.1 % at the floor) and every node has a filter.
  const nlohmann::json& summary = rt.imported.fits.back()->summary;
  EXPECT_GE(summary["passed"].get<std::size_t>(), 23u) << summary.dump();
}

TEST_F(DatabaseImport, TheImportedDatabaseLoadsAndFromAddsAConfigurationToACopy) {
  const RoundTrip& rt = *rt_;
  const testing::TemporaryDirectory& dir = *dir_;
  airwake::WriteDatabaseCopy(rt.imported.db, rt.imported.copy_from, rt.imported.first_new_configuration, rt.imported.fits, dir.Sub("new"));
  const airwake::ShipDatabase loaded = airwake::LoadShipDatabase(dir.Sub("new"));
  ASSERT_EQ(loaded.configurations.size(), 1u);
  EXPECT_TRUE(loaded.configurations[0].filters.has_value());
  EXPECT_EQ(loaded.grid.node_count(), 8u);
  ASSERT_TRUE(loaded.configurations[0].correlation.has_value());  // written and read back
  EXPECT_EQ(loaded.configurations[0].correlation->pairs.size(), 12u);
  EXPECT_EQ(loaded.configurations[0].correlation->model.length_m, rt.imported.db.configurations.back().correlation->model.length_m);
  EXPECT_EQ(loaded.data_axes.Spec(), rt.original.data_axes.Spec());  // the --ship database's frames
  // --from: the original database plus the imported configuration, the original untouched.
  ImportOptions o;
  o.free_stream_mps = units::KnotsToMps(50);
  o.wind_kt = 40;  // another speed: not a duplicate of v50_b0
  o.from = dir.Sub("db");
  o.segment = 32;  // a coarse table: quick to fit, enough to check the copy
  const std::string before = testing::ReadFile(dir.Sub("db/ship.json"));
  const ImportedDatabase added = ImportProbeRecords(rt.records, o);
  EXPECT_EQ(added.first_new_configuration, rt.original.configurations.size());
  airwake::WriteDatabaseCopy(added.db, added.copy_from, added.first_new_configuration, added.fits, dir.Sub("copy"));
  const airwake::ShipDatabase copy = airwake::LoadShipDatabase(dir.Sub("copy"));
  ASSERT_EQ(copy.configurations.size(), rt.original.configurations.size() + 1);
  EXPECT_EQ(copy.configurations.back().name, "v40_b0");
  EXPECT_EQ(testing::ReadFile(dir.Sub("db/ship.json")), before);
  EXPECT_EQ(testing::ReadFile(dir.Sub("copy/psd_v50_b0.csv")), testing::ReadFile(dir.Sub("db/psd_v50_b0.csv")));
  // What was in ship.json reads as it did, fields in their order: the copy adds a configuration.
  const auto source_json = nlohmann::ordered_json::parse(before);
  const auto copy_json = nlohmann::ordered_json::parse(testing::ReadFile(dir.Sub("copy/ship.json")));
  std::vector<std::string> source_keys, copy_keys;
  for (const auto& [key, value] : source_json.items()) source_keys.push_back(key);
  for (const auto& [key, value] : copy_json.items()) copy_keys.push_back(key);
  EXPECT_EQ(copy_keys, source_keys);
  for (const std::string& key : source_keys) {
    if (key == "configurations" || key == "format_version") continue;
    EXPECT_EQ(copy_json[key].dump(), source_json[key].dump()) << key;
  }
  for (std::size_t c = 0; c < source_json["configurations"].size(); ++c)
    EXPECT_EQ(copy_json["configurations"][c].dump(), source_json["configurations"][c].dump()) << "configuration " << c;
  // The same name again is refused, and so is a name that is a path.
  o.name = "v50_b0";
  EXPECT_THROW(ImportProbeRecords(rt.records, o), InputError);
  o.name = "x/../../db/ship";
  EXPECT_THROW(ImportProbeRecords(rt.records, o), InputError);
}

TEST_F(DatabaseImport, AnIncompleteOrForeignGridIsRefusedNamingTheNodes) {
  const RoundTrip& rt = *rt_;
  const testing::TemporaryDirectory& dir = *dir_;
  ImportOptions o;
  o.free_stream_mps = 20;
  o.wind_kt = 40;
  o.ship = dir.Sub("db");
  ProbeRecords holed = rt.records;
  holed.probe.pop_back();
  holed.position_S_m.pop_back();
  holed.velocity_mps.pop_back();
  try {
    ImportProbeRecords(holed, o);
    FAIL() << "a grid with a hole was imported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1 grid node(s) without a probe"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(8, 6, -2)"), std::string::npos) << e.what();
  }
  // With --from, the records' grid must be the database's: a model scale of 2 doubles every length.
  o.ship.clear();
  o.from = dir.Sub("db");
  o.model_scale = 2;
  try {
    ImportProbeRecords(rt.records, o);
    FAIL() << "a grid of twice the size joined the database";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must be the --from database's grid"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace deckwake::fit
