// The measurement grid (engine/airwake/rectilinear_grid.h): locating values on a non-uniform axis,
// trilinear weights (partition of unity, exact at nodes, exact for trilinear fields, continuous
// across cell faces) and the x-major node numbering.
#include "engine/airwake/rectilinear_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <vector>

namespace deckwake::airwake {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kTight = 10 * kEps;  ///< sums and fractions of unit size
constexpr double kField = 1e-12;      ///< relative, interpolated trilinear field (O(100) terms of size O(1e3))

// Non-uniform on every axis.
const std::vector<double> kX = {-12.0, -6.0, 0.0, 8.0, 9.5};
const std::vector<double> kY = {-6.0, 0.0, 5.0};
const std::vector<double> kZ = {-14.0, -8.0, -2.0, -1.0};

RectilinearGrid Grid() { return RectilinearGrid(kX, kY, kZ); }

// A general trilinear function: interpolation on any cell reproduces it exactly.
double Trilinear(const Vec3d& p) {
  return 1.5 - 0.7 * p.x + 2.25 * p.y + 0.3 * p.z + 0.11 * p.x * p.y - 0.05 * p.x * p.z + 0.07 * p.y * p.z +
         0.013 * p.x * p.y * p.z;
}

// A smooth, not trilinear, field sampled at the nodes: its interpolant is only piecewise trilinear.
double Rough(const Vec3d& p) { return std::sin(0.7 * p.x) * std::cos(0.45 * p.y) + 0.3 * std::sin(1.3 * p.z + p.x); }

double Interpolate(const RectilinearGrid& grid, const std::vector<double>& node_values, const Vec3d& p) {
  const CellWeights w = grid.Weights(p);
  double v = 0;
  for (int k = 0; k < 8; ++k) v += w.weight[k] * node_values[w.node[k]];
  return v;
}

std::vector<double> Sample(const RectilinearGrid& grid, double (*f)(const Vec3d&)) {
  std::vector<double> values(grid.node_count());
  for (std::size_t n = 0; n < grid.node_count(); ++n) values[n] = f(grid.NodePosition(n));
  return values;
}

// Deterministic points spread through the box (a shifted lattice avoiding the node planes).
std::vector<Vec3d> InteriorPoints(const RectilinearGrid& grid) {
  std::vector<Vec3d> points;
  const Vec3d lo = grid.lower_corner(), hi = grid.upper_corner();
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 6; ++k) {
        const double s[3] = {(i + 0.37) / 7.0, (j + 0.61) / 5.0, (k + 0.19) / 6.0};
        points.push_back({lo.x + s[0] * (hi.x - lo.x), lo.y + s[1] * (hi.y - lo.y), lo.z + s[2] * (hi.z - lo.z)});
      }
  return points;
}

TEST(LocateOnAxisTest, InteriorValues) {
  const std::vector<double> axis = {0.0, 1.0, 3.0, 7.0};
  AxisPosition p = LocateOnAxis(axis, 2.0);
  EXPECT_EQ(p.cell, 1u);
  EXPECT_NEAR(p.fraction, 0.5, kTight);
  p = LocateOnAxis(axis, 6.0);
  EXPECT_EQ(p.cell, 2u);
  EXPECT_NEAR(p.fraction, 0.75, kTight);
  p = LocateOnAxis(axis, 0.25);
  EXPECT_EQ(p.cell, 0u);
  EXPECT_NEAR(p.fraction, 0.25, kTight);
}

TEST(LocateOnAxisTest, AtNodes) {
  const std::vector<double> axis = {0.0, 1.0, 3.0, 7.0};
  // An interior node starts its cell (fraction exactly 0); the last node ends the last cell.
  EXPECT_EQ(LocateOnAxis(axis, 0.0).cell, 0u);
  EXPECT_EQ(LocateOnAxis(axis, 0.0).fraction, 0.0);
  EXPECT_EQ(LocateOnAxis(axis, 1.0).cell, 1u);
  EXPECT_EQ(LocateOnAxis(axis, 1.0).fraction, 0.0);
  EXPECT_EQ(LocateOnAxis(axis, 3.0).cell, 2u);
  EXPECT_EQ(LocateOnAxis(axis, 3.0).fraction, 0.0);
  EXPECT_EQ(LocateOnAxis(axis, 7.0).cell, 2u);
  EXPECT_EQ(LocateOnAxis(axis, 7.0).fraction, 1.0);
}

TEST(LocateOnAxisTest, ClampsBeyondTheEnds) {
  const std::vector<double> axis = {-2.0, 0.5, 4.0};
  for (double below : {-2.0000001, -10.0, -1e300}) {
    const AxisPosition p = LocateOnAxis(axis, below);
    EXPECT_EQ(p.cell, 0u);
    EXPECT_EQ(p.fraction, 0.0);
  }
  for (double above : {4.0000001, 10.0, 1e300}) {
    const AxisPosition p = LocateOnAxis(axis, above);
    EXPECT_EQ(p.cell, 1u);
    EXPECT_EQ(p.fraction, 1.0);
  }
  const AxisPosition two = LocateOnAxis({1.0, 2.0}, 1.5);
  EXPECT_EQ(two.cell, 0u);
  EXPECT_NEAR(two.fraction, 0.5, kTight);
}

