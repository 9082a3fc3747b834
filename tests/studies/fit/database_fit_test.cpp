// `db fit` on a small database whose tables are simulated estimates of two known spectral shapes:
// every node gets a filter, alike nodes share one, each filter (times its node's gain) has the node's
// fitted spectrum, and the file round-trips through the loader.
#include "studies/fit/database_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/airwake/database_io.h"
#include "fits/psd_model.h"
#include "tests/support/temporary_directory.h"
#include "tests/support/test_database.h"

namespace deckwake::fit {
namespace {

constexpr double kDof = 28;
const fits::PsdModelShape kShape{fits::PsdFamily::kRational, 3, false};

// Two shapes: a shedding peak at 0.5 Hz aft of x_S = 0, at 1.2 Hz forward of it; levels vary by node.
std::vector<double> Truth(const Vec3d& p_S, int component) {
  const double peak_hz = p_S.x < 0 ? 0.5 : 1.2;
  const double level = 0.01 * (1 + 0.02 * p_S.z) * (1 + 0.3 * component);
  return {std::log(level), std::log(peak_hz), std::log(0.3), std::log(0.2), std::log(2.5), 0.0};
}

airwake::ShipDatabase TwoShapeDatabase() {
  airwake::ShipDatabase db = testing::MakeTestDatabase();
  db.configurations.resize(2);  // v50_b0 (symmetrised at load) and v50_b15: enough, and quick
  std::mt19937_64 engine(3);
  auto normal = [&] {
    const double u1 = (static_cast<double>(engine() >> 11) + 1.0) * 0x1.0p-53, u2 = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * 3.141592653589793 * u2);
  };
  for (airwake::Configuration& c : db.configurations) {
    c.psd.frequency_hz.clear();
    for (int k = 1; k < 64; ++k) c.psd.frequency_hz.push_back(k / 16.0);
    const std::size_t nf = c.psd.frequency_hz.size();
    c.psd.density.assign(db.grid.node_count() * 3 * nf, 0.0);
    for (std::size_t n = 0; n < db.grid.node_count(); ++n)
      for (int i = 0; i < 3; ++i)
        for (std::size_t k = 0; k < nf; ++k) {
          double chi2 = 0;
          for (int d = 0; d < kDof; ++d) {
            const double z = normal();
            chi2 += z * z;
          }
          c.psd.density[(n * 3 + i) * nf + k] = fits::Psd(kShape, Truth(db.grid.NodePosition(n), i), c.psd.frequency_hz[k]) * chi2 / kDof;
        }
  }
  return db;
}

TEST(DatabaseFit, AlikeNodesShareAFilterThatCarriesTheirSpectrum) {
  testing::TemporaryDirectory dir;
  // Written and loaded, so the fits see the tables exactly as every run does (symmetrised at beta 0, 180).
  airwake::WriteShipDatabase(TwoShapeDatabase(), dir.Sub("db"));
  const airwake::ShipDatabase db = airwake::LoadShipDatabase(dir.Sub("db"));
  const std::vector<airwake::FittedConfiguration> fitted = FitDatabase(db, {kDof, 1.0});
  ASSERT_EQ(fitted.size(), db.configurations.size());
  for (std::size_t c = 0; c < fitted.size(); ++c) {
    const airwake::FilterTable& t = fitted[c].table;
    ASSERT_EQ(t.node.size(), db.grid.node_count() * 3);
    // Two true shapes per component: at least 2 and (allowing for noise) at most 4 filters each.
    EXPECT_GE(t.filters.size(), 6u) << db.configurations[c].name;
    EXPECT_LE(t.filters.size(), 12u) << db.configurations[c].name;
    std::size_t passed = 0;
    for (std::size_t k = 0; k < t.node.size(); ++k) {
      const airwake::NodeFilter& nf = t.node[k];
      passed += nf.passed ? 1 : 0;
      // The shared filter times the node's gain against the node's own fit: within the grouping
      // tolerance (1 dB rms) over the table.
      const nlohmann::json& own = fitted[c].node_fit[k];
      const std::vector<double> p = own["log_parameters"];
      const std::string model = own["model"];
      const fits::PsdModelShape shape{fits::PsdFamily::kRational, std::stoi(model.substr(model.find('(') + 1)), false};
      double sum = 0;
      for (double f : db.configurations[c].psd.frequency_hz) {
        const double e = 10 * std::log10(nf.gain * nf.gain * t.filters[nf.filter].Psd(f) / fits::Psd(shape, p, f));
        sum += e * e;
      }
      EXPECT_LE(std::sqrt(sum / 63.0), 1.0 + 1e-9) << "node component " << k;
    }
    // A perfect model fails about 0.1 % of nodes at the 3-sigma floor.
    EXPECT_GE(passed, t.node.size() - 2);
  }
  // The fitted database loads, and its tables are the ones it was fitted from.
  airwake::WriteFittedDatabase(db, fitted, dir.Sub("fitted"));
  const airwake::ShipDatabase loaded = airwake::LoadShipDatabase(dir.Sub("fitted"));
  for (std::size_t c = 0; c < loaded.configurations.size(); ++c) {
    ASSERT_TRUE(loaded.configurations[c].filters.has_value());
    const airwake::FilterTable& a = *loaded.configurations[c].filters;
    const airwake::FilterTable& b = fitted[c].table;
    ASSERT_EQ(a.filters.size(), b.filters.size());
    for (std::size_t k = 0; k < a.node.size(); ++k) {
      EXPECT_EQ(a.node[k].filter, b.node[k].filter);
      EXPECT_EQ(a.node[k].gain, b.node[k].gain);  // JSON numbers round-trip exactly
      EXPECT_EQ(a.node[k].passed, b.node[k].passed);
    }
    EXPECT_EQ(testing::ReadFile(dir.Sub("fitted/" + db.configurations[c].psd_csv)), testing::ReadFile(dir.Sub("db/" + db.configurations[c].psd_csv)));
  }
}

TEST(DatabaseFit, ZeroToleranceGivesEveryNodeItsOwnFilter) {
  testing::TemporaryDirectory dir;
  airwake::WriteShipDatabase(TwoShapeDatabase(), dir.Sub("db"));
  airwake::ShipDatabase db = airwake::LoadShipDatabase(dir.Sub("db"));
  db.configurations.resize(1);
  const std::vector<airwake::FittedConfiguration> fitted = FitDatabase(db, {kDof, 0.0});
  EXPECT_EQ(fitted[0].table.filters.size(), db.grid.node_count() * 3);
  for (const airwake::NodeFilter& nf : fitted[0].table.node) EXPECT_EQ(nf.gain, 1.0);
}

}  // namespace
}  // namespace deckwake::fit
