#include "engine/airwake/spectrum_refresh.h"

#include <algorithm>
#include <cmath>

#include "engine/core/interpolation.h"

namespace deckwake::airwake {

SpectrumRefresh::CellOf SpectrumRefresh::Locate(const RectilinearGrid& grid, const Vec3d& p_S) {
  CellOf c;
  for (int j = 0; j < 3; ++j) {
    const std::vector<double>& axis = grid.axis(j);
    const AxisPosition at = LocateOnAxis(axis, std::clamp(p_S[j], axis.front(), axis.back()));
    c.index[j] = at.cell;
    c.size_m[j] = axis[at.cell + 1] - axis[at.cell];
  }
  return c;
}

SpectrumRefresh::CellOf SpectrumRefresh::Of(const RectilinearGrid& grid, const std::array<std::size_t, 3>& cell) {
  CellOf c;
  c.index = cell;
  for (int j = 0; j < 3; ++j) c.size_m[j] = grid.axis(j)[cell[j] + 1] - grid.axis(j)[cell[j]];
  return c;
}

bool SpectrumRefresh::Due(const RectilinearGrid& grid, const Vec3d& p_S, double t_s) {
  if (options_.EveryStep()) return true;
  return Due(p_S, t_s, Locate(grid, p_S), Locate(grid, {p_S.x, -p_S.y, p_S.z}));
}

bool SpectrumRefresh::Due(const Vec3d& p_S, double t_s, const CellOf& cell, const CellOf& mirror) {
  if (options_.EveryStep()) return true;
  // Compared index by index (std::array's == is a memcmp call, and this runs for every point every step).
  auto same = [](const std::array<std::size_t, 3>& a, const std::array<std::size_t, 3>& b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; };
  bool due = !evaluated_ || !same(cell.index, cell_.index) || !same(mirror.index, mirror_cell_.index) || t_s - t_s_ > options_.interval_s;
  for (int j = 0; j < 3 && !due; ++j) due = std::abs(p_S[j] - p_S_m[j]) > options_.cell_fraction * cell.size_m[j];
  if (!due) return false;
  evaluated_ = true;
  p_S_m = p_S;
  cell_ = cell;
  mirror_cell_ = mirror;
  t_s_ = t_s;
  return true;
}

}  // namespace deckwake::airwake
