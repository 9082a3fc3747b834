#pragma once
// How a database's files name grid nodes (data-axes coordinates, docs/ship_database_format.md sec. 2.2
// and 4.1) and which node of the S grid each one is: shared by the table loaders and the fit tables.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/airwake/rectilinear_grid.h"
#include "engine/frames/data_axes.h"

namespace deckwake::io {
struct CsvTable;
}

namespace deckwake::airwake {

inline constexpr double kNodeTolerance_m = 1e-6;  ///< file node coordinates must match grid nodes this closely

/// Index of `value` on a strictly increasing axis within kNodeTolerance_m; -1 if absent.
long FindNode(const std::vector<double>& axis, double value);

/// S node indices (x, y, z) of the node `data_index` of a grid in data axes with `data_sizes` nodes per
/// axis: each data axis is an S axis, counted from its far end where the two point opposite ways.
std::array<std::size_t, 3> SIndexOfDataNode(const frames::DataAxes& axes, const std::array<std::size_t, 3>& data_index,
                                            const std::array<std::size_t, 3>& data_sizes);

/// The grid as given in data axes and its mapping to the S grid.
struct GridMapping {
  std::array<std::vector<double>, 3> data_axes;  ///< [m] as in ship.json
  RectilinearGrid grid_S;
  const frames::DataAxes* axes = nullptr;

  /// S node index of the data-axes node (i0, i1, i2).
  std::size_t SNode(const std::array<long, 3>& data_index) const;
  /// Data-axes node of a CSV row's first three cells. @throws InputError naming the cell.
  std::array<long, 3> Locate(const io::CsvTable& t, std::size_t row) const;
  /// Data-axes node of coordinates given elsewhere (`where` names them). @throws InputError.
  std::array<long, 3> Locate(const std::array<double, 3>& coordinates, const std::string& where) const;
};

/// "(x, y, z)" of an S node in the files' data axes, for messages.
std::string DescribeNode(const RectilinearGrid& grid, const frames::DataAxes& axes, std::size_t node);

}  // namespace deckwake::airwake
