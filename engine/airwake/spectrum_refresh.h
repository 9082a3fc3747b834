#pragma once
// When a sampled point's turbulence spectra are evaluated again (issue 9, "the wake's per-step
// cost"). A sum-of-cosines channel needs its term amplitudes a_i = sqrt(2 S(f_i) df_i) from the
// wake's PSD at the point (AirwakeModel::PsdComponent: per term a frequency look-up, a trilinear
// blend over the grid cell and, outside the grid, the atmosphere's von Karman spectrum). Doing that
// every step is most of a trial's cost and changes little from one step to the next: the PSD is a
// trilinear interpolant inside a cell, so it moves by a fraction of the cell's nodal differences
// when the point moves by a fraction of the cell. The amplitudes are therefore held and re-evaluated
// only when the point
//   - enters another grid cell (or its mirror image (x, -y, z), which mirrored configurations read),
//   - has moved by more than `cell_fraction` of the local cell size along any axis since the last
//     evaluation (outside the grid the nearest cell's size stands in for the transition's scale), or
//   - was last evaluated more than `interval_s` ago while the ship moves (its motion changes the
//     configuration blend and the height above the sea even for a point fixed in S; on a ship at
//     rest the trial's sampler leaves this rule out, studies/trial/air_sampler.cpp).
// The error this holds is bounded in tests/studies/trial/air_sampler_test.cpp: for a move of
// fractions phi_j of the cell along the axes, |S - S_held| <= sum_j phi_j E_j (E_j the largest nodal
// difference along axis j) and hence |a - a_held| <= sqrt(2 df sum_j phi_j E_j).
// cell_fraction = interval_s = 0 evaluates every step (the exact reference).
#include <array>
#include <cstddef>

#include "engine/airwake/rectilinear_grid.h"
#include "engine/core/vec3.h"

namespace deckwake::airwake {

struct SpectrumRefreshOptions {
  double cell_fraction = 0.25;  ///< [-] of the local cell size, per axis; 0 with interval_s 0: every step
  double interval_s = 0.25;     ///< [s] longest hold; 0 with cell_fraction 0: every step
  bool EveryStep() const { return cell_fraction == 0 && interval_s == 0; }
};

/// The refresh bookkeeping of one sampled point.
class SpectrumRefresh {
 public:
  explicit SpectrumRefresh(const SpectrumRefreshOptions& options = {}) : options_(options) {}

  /// True when the point at p_S (ship frame, unclamped) is due a new evaluation at time t_s; a true
  /// answer records (p_S, its cells, t_s) as the last evaluation. Always true the first time.
  bool Due(const RectilinearGrid& grid, const Vec3d& p_S, double t_s);
  struct CellOf;
  /// The same, given the cells of p_S and of its mirror image (x, -y, z) as a point stencil has
  /// already located them (PointStencil::cell[0 / 1].cell): no search of its own.
  bool Due(const Vec3d& p_S, double t_s, const CellOf& cell, const CellOf& mirror);

  /// Forget the last evaluation (the next Due answers true).
  void Reset() { evaluated_ = false; }

  /// The grid cell holding p_S (clamped into the grid box first): its axis indices and edge lengths.
  struct CellOf {
    std::array<std::size_t, 3> index{};
    Vec3d size_m;  ///< [m] the cell's edge lengths
  };
  static CellOf Locate(const RectilinearGrid& grid, const Vec3d& p_S);
  /// The cell with lower node indices `cell` (as CellWeights::cell gives them).
  static CellOf Of(const RectilinearGrid& grid, const std::array<std::size_t, 3>& cell);

 private:
  SpectrumRefreshOptions options_;
  bool evaluated_ = false;
  Vec3d p_S_m;          ///< [m] where the last evaluation was made
  CellOf cell_, mirror_cell_;
  double t_s_ = 0;      ///< [s] when
};

}  // namespace deckwake::airwake
