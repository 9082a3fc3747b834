#include "engine/airwake/rectilinear_grid.h"

#include "engine/core/demand.h"

namespace deckwake::airwake {

RectilinearGrid::RectilinearGrid(std::vector<double> x_m, std::vector<double> y_m, std::vector<double> z_m)
    : axes_{std::move(x_m), std::move(y_m), std::move(z_m)} {
  for (const auto& axis : axes_) {
    DECKWAKE_DEMAND(axis.size() >= 2);
    for (std::size_t i = 1; i < axis.size(); ++i) DECKWAKE_DEMAND(axis[i] > axis[i - 1]);
  }
}

Vec3d RectilinearGrid::NodePosition(std::size_t node) const {
  const std::size_t nz = axes_[2].size(), ny = axes_[1].size();
  const std::size_t iz = node % nz, iy = (node / nz) % ny, ix = node / (nz * ny);
  return {axes_[0][ix], axes_[1][iy], axes_[2][iz]};
}

bool RectilinearGrid::Contains(const Vec3d& p_S) const {
  for (int i = 0; i < 3; ++i)
    if (p_S[i] < axes_[i].front() || p_S[i] > axes_[i].back()) return false;
  return true;
}

CellWeights RectilinearGrid::Weights(const Vec3d& p_S) const {
  return WeightsAt(LocateOnAxis(axes_[0], p_S.x), LocateOnAxis(axes_[1], p_S.y), LocateOnAxis(axes_[2], p_S.z));
}

CellWeights RectilinearGrid::Weights(const Vec3d& p_S, const std::array<std::size_t, 3>& near) const {
  return WeightsAt(LocateOnAxisNear(axes_[0], p_S.x, near[0]), LocateOnAxisNear(axes_[1], p_S.y, near[1]),
                   LocateOnAxisNear(axes_[2], p_S.z, near[2]));
}

CellWeights RectilinearGrid::WeightsAt(const AxisPosition& px, const AxisPosition& py, const AxisPosition& pz) const {
  CellWeights cw;
  cw.cell = {px.cell, py.cell, pz.cell};
  int k = 0;
  for (int dx = 0; dx < 2; ++dx) {
    const double wx = dx ? px.fraction : 1.0 - px.fraction;
    for (int dy = 0; dy < 2; ++dy) {
      const double wy = dy ? py.fraction : 1.0 - py.fraction;
      for (int dz = 0; dz < 2; ++dz) {
        const double wz = dz ? pz.fraction : 1.0 - pz.fraction;
        cw.node[k] = NodeIndex(px.cell + dx, py.cell + dy, pz.cell + dz);
        cw.weight[k] = wx * wy * wz;
        ++k;
      }
    }
  }
  return cw;
}

}  // namespace deckwake::airwake
