#include "studies/fit/database_fit.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/airwake/grid_mapping.h"
#include "engine/core/fork_join_edges.h"
#include "engine/core/interpolation.h"
#include "fits/psd_fit.h"
#include "fits/spectral_filter_realization.h"

namespace deckwake::fit {
namespace {

constexpr const char* kComponentNames[3] = {"u", "v", "w"};

// Fitted model on the table's frequencies, and its trapezoid variance there.
struct Shape {
  std::vector<double> log_psd;
  double variance = 0;
};

Shape ShapeOf(const fits::PsdFit& fit, const std::vector<double>& frequency_hz) {
  Shape s;
  std::vector<double> psd;
  for (double f : frequency_hz) {
    s.log_psd.push_back(fits::LogPsd(fit.shape, fit.parameters.data(), f));
    psd.push_back(std::exp(s.log_psd.back()));
  }
  s.variance = TrapezoidIntegral(frequency_hz, psd);
  return s;
}

double RmsShapeDifferenceDb(const Shape& a, const Shape& b) {
  const double offset = std::log(a.variance / b.variance);
  double sum = 0;
  for (std::size_t k = 0; k < a.log_psd.size(); ++k) {
    const double d = 10.0 / std::log(10.0) * (a.log_psd[k] - b.log_psd[k] - offset);
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(a.log_psd.size()));
}

nlohmann::json NodeFitJson(const fits::PsdFit& f) {
  nlohmann::json j = {{"model", fits::PsdModelName(f.shape)},
                      {"log_parameters", f.parameters},
                      {"within_2db_fraction", f.within_2db_fraction},
                      {"variance_ratio", f.variance_ratio},
                      {"rms_db", f.rms_db},
                      {"termination", f.termination}};
  return j;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

std::vector<airwake::FittedConfiguration> FitDatabase(const airwake::ShipDatabase& db, const DatabaseFitOptions& options) {
  const std::size_t nodes = db.grid.node_count();
  std::vector<airwake::FittedConfiguration> out;
  for (const airwake::Configuration& config : db.configurations) {
    // The table's positive frequencies (a 0 Hz row carries no shape in log space).
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < config.psd.frequency_count(); ++k)
      if (config.psd.frequency_hz[k] > 0) rows.push_back(k);
    fits::MeasuredPsd base;
    base.degrees_of_freedom = options.degrees_of_freedom;
    for (std::size_t k : rows) base.frequency_hz.push_back(config.psd.frequency_hz[k]);

    // Every node's table, checked before any fit (a bad one is named before the long part starts).
    std::vector<fits::MeasuredPsd> measured(nodes * 3, base);
    for (std::size_t n = 0; n < nodes; ++n)
      for (int i = 0; i < 3; ++i) {
        fits::MeasuredPsd& psd = measured[n * 3 + static_cast<std::size_t>(i)];
        for (std::size_t k : rows) psd.density.push_back(config.psd.Row(n, i)[k]);
        fits::ValidateMeasuredPsd(psd, config.psd_csv + ": node " + airwake::DescribeNode(db.grid, db.data_axes, n) + " " +
                                           kComponentNames[i] + " (S axes)");
      }
    std::vector<fits::PsdFit> fitted(nodes * 3);
    const ForkJoinEdges edges;
    const auto fit_one = [&](std::size_t k) { fitted[k] = fits::FitPsd(measured[k], fits::PsdModelChoice::kRational, false); };
    tbb::parallel_for(std::size_t{0}, nodes * 3, edges.Task(fit_one));
    edges.Joined();

    airwake::FittedConfiguration fc;
    fc.table.degrees_of_freedom = options.degrees_of_freedom;
    fc.table.group_tolerance_db = options.group_tolerance_db;
    fc.table.node.resize(nodes * 3);
    fc.node_fit.resize(nodes * 3);
    std::vector<Shape> representative;  // of each filter
    std::vector<int> filter_component;
    std::size_t passed = 0;
    std::vector<double> within, ratio;
    std::map<int, std::size_t> orders;
    nlohmann::json failed = nlohmann::json::array();
    for (int i = 0; i < 3; ++i)
      for (std::size_t n = 0; n < nodes; ++n) {
        const std::size_t k = n * 3 + static_cast<std::size_t>(i);
        const fits::PsdFit& f = fitted[k];
        const Shape shape = ShapeOf(f, base.frequency_hz);
        airwake::NodeFilter& nf = fc.table.node[k];
        nf.passed = f.passed;
        nf.failure = f.failure;
        std::size_t group = representative.size();
        if (f.passed && options.group_tolerance_db > 0)
          for (std::size_t g = 0; g < representative.size(); ++g)
            if (filter_component[g] == i && RmsShapeDifferenceDb(shape, representative[g]) <= options.group_tolerance_db) {
              group = g;
              break;
            }
        if (group == representative.size()) {
          representative.push_back(shape);
          filter_component.push_back(f.passed ? i : -1);  // a failed node's filter is its own
          fc.table.filters.push_back(fits::RealiseRationalFilter(f.shape, f.parameters));
          fc.table.variance.push_back(turbulence::StationaryVariance(fc.table.filters.back()));
        }
        nf.filter = static_cast<std::uint32_t>(group);
        nf.gain = std::sqrt(shape.variance / representative[group].variance);
        fc.node_fit[k] = NodeFitJson(f);
        passed += f.passed ? 1 : 0;
        within.push_back(f.within_2db_fraction);
        ratio.push_back(f.variance_ratio);
        ++orders[f.shape.order];
        if (!f.passed) {
          const Vec3d p = db.data_axes.PositionFromS(db.grid.NodePosition(n));
          failed.push_back({{"x_m", p.x}, {"y_m", p.y}, {"z_m", p.z}, {"component_S", kComponentNames[i]}, {"failure", f.failure}});
        }
      }
    nlohmann::json order_counts = nlohmann::json::object();
    for (const auto& [order, count] : orders) order_counts[std::to_string(order)] = count;
    fc.summary = {{"fits", nodes * 3},
                  {"passed", passed},
                  {"failed", nodes * 3 - passed},
                  {"filters", fc.table.filters.size()},
                  {"within_2db_fraction_median", Median(within)},
                  {"within_2db_fraction_min", *std::min_element(within.begin(), within.end())},
                  {"within_2db_floor", fits::Within2dbFloor(options.degrees_of_freedom, base.frequency_hz.size())},
                  {"variance_ratio_min", *std::min_element(ratio.begin(), ratio.end())},
                  {"variance_ratio_max", *std::max_element(ratio.begin(), ratio.end())},
                  {"orders", order_counts},
                  {"failed_nodes", failed}};
    out.push_back(std::move(fc));
  }
  return out;
}

}  // namespace deckwake::fit
