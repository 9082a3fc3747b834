// Tests engine/airwake/spectrum_refresh.h: which moves and which waits make a point's spectra due.
// The error the rule holds is bounded in tests/studies/trial/air_sampler_test.cpp.
#include "engine/airwake/spectrum_refresh.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace deckwake::airwake {
namespace {

// Cells 1 m, 2 m and 4 m long on the three axes; y symmetric about 0 so that mirror images exist.
RectilinearGrid Grid() { return RectilinearGrid({0, 1, 2, 3}, {-4, -2, 0, 2, 4}, {-8, -4, 0}); }

TEST(SpectrumRefresh, TheFirstQueryIsAlwaysDue) {
  SpectrumRefresh r;
  EXPECT_TRUE(r.Due(Grid(), {0.5, 1.0, -2.0}, 0.0));
  EXPECT_FALSE(r.Due(Grid(), {0.5, 1.0, -2.0}, 0.01));
}

TEST(SpectrumRefresh, AMoveUnderTheCellFractionWaitsAndAMoveOverItIsDue) {
  const SpectrumRefreshOptions o{0.25, 10.0};
  SpectrumRefresh r(o);
  ASSERT_TRUE(r.Due(Grid(), {0.30, 0.5, -1.0}, 0.0));
  // Along x the cell is 1 m: 0.24 m waits, 0.26 m is due (both stay in the cell [0, 1]).
  EXPECT_FALSE(r.Due(Grid(), {0.54, 0.5, -1.0}, 0.1));
  EXPECT_TRUE(r.Due(Grid(), {0.56, 0.5, -1.0}, 0.2));
  // Measured from the new evaluation point: along z the cell is 4 m, so 0.9 m waits.
  EXPECT_FALSE(r.Due(Grid(), {0.56, 0.5, -1.9}, 0.3));
  EXPECT_TRUE(r.Due(Grid(), {0.56, 0.5, -2.1}, 0.4));
}

TEST(SpectrumRefresh, EnteringAnotherCellIsDueHoweverSmallTheMove) {
  SpectrumRefresh r({0.25, 10.0});
  ASSERT_TRUE(r.Due(Grid(), {0.99, 0.5, -1.0}, 0.0));
  EXPECT_TRUE(r.Due(Grid(), {1.01, 0.5, -1.0}, 0.1));
}

TEST(SpectrumRefresh, TheMirrorImageEnteringAnotherCellIsDue) {
  // y = 0.05 and y = -0.05 lie in the cells [0, 2] and [-2, 0]: each is the other's mirror, so the
  // move crosses a cell face for the point and for its image.
  SpectrumRefresh r({0.25, 10.0});
  ASSERT_TRUE(r.Due(Grid(), {0.5, 0.05, -1.0}, 0.0));
  EXPECT_TRUE(r.Due(Grid(), {0.5, -0.05, -1.0}, 0.1));
  // An asymmetric grid: the image crosses y = -1.5 while the point stays in [0, 2].
  const RectilinearGrid skew({0, 1}, {-4, -1.5, 0, 2}, {-1, 0});
  SpectrumRefresh s({0.5, 10.0});
  ASSERT_TRUE(s.Due(skew, {0.5, 1.4, -0.5}, 0.0));
  EXPECT_TRUE(s.Due(skew, {0.5, 1.6, -0.5}, 0.1));
}

TEST(SpectrumRefresh, OutsideTheGridTheNearestCellSetsTheScale) {
  // Beyond x = 3 the last cell (1 m) stands in: a 0.3 m move is due at fraction 0.25.
  SpectrumRefresh r({0.25, 10.0});
  ASSERT_TRUE(r.Due(Grid(), {10.0, 0.5, -1.0}, 0.0));
  EXPECT_FALSE(r.Due(Grid(), {10.2, 0.5, -1.0}, 0.1));
  EXPECT_TRUE(r.Due(Grid(), {10.3, 0.5, -1.0}, 0.2));
}

TEST(SpectrumRefresh, APointAtRestIsDueOnceEveryInterval) {
  SpectrumRefresh r({0.25, 0.25});
  int due = 0;
  for (int k = 0; k <= 100; ++k) due += r.Due(Grid(), {0.5, 0.5, -1.0}, 0.01 * k) ? 1 : 0;
  // t = 0, then the first step more than 0.25 s after the last: 0.26, 0.52, 0.78 (and not at 1.00).
  EXPECT_EQ(due, 4);
}

TEST(SpectrumRefresh, ZeroFractionAndIntervalIsEveryStepAndResetForcesOne) {
  SpectrumRefresh every({0.0, 0.0});
  EXPECT_TRUE(every.Due(Grid(), {0.5, 0.5, -1.0}, 0.0));
  EXPECT_TRUE(every.Due(Grid(), {0.5, 0.5, -1.0}, 0.0));
  SpectrumRefresh r;
  ASSERT_TRUE(r.Due(Grid(), {0.5, 0.5, -1.0}, 0.0));
  r.Reset();
  EXPECT_TRUE(r.Due(Grid(), {0.5, 0.5, -1.0}, 0.0));
}

TEST(SpectrumRefresh, GivenTheStencilsCellsItDecidesAsWhenItLocatesThem) {
  // A path across cells and mirror cells, in and out of the grid: the rule given the cells a
  // CellWeights holds (clamped into the box, as a point stencil locates them) answers as the rule
  // that locates them itself.
  const RectilinearGrid grid = Grid();
  SpectrumRefresh locating, given;
  int due = 0;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.01 * k;
    const Vec3d p{-0.5 + 0.011 * k, -3.5 + 0.019 * k, -9 + 0.03 * k};
    auto clamped = [&](Vec3d q) {
      for (int i = 0; i < 3; ++i) q[i] = std::clamp(q[i], grid.axis(i).front(), grid.axis(i).back());
      return q;
    };
    const SpectrumRefresh::CellOf cell = SpectrumRefresh::Of(grid, grid.Weights(clamped(p)).cell);
    const SpectrumRefresh::CellOf mirror = SpectrumRefresh::Of(grid, grid.Weights(clamped({p.x, -p.y, p.z})).cell);
    const bool a = locating.Due(grid, p, t), b = given.Due(p, t, cell, mirror);
    ASSERT_EQ(a, b) << "step " << k;
    due += a;
  }
  EXPECT_GT(due, 10);  // the path does refresh, often
}

}  // namespace
}  // namespace deckwake::airwake
