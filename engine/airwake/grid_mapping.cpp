#include "engine/airwake/grid_mapping.h"

#include <algorithm>
#include <cmath>

#include "engine/core/format.h"
#include "engine/core/input_error.h"
#include "engine/io/csv_table.h"

namespace deckwake::airwake {

long FindNode(const std::vector<double>& axis, double value) {
  const auto it = std::lower_bound(axis.begin(), axis.end(), value - kNodeTolerance_m);
  if (it != axis.end() && std::abs(*it - value) <= kNodeTolerance_m) return it - axis.begin();
  return -1;
}

std::array<std::size_t, 3> SIndexOfDataNode(const frames::DataAxes& axes, const std::array<std::size_t, 3>& data_index,
                                            const std::array<std::size_t, 3>& data_sizes) {
  std::array<std::size_t, 3> s{};
  for (int i = 0; i < 3; ++i)
    s[axes.SAxisOf(i)] = axes.SignOf(i) > 0 ? data_index[i] : data_sizes[i] - 1 - data_index[i];
  return s;
}

std::size_t GridMapping::SNode(const std::array<long, 3>& data_index) const {
  std::array<std::size_t, 3> index{}, sizes{};
  for (int i = 0; i < 3; ++i) {
    index[i] = static_cast<std::size_t>(data_index[i]);
    sizes[i] = data_axes[i].size();
  }
  const std::array<std::size_t, 3> s = SIndexOfDataNode(*axes, index, sizes);
  return grid_S.NodeIndex(s[0], s[1], s[2]);
}

std::array<long, 3> GridMapping::Locate(const io::CsvTable& t, std::size_t row) const {
  std::array<long, 3> idx{};
  for (int i = 0; i < 3; ++i) {
    idx[i] = FindNode(data_axes[i], t.At(row, i));
    if (idx[i] < 0)
      throw InputError(t.Where(row, i), FormatNumber(t.At(row, i)),
                       "is not a node of grid axis " + std::string(1, char('x' + i)) + "_m in ship.json");
  }
  return idx;
}

std::array<long, 3> GridMapping::Locate(const std::array<double, 3>& coordinates, const std::string& where) const {
  std::array<long, 3> idx{};
  for (int i = 0; i < 3; ++i) {
    idx[i] = FindNode(data_axes[i], coordinates[i]);
    if (idx[i] < 0)
      throw InputError(where + " " + std::string(1, char('x' + i)) + "_m", FormatNumber(coordinates[i]),
                       "is not a node of grid axis " + std::string(1, char('x' + i)) + "_m in ship.json");
  }
  return idx;
}

std::string DescribeNode(const RectilinearGrid& grid, const frames::DataAxes& axes, std::size_t node) {
  const Vec3d p = axes.PositionFromS(grid.NodePosition(node));
  return FormatPoint(p.x, p.y, p.z);
}

}  // namespace deckwake::airwake
