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

bool SpectrumRefresh::Due(const RectilinearGrid& grid, const Vec3d& p_S, double t_s) {
  if (options_.EveryStep()) return true;
  const CellOf cell = Locate(grid, p_S), mirror = Locate(grid, {p_S.x, -p_S.y, p_S.z});
  bool due = !evaluated_ || cell.index != cell_.index || mirror.index != mirror_cell_.index || t_s - t_s_ > options_.interval_s;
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
