#pragma once
// The measurement grid: three strictly increasing axes in the ship frame S (non-uniform spacing
// allowed), nodes stored x-major: index = (ix * ny + iy) * nz + iz. Seed 000 sec. 3.1 a: values at a
// point come from "a linear combination of measured mean velocities on the elementary
// parallelepiped tops, in respect with their distance to the considered point" - trilinear
// interpolation over the enclosing cell.
#include <array>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "engine/core/interpolation.h"
#include "engine/core/vec3.h"

namespace deckwake::airwake {

/// The eight nodes of a cell and their trilinear weights (they sum to one).
struct CellWeights {
  std::array<std::size_t, 8> node{};
  std::array<double, 8> weight{};
  std::array<std::size_t, 3> cell{};  ///< the cell's lower node index along each axis

  /// Trilinear interpolation of a nodal field: sum over the eight nodes of weight * value(node).
  template <typename ValueAtNode>
  auto Interpolate(const ValueAtNode& value_at_node) const {
    std::remove_cvref_t<std::invoke_result_t<const ValueAtNode&, std::size_t>> sum{};
    for (int n = 0; n < 8; ++n) sum += weight[n] * value_at_node(node[n]);
    return sum;
  }
};

class RectilinearGrid {
 public:
  RectilinearGrid() = default;
  /// Axes in S [m], each strictly increasing with at least two nodes (checked by the loader; a
  /// violation here is a bug and fails a demand).
  RectilinearGrid(std::vector<double> x_m, std::vector<double> y_m, std::vector<double> z_m);

  const std::vector<double>& axis(int i) const { return axes_[i]; }
  std::size_t size(int i) const { return axes_[i].size(); }
  std::size_t node_count() const { return axes_[0].size() * axes_[1].size() * axes_[2].size(); }
  std::size_t NodeIndex(std::size_t ix, std::size_t iy, std::size_t iz) const {
    return (ix * axes_[1].size() + iy) * axes_[2].size() + iz;
  }
  Vec3d NodePosition(std::size_t node) const;

  Vec3d lower_corner() const { return {axes_[0].front(), axes_[1].front(), axes_[2].front()}; }
  Vec3d upper_corner() const { return {axes_[0].back(), axes_[1].back(), axes_[2].back()}; }
  bool Contains(const Vec3d& p_S) const;

  /// Trilinear weights of the cell enclosing p_S; p_S must lie inside the grid box (clamp first).
  /// Exact at nodes (one weight is 1) and continuous across cell faces.
  CellWeights Weights(const Vec3d& p_S) const;
  /// The same, trying the cell `near` (e.g. the point's cell a step ago) first: the same weights.
  CellWeights Weights(const Vec3d& p_S, const std::array<std::size_t, 3>& near) const;

 private:
  CellWeights WeightsAt(const AxisPosition& px, const AxisPosition& py, const AxisPosition& pz) const;
  std::array<std::vector<double>, 3> axes_;
};

using deckwake::AxisPosition;
using deckwake::LocateOnAxis;

}  // namespace deckwake::airwake