TEST(LocateOnAxisTest, ReconstructsTheValue) {
  for (double v = -12.0; v <= 9.5; v += 0.173) {
    const AxisPosition p = LocateOnAxis(kX, v);
    ASSERT_LE(p.cell, kX.size() - 2);
    EXPECT_GE(p.fraction, 0.0);
    EXPECT_LE(p.fraction, 1.0);
    EXPECT_NEAR(kX[p.cell] + p.fraction * (kX[p.cell + 1] - kX[p.cell]), v, kTight * 12);
  }
}

// Found while writing these tests: a NaN (a diverged trial's position; std::clamp passes it through)
// makes upper_bound return end(), so the cell is n-1, one past the last cell, and Weights() then
// indexes nodes outside the grid.
TEST(LocateOnAxisTest, NanStaysInsideTheAxis) {
  const std::vector<double> axis = {0.0, 1.0, 3.0, 7.0};
  const AxisPosition p = LocateOnAxis(axis, std::numeric_limits<double>::quiet_NaN());
  EXPECT_LE(p.cell, axis.size() - 2);
}

TEST(LocateOnAxisTest, StartingFromAGuessGivesTheSameCellAndFractionForAnyGuess) {
  // Values inside cells, on nodes, at and beyond the ends, NaN; every guess, right or wrong.
  const std::vector<double> axis = {-3.0, -1.5, 0.0, 0.25, 2.0, 7.5};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double v : {-4.0, -3.0, -2.9, -1.5, -0.2, 0.0, 0.1, 0.25, 1.99, 2.0, 7.4, 7.5, 9.0, nan})
    for (std::size_t guess = 0; guess < axis.size() + 2; ++guess) {
      const AxisPosition a = LocateOnAxis(axis, v), b = LocateOnAxisNear(axis, v, guess);
      EXPECT_EQ(a.cell, b.cell) << v << " guess " << guess;
      if (std::isnan(a.fraction)) {
        EXPECT_TRUE(std::isnan(b.fraction));
      } else {
        EXPECT_EQ(a.fraction, b.fraction) << v << " guess " << guess;
      }
    }
}

TEST(RectilinearGridTest, WeightsFromANearbyCellEqualTheSearchedOnes) {
  const RectilinearGrid grid({0, 1, 2, 4}, {-2, 0, 3}, {-5, -1, 0});
  for (const Vec3d& p : {Vec3d{0.5, -1, -3}, Vec3d{2, 0, -1}, Vec3d{4, 3, 0}, Vec3d{0, -2, -5}, Vec3d{3.9, 2.9, -0.1}})
    for (const std::array<std::size_t, 3>& near : {std::array<std::size_t, 3>{0, 0, 0}, std::array<std::size_t, 3>{2, 1, 1},
                                                   grid.Weights(p).cell}) {
      const CellWeights a = grid.Weights(p), b = grid.Weights(p, near);
      EXPECT_EQ(a.node, b.node);
      EXPECT_EQ(a.weight, b.weight);
      EXPECT_EQ(a.cell, b.cell);
    }
}

TEST(RectilinearGridTest, NodeIndexIsXMajorAndMatchesNodePosition) {
  const RectilinearGrid grid = Grid();
  EXPECT_EQ(grid.node_count(), kX.size() * kY.size() * kZ.size());
  EXPECT_EQ(grid.size(0), kX.size());
  EXPECT_EQ(grid.axis(2), kZ);
  EXPECT_EQ(grid.NodeIndex(0, 0, 1), 1u);
  EXPECT_EQ(grid.NodeIndex(0, 1, 0), kZ.size());
  EXPECT_EQ(grid.NodeIndex(1, 0, 0), kY.size() * kZ.size());
  std::set<std::size_t> seen;
  for (std::size_t ix = 0; ix < kX.size(); ++ix)
    for (std::size_t iy = 0; iy < kY.size(); ++iy)
      for (std::size_t iz = 0; iz < kZ.size(); ++iz) {
        const std::size_t n = grid.NodeIndex(ix, iy, iz);
        ASSERT_LT(n, grid.node_count());
        seen.insert(n);
        EXPECT_EQ(grid.NodePosition(n), (Vec3d{kX[ix], kY[iy], kZ[iz]}));
      }
  EXPECT_EQ(seen.size(), grid.node_count());  // a bijection
}

