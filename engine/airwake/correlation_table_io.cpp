#include "engine/airwake/correlation_table_io.h"

#include <cmath>
#include <filesystem>

#include "engine/airwake/grid_mapping.h"
#include "engine/core/format.h"
#include "engine/core/input_error.h"
#include "engine/io/atomic_file.h"
#include "engine/io/csv_table.h"

namespace deckwake::airwake {
namespace {
constexpr const char* kComponents[3] = {"u", "v", "w"};
const std::vector<std::string> kColumns{"x_S_m", "y_S_m", "z_S_m", "axis_S", "separation_m", "rho_u", "rho_v", "rho_w"};
}  // namespace

CorrelationTable LoadCorrelationTable(const io::JsonObject& block, const std::string& directory, const RectilinearGrid& grid) {
  block.RejectUnknownKeys({"coefficients_csv", "length_m"});
  CorrelationTable t;
  t.csv = block.String("coefficients_csv");
  const io::JsonObject lengths = block.Object("length_m");
  lengths.RejectUnknownKeys({"u", "v", "w"});
  for (int c = 0; c < 3; ++c) {
    const std::vector<double> l = lengths.NumberArray(kComponents[c]);
    if (l.size() != 3) throw InputError(lengths.FieldWhere(kComponents[c]), std::to_string(l.size()) + " numbers", "needs 3 (x, y, z in S)");
    for (int a = 0; a < 3; ++a) {
      if (!(l[a] > 0) || !std::isfinite(l[a]))
        throw InputError(lengths.FieldWhere(kComponents[c]) + "/" + std::to_string(a), FormatNumber(l[a]), "must be a finite length > 0");
      t.model.length_m[c][a] = l[a];
    }
  }
  const io::CsvTable csv = io::ReadCsvTable((std::filesystem::path(directory) / t.csv).string(), kColumns);
  for (std::size_t r = 0; r < csv.row_count(); ++r) {
    std::array<long, 3> index{};
    for (int a = 0; a < 3; ++a) {
      index[a] = FindNode(grid.axis(a), csv.At(r, static_cast<std::size_t>(a)));
      if (index[a] < 0) throw InputError(csv.Where(r, static_cast<std::size_t>(a)), FormatNumber(csv.At(r, a)), "is not a node of the grid (S axes)");
    }
    CorrelationPair p;
    p.node = grid.NodeIndex(index[0], index[1], index[2]);
    const double axis = csv.At(r, 3);
    if (!(axis == 0 || axis == 1 || axis == 2)) throw InputError(csv.Where(r, 3), FormatNumber(axis), "must be 0, 1 or 2 (x, y, z in S)");
    p.axis = static_cast<int>(axis);
    if (index[p.axis] + 1 >= static_cast<long>(grid.size(p.axis)))
      throw InputError(csv.Where(r, 3), FormatNumber(axis), "the node has no neighbour on the + side of this axis");
    p.separation_m = csv.At(r, 4);
    if (!(p.separation_m > 0) || !std::isfinite(p.separation_m))
      throw InputError(csv.Where(r, 4), FormatNumber(p.separation_m), "must be a finite distance > 0");
    for (int c = 0; c < 3; ++c) {
      p.rho[c] = csv.At(r, 5 + static_cast<std::size_t>(c));
      if (!(std::abs(p.rho[c]) <= 1)) throw InputError(csv.Where(r, 5 + static_cast<std::size_t>(c)), FormatNumber(p.rho[c]), "a correlation coefficient lies in [-1, 1]");
    }
    t.pairs.push_back(p);
  }
  return t;
}

nlohmann::ordered_json CorrelationJson(const CorrelationTable& t) {
  nlohmann::ordered_json lengths;
  for (int c = 0; c < 3; ++c) lengths[kComponents[c]] = {t.model.length_m[c][0], t.model.length_m[c][1], t.model.length_m[c][2]};
  return {{"coefficients_csv", t.csv}, {"length_m", lengths}};
}

std::string CorrelationCsv(const RectilinearGrid& grid, const CorrelationTable& t) {
  std::string out = "# Correlation coefficients of the simultaneous fluctuations at each node and its + neighbour (S axes)\n";
  for (std::size_t i = 0; i < kColumns.size(); ++i) out += (i ? "," : "") + kColumns[i];
  out += '\n';
  for (const CorrelationPair& p : t.pairs) {
    const Vec3d x = grid.NodePosition(p.node);
    for (int a = 0; a < 3; ++a) io::AppendNumber(out, "%.10g", x[a]), out += ',';
    io::AppendNumber(out, "%.0f", p.axis);
    out += ',';
    io::AppendNumber(out, "%.10g", p.separation_m);
    for (int c = 0; c < 3; ++c) out += ',', io::AppendNumber(out, "%.6f", p.rho[c]);
    out += '\n';
  }
  return out;
}

}  // namespace deckwake::airwake
