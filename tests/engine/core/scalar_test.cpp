// Tests engine/core/scalar.h's table look-ups: TableLookup (one search for several tables on an axis)
// and TableAt, for double, every SIMD lane and ceres::Jet: interpolation inside, clamping at and
// beyond the ends, NaN, and the derivative a Jet carries.
#include "engine/core/scalar.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "engine/core/pack.h"

namespace deckwake {
namespace {

const std::vector<double> kX = {-1.0, 0.0, 2.0, 5.0};
const std::vector<double> kY = {4.0, 2.0, 3.0, -1.0};
const std::vector<double> kZ = {0.0, 10.0, 20.0, 30.0};

TEST(TableLookup, InterpolatesInsideAndHoldsTheEndValuesBeyond) {
  EXPECT_EQ(TableAt(kX, kY, -5.0), 4.0);  // below: the first value
  EXPECT_EQ(TableAt(kX, kY, -1.0), 4.0);  // on the first node
  EXPECT_EQ(TableAt(kX, kY, -0.5), 3.0);
  EXPECT_EQ(TableAt(kX, kY, 0.0), 2.0);   // on an inner node
  EXPECT_EQ(TableAt(kX, kY, 1.0), 2.5);
  EXPECT_EQ(TableAt(kX, kY, 3.5), 1.0);
  EXPECT_EQ(TableAt(kX, kY, 5.0), -1.0);  // on the last node
  EXPECT_EQ(TableAt(kX, kY, 9.0), -1.0);  // above: the last value
  EXPECT_TRUE(std::isnan(TableAt(kX, kY, std::numeric_limits<double>::quiet_NaN())));
  // One lookup serves every table on the axis: each gives its own TableAt.
  for (const double at : {-5.0, -1.0, -0.25, 0.0, 1.5, 4.0, 5.0, 7.0}) {
    const TableLookup<double> lookup(kX, at);
    EXPECT_EQ(lookup(kY), TableAt(kX, kY, at)) << at;
    EXPECT_EQ(lookup(kZ), TableAt(kX, kZ, at)) << at;
  }
}

TEST(TableLookup, EachPackLaneIsItsScalarLookup) {
  using Lanes = simd::Pack<8>;
  const double at[8] = {-5.0, -1.0, -0.5, 0.0, 1.0, 3.5, 5.0, std::numeric_limits<double>::quiet_NaN()};
  Lanes x;
  for (int i = 0; i < 8; ++i) x.v[i] = at[i];
  const TableLookup<Lanes> lookup(kX, x);
  const Lanes y = lookup(kY), z = lookup(kZ);
  for (int i = 0; i < 8; ++i) {
    const double expected_y = TableAt(kX, kY, at[i]), expected_z = TableAt(kX, kZ, at[i]);
    if (std::isnan(expected_y)) {
      EXPECT_TRUE(std::isnan(y.v[i]) && std::isnan(z.v[i])) << i;
    } else {
      EXPECT_EQ(y.v[i], expected_y) << i;
      EXPECT_EQ(z.v[i], expected_z) << i;
    }
  }
}

TEST(TableLookup, AJetCarriesTheSegmentsSlopeInsideAndNoneBeyondTheEnds) {
  using Jet = ceres::Jet<double, 1>;
  const Jet inside(1.0, 0), below(-3.0, 0), above(6.0, 0);
  const TableLookup<Jet> a(kX, inside), b(kX, below), c(kX, above);
  EXPECT_EQ(a(kY).a, 2.5);
  EXPECT_EQ(a(kY).v[0], 0.5);   // (3 - 2) / (2 - 0)
  EXPECT_EQ(a(kZ).v[0], 5.0);   // (20 - 10) / (2 - 0)
  EXPECT_EQ(b(kY).a, 4.0);
  EXPECT_EQ(b(kY).v[0], 0.0);   // clamped: a constant
  EXPECT_EQ(c(kY).a, -1.0);
  EXPECT_EQ(c(kY).v[0], 0.0);
}

}  // namespace
}  // namespace deckwake
