// Tests engine/core/pack.h: a lane computes what a double computes, down to the sign of zero and
// the special values, for every width.
#include "engine/core/pack.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace deckwake::simd {
namespace {

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }

template <int N>
void ExpectLanesAreScalar() {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double values[] = {0.0, -0.0, 1.5, -2.25, 1e-310, -1e308, inf, -inf, nan};
  for (double a : values) {
    const Pack<N> pa(a);
    for (int l = 0; l < N; ++l) ASSERT_EQ(Bits(pa.v[l]), Bits(a)) << N << " lanes: broadcast of " << a;
    for (double b : values) {
      const Pack<N> pb(b);
      const Pack<N> results[] = {pa + pb, pa - pb, pa * pb, pa / pb, -pa, abs(pa), sqrt(pa)};
      const double expected[] = {a + b, a - b, a * b, a / b, -a, std::abs(a), std::sqrt(a)};
      for (int r = 0; r < 7; ++r)
        for (int l = 0; l < N; ++l) {
          if (std::isnan(expected[r])) {
            ASSERT_TRUE(std::isnan(results[r].v[l])) << N << " lanes: op " << r << " of " << a << ", " << b;
          } else {
            ASSERT_EQ(Bits(results[r].v[l]), Bits(expected[r])) << N << " lanes: op " << r << " of " << a << ", " << b;
          }
        }
    }
  }
}

TEST(Pack, EveryWidthComputesTheScalarResultIncludingSignedZerosAndSpecialValues) {
  ExpectLanesAreScalar<1>();
  ExpectLanesAreScalar<2>();
  ExpectLanesAreScalar<4>();
  ExpectLanesAreScalar<8>();
  ExpectLanesAreScalar<16>();
}

TEST(Pack, ANegativeZeroTimesAPositiveNumberStaysNegative) {
  // The case that found the broadcast defect: a thrust times a -0 axis component.
  const Pack<8> product = Pack<8>(3.0) * Pack<8>(-0.0);
  for (int l = 0; l < 8; ++l) EXPECT_TRUE(std::signbit(product.v[l]));
}

}  // namespace
}  // namespace deckwake::simd