TEST(RectilinearGridTest, CornersAndContains) {
  const RectilinearGrid grid = Grid();
  EXPECT_EQ(grid.lower_corner(), (Vec3d{-12.0, -6.0, -14.0}));
  EXPECT_EQ(grid.upper_corner(), (Vec3d{9.5, 5.0, -1.0}));
  EXPECT_TRUE(grid.Contains({0, 0, -5}));
  EXPECT_TRUE(grid.Contains(grid.lower_corner()));
  EXPECT_TRUE(grid.Contains(grid.upper_corner()));
  EXPECT_FALSE(grid.Contains({9.51, 0, -5}));
  EXPECT_FALSE(grid.Contains({0, -6.01, -5}));
  EXPECT_FALSE(grid.Contains({0, 0, -0.5}));
}

TEST(RectilinearGridTest, ConstructorDemandsIncreasingAxes) {
  EXPECT_THROW(RectilinearGrid({0.0, 0.0, 1.0}, kY, kZ), std::logic_error);
  EXPECT_THROW(RectilinearGrid(kX, {1.0, 0.0}, kZ), std::logic_error);
  EXPECT_THROW(RectilinearGrid(kX, kY, {1.0}), std::logic_error);
}

TEST(RectilinearGridTest, WeightsSumToOneAndAreNonNegative) {
  const RectilinearGrid grid = Grid();
  for (const Vec3d& p : InteriorPoints(grid)) {
    const CellWeights w = grid.Weights(p);
    double sum = 0;
    for (int k = 0; k < 8; ++k) {
      EXPECT_GE(w.weight[k], 0.0);
      ASSERT_LT(w.node[k], grid.node_count());
      sum += w.weight[k];
    }
    EXPECT_NEAR(sum, 1.0, kTight);
  }
}

TEST(RectilinearGridTest, WeightsAreExactAtNodes) {
  const RectilinearGrid grid = Grid();
  for (std::size_t n = 0; n < grid.node_count(); ++n) {
    const CellWeights w = grid.Weights(grid.NodePosition(n));
    int ones = 0;
    for (int k = 0; k < 8; ++k) {
      if (w.weight[k] == 1.0) {
        ++ones;
        EXPECT_EQ(w.node[k], n);
      } else {
        EXPECT_EQ(w.weight[k], 0.0) << "node " << n << " corner " << k;
      }
    }
    EXPECT_EQ(ones, 1) << "node " << n;
  }
}

TEST(RectilinearGridTest, ReproducesATrilinearFunction) {
  const RectilinearGrid grid = Grid();
  const std::vector<double> values = Sample(grid, Trilinear);
  double scale = 0;
  for (double v : values) scale = std::max(scale, std::abs(v));
  for (const Vec3d& p : InteriorPoints(grid)) EXPECT_NEAR(Interpolate(grid, values, p), Trilinear(p), kField * scale);
  // Also on the faces and edges of cells.
  for (double x : kX)
    for (double y : {-6.0, -2.5, 5.0})
      for (double z : {-14.0, -3.3, -1.0}) {
        const Vec3d p{x, y, z};
        EXPECT_NEAR(Interpolate(grid, values, p), Trilinear(p), kField * scale);
      }
}

TEST(RectilinearGridTest, ContinuousAcrossCellFaces) {
  const RectilinearGrid grid = Grid();
  const std::vector<double> values = Sample(grid, Rough);
  // The interpolant is Lipschitz with a constant at most the largest node-value difference over the
  // smallest spacing, per axis; across a face its jump must vanish with the offset like that bound.
  double range = 0;
  for (double a : values)
    for (double b : values) range = std::max(range, std::abs(a - b));
  const double min_spacing = 1.0;  // kZ: -2 to -1; kX: 8 to 9.5
  const double lipschitz = 3 * range / min_spacing;
  struct Plane {
    int axis;
    double value;
  };
  for (const Plane plane : {Plane{0, -6.0}, Plane{0, 0.0}, Plane{0, 8.0}, Plane{1, 0.0}, Plane{2, -8.0}, Plane{2, -2.0}}) {
    for (const Vec3d& q : {Vec3d{-3.3, 1.7, -5.1}, Vec3d{4.4, -4.9, -1.6}, Vec3d{-11.0, 3.2, -12.5}}) {
      double previous_jump = std::numeric_limits<double>::infinity();
      for (double offset : {1e-2, 1e-4, 1e-6, 1e-9}) {
        Vec3d below = q, above = q;
        below[plane.axis] = plane.value - offset;
        above[plane.axis] = plane.value + offset;
        const double jump = std::abs(Interpolate(grid, values, above) - Interpolate(grid, values, below));
        EXPECT_LE(jump, lipschitz * 2 * offset + kField) << "axis " << plane.axis << " at " << plane.value;
        EXPECT_LE(jump, previous_jump + kField);
        previous_jump = jump;
      }
      // On the plane itself the value is the limit from either side.
      Vec3d on = q, below = q;
      on[plane.axis] = plane.value;
      below[plane.axis] = plane.value - 1e-9;
      EXPECT_NEAR(Interpolate(grid, values, on), Interpolate(grid, values, below), lipschitz * 1e-9 + kField);
    }
  }
}

}  // namespace
}  // namespace deckwake::airwake
