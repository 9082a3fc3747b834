#include "tests/support/test_database.h"

#include "engine/airwake/database_io.h"

#include <cmath>
#include <vector>

#include "fits/psd_model.h"
#include "fits/spectral_filter_realization.h"

namespace deckwake::testing {

Vec3d TestMeanRatio(int c, const Vec3d& p) {
  return {-1.0 + 0.01 * c + 0.002 * p.x, 0.01 * c + 0.003 * p.y, 0.004 * p.z + 0.02};
}

double TestPsd(int c, int i, const Vec3d& p) { return 1e-3 * (1 + c) * (i + 1) * (1.0 + 0.01 * p.x); }

airwake::ShipDatabase MakeTestDatabase() {
  airwake::ShipDatabase db;
  db.name = "test ship";
  db.description = "linear test tables";
  db.synthetic = true;
  db.geometry = {100.0, 14.0, 6.0, 10.0, 20.0, 8.0, 10.0, "deck centre"};
  db.data_axes = frames::DataAxes::FromSpec({"-x_S", "+y_S", "-z_S"}, {-10.0, 0.0, 0.0}, "test");
  db.model_scale = 50;
  db.frequency_scaling = "none";
  db.reference_height_m = 10.0;
  db.grid = airwake::RectilinearGrid({-12.0, -6.0, 0.0, 8.0}, {-6.0, 0.0, 6.0}, {-14.0, -8.0, -2.0});  // symmetric in y, as a mirror-symmetric ship's grid should be
  db.faces = {airwake::Face{false, 10.0}, airwake::Face{true, 0.0}, airwake::Face{false, 6.0},
              airwake::Face{false, 6.0},  airwake::Face{false, 8.0}, airwake::Face{true, 0.0}};
  std::vector<airwake::BoundaryLayerRow> rows;
  for (double h : {1.0, 10.0, 40.0}) {
    airwake::BoundaryLayerRow r;
    r.height_m = h;
    r.speed_ratio = h == 1.0 ? 0.8 : (h == 10.0 ? 1.0 : 1.2);
    r.intensity = {0.1, 0.08, 0.05};
    r.length_m = {30.0, 10.0, 5.0};
    rows.push_back(r);
  }
  db.boundary_layer = airwake::BoundaryLayerProfile(rows);
  struct Spec {
    const char* name;
    double v, beta, phi, reach;
  };
  const Spec specs[kTestConfigurationCount] = {{"v50_b0", 50, 0, 0, 15},
                                               {"v50_b15", 50, 15, 0, 15},
                                               {"v50_b180", 50, 180, 0, 30},
                                               {"v25_b0", 25, 0, 0, 15},
                                               {"v50_b15_p10", 50, 15, 10, 15}};
  for (int c = 0; c < kTestConfigurationCount; ++c) {
    airwake::Configuration config;
    config.name = specs[c].name;
    config.wind_kt = specs[c].v;
    config.beta_deg = specs[c].beta;
    config.phi_deg = specs[c].phi;
    config.sideslip_reach_deg = specs[c].reach;
    config.mean_csv = std::string("mean_") + config.name + ".csv";
    config.psd_csv = std::string("psd_") + config.name + ".csv";
    config.psd.frequency_hz = {0.1, 0.5, 1.0, 2.0};
    const std::size_t nf = config.psd.frequency_hz.size();
    config.psd.density.resize(db.grid.node_count() * 3 * nf);
    for (std::size_t n = 0; n < db.grid.node_count(); ++n) {
      const Vec3d p = db.grid.NodePosition(n);
      config.mean_ratio_S.push_back(TestMeanRatio(c, p));
      for (int i = 0; i < 3; ++i)
        for (std::size_t k = 0; k < nf; ++k) config.psd.density[(n * 3 + i) * nf + k] = TestPsd(c, i, p);
    }
    db.configurations.push_back(std::move(config));
  }
  return db;
}

std::string WriteTestDatabase(const std::string& directory) {
  airwake::WriteShipDatabase(MakeTestDatabase(), directory);
  return directory;
}

namespace {
const fits::PsdModelShape kShape{fits::PsdFamily::kRational, 3, false};
const std::vector<double> kPeak{std::log(0.03), std::log(0.5), std::log(0.3), std::log(0.2), std::log(2.5), 0.0};
}  // namespace

double FilteredTestLevel(int configuration, int component, const Vec3d& p_S) {
  return (1.0 + 0.3 * configuration) * (1.0 + 0.2 * component) * (1.0 + 0.02 * p_S.z) * (1.0 - 0.02 * p_S.x);
}

airwake::ShipDatabase LoadFilteredTestDatabase(const std::string& directory) {
  using namespace airwake;
  ShipDatabase db = MakeTestDatabase();
  for (std::size_t c = 0; c < db.configurations.size(); ++c) {
    PsdTable& t = db.configurations[c].psd;
    t.frequency_hz.clear();
    for (int k = 1; k < 64; ++k) t.frequency_hz.push_back(k / 16.0);
    t.density.assign(db.grid.node_count() * 3 * 63, 0.0);
    for (std::size_t n = 0; n < db.grid.node_count(); ++n)
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 63; ++k)
          t.density[(n * 3 + i) * 63 + k] = FilteredTestLevel(static_cast<int>(c), i, db.grid.NodePosition(n)) * fits::Psd(kShape, kPeak, t.frequency_hz[k]);
  }
  WriteShipDatabase(db, directory);
  ShipDatabase loaded = LoadShipDatabase(directory);
  for (std::size_t c = 0; c < loaded.configurations.size(); ++c) {
    FilterTable table;
    table.path = "in-memory fits";
    for (int i = 0; i < 3; ++i) {
      table.filters.push_back(fits::RealiseRationalFilter(kShape, kPeak));
      table.variance.push_back(turbulence::StationaryVariance(table.filters.back()));
    }
    table.node.resize(loaded.grid.node_count() * 3);
    for (std::size_t n = 0; n < loaded.grid.node_count(); ++n)
      for (int i = 0; i < 3; ++i)
        table.node[n * 3 + i] = {static_cast<std::uint32_t>(i), std::sqrt(FilteredTestLevel(static_cast<int>(c), i, loaded.grid.NodePosition(n))), true, ""};
    loaded.configurations[c].filters = std::move(table);
  }
  return loaded;
}

}  // namespace deckwake::testing
