// Tests engine/core/vector_math.h and engine/core/pack.h: accuracy against the system libm over each
// function's domain, every pack width bit for bit equal to the scalar function, the Jet derivatives,
// and the special values (NaN, zeros, quadrants, under- and overflow).
#include "engine/core/vector_math.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <vector>

namespace deckwake::math {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Distance in units in the last place between a and b (both finite, same sign or near zero).
double UlpDistance(double a, double b) {
  if (a == b) return 0;
  const double scale = std::max(std::abs(a), std::abs(b));
  return std::abs(a - b) / (std::nextafter(scale, INFINITY) - scale);
}

struct Case {
  const char* name;
  std::function<double(double)> ours, libm;
  double lo, hi;      // the domain sampled (uniformly)
  double max_ulp;     // the accuracy claimed
  double abs_floor;   // errors under this absolute size are not counted in ulp (near zeros of the function)
};

std::vector<Case> Cases() {
  return {
      {"Sin", [](double x) { return Sin(x); }, [](double x) { return std::sin(x); }, -100, 100, 2, 1e-16},
      {"Cos", [](double x) { return Cos(x); }, [](double x) { return std::cos(x); }, -100, 100, 2, 1e-16},
      {"SinLarge", [](double x) { return Sin(x); }, [](double x) { return std::sin(x); }, -3e6, 3e6, 2, 1e-16},
      {"Atan", [](double x) { return Atan(x); }, [](double x) { return std::atan(x); }, -50, 50, 2, 0},
      {"AtanNearZero", [](double x) { return Atan(x); }, [](double x) { return std::atan(x); }, -1e-3, 1e-3, 2, 0},
      {"Asin", [](double x) { return Asin(x); }, [](double x) { return std::asin(x); }, -0.999, 0.999, 3, 0},
      {"Exp", [](double x) { return Exp(x); }, [](double x) { return std::exp(x); }, -700, 700, 2, 0},
      {"ExpNearZero", [](double x) { return Exp(x); }, [](double x) { return std::exp(x); }, -1, 1, 2, 0},
      {"Log", [](double x) { return Log(x); }, [](double x) { return std::log(x); }, 1e-300, 1e300, 2, 0},
      {"LogNearOne", [](double x) { return Log(x); }, [](double x) { return std::log(x); }, 0.5, 2, 3, 1e-16},
      {"Pow", [](double x) { return Pow(x, -5.0 / 6.0); }, [](double x) { return std::pow(x, -5.0 / 6.0); }, 1, 1e6, 8, 0},
      {"Tanh", [](double x) { return Tanh(x); }, [](double x) { return std::tanh(x); }, -20, 20, 4, 2e-16},
      {"Sqrt", [](double x) { return Sqrt(x); }, [](double x) { return std::sqrt(x); }, 0, 1e6, 0, 0},
  };
}

TEST(VectorMath, WithinAFewUlpOfLibmOverEachDomain) {
  std::mt19937_64 rng(20261215);
  for (const Case& c : Cases()) {
    const bool log_scale = c.lo > 0 && c.hi / c.lo > 1e3;
    std::uniform_real_distribution<double> u(log_scale ? std::log(c.lo) : c.lo, log_scale ? std::log(c.hi) : c.hi);
    double worst = 0, worst_at = 0;
    for (int i = 0; i < 200000; ++i) {
      const double x = log_scale ? std::exp(u(rng)) : u(rng);
      const double ours = c.ours(x), ref = c.libm(x);
      if (std::abs(ours - ref) <= c.abs_floor) continue;
      const double d = UlpDistance(ours, ref);
      if (d > worst) worst = d, worst_at = x;
    }
    EXPECT_LE(worst, c.max_ulp) << c.name << " at x = " << worst_at;
  }
}

TEST(VectorMath, Atan2CoversEveryQuadrantAndTheAxes) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 100000; ++i) {
    const double y = u(rng), x = u(rng);
    EXPECT_LE(UlpDistance(Atan2(y, x), std::atan2(y, x)), 3) << y << ", " << x;
  }
  EXPECT_EQ(Atan2(0.0, 1.0), 0.0);
  EXPECT_EQ(Atan2(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(Atan2(0.0, -1.0), std::atan2(0.0, -1.0));
  EXPECT_DOUBLE_EQ(Atan2(2.0, 0.0), std::atan2(2.0, 0.0));
  EXPECT_DOUBLE_EQ(Atan2(-2.0, 0.0), std::atan2(-2.0, 0.0));
  EXPECT_DOUBLE_EQ(Atan2(-1.0, -1.0), std::atan2(-1.0, -1.0));
  EXPECT_DOUBLE_EQ(Atan(1e300), std::atan(1e300));
  EXPECT_DOUBLE_EQ(Atan(std::numeric_limits<double>::infinity()), std::atan(std::numeric_limits<double>::infinity()));
}

TEST(VectorMath, SpecialValues) {
  for (const auto& f : {+[](double x) { return Sin(x); }, +[](double x) { return Cos(x); }, +[](double x) { return Atan(x); },
                        +[](double x) { return Exp(x); }, +[](double x) { return Log(x); }, +[](double x) { return Tanh(x); },
                        +[](double x) { return Asin(x); }})
    EXPECT_TRUE(std::isnan(f(kNaN)));
  EXPECT_TRUE(std::isnan(Atan2(kNaN, 1.0)));
  EXPECT_TRUE(std::isnan(Atan2(1.0, kNaN)));
  EXPECT_EQ(Sin(0.0), 0.0);
  EXPECT_EQ(Cos(0.0), 1.0);
  EXPECT_EQ(Exp(0.0), 1.0);
  EXPECT_EQ(Log(1.0), 0.0);
  EXPECT_EQ(Exp(-800.0), 0.0);
  EXPECT_TRUE(std::isfinite(Exp(800.0)));
  EXPECT_TRUE(std::isnan(Log(0.0)));
  EXPECT_TRUE(std::isnan(Log(-1.0)));
  EXPECT_EQ(Pow(0.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(Pow(8.0, 1.0 / 3.0), 2.0);
  EXPECT_EQ(Tanh(0.0), 0.0);
  EXPECT_EQ(Tanh(50.0), 1.0);
  EXPECT_EQ(Tanh(-50.0), -1.0);
  EXPECT_EQ(Sqrt(4.0), 2.0);
}

// Every lane of a pack equals the scalar function applied to that lane, bit for bit, at each width.
template <int N>
void ExpectLanesEqualScalar() {
  using P = simd::Pack<N>;
  std::mt19937_64 rng(11 + N);
  std::uniform_real_distribution<double> u(-30, 30);
  std::uniform_real_distribution<double> positive(1e-3, 1e3);
  for (int trial = 0; trial < 2000; ++trial) {
    P x, y, p;
    for (int l = 0; l < N; ++l) {
      x.v[l] = u(rng);
      y.v[l] = u(rng);
      p.v[l] = positive(rng);
    }
    if (trial == 0) {
      x.v[0] = kNaN;  // NaN and the axes in lane 0
      if constexpr (N > 1) y.v[1] = 0.0, x.v[1] = 0.0;
    }
    const P results[] = {Sin(x), Cos(x), Atan(x), Atan2(y, x), Asin(x * P(1.0 / 31)), Exp(x), Log(p), Pow(p, 2.0 / 3.0),
                         Tanh(x), Sqrt(p), simd::abs(x), MinOf(x, y), Select(LessThan(x, 0.5), x, y)};
    for (int l = 0; l < N; ++l) {
      const double xs = x.v[l], ys = y.v[l], ps = p.v[l];
      const double expected[] = {Sin(xs), Cos(xs), Atan(xs), Atan2(ys, xs), Asin(xs * (1.0 / 31)), Exp(xs), Log(ps), Pow(ps, 2.0 / 3.0),
                                 Tanh(xs), Sqrt(ps), std::abs(xs), MinOf(xs, ys), xs < 0.5 ? xs : ys};
      for (std::size_t f = 0; f < std::size(expected); ++f)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(results[f].v[l]), std::bit_cast<std::uint64_t>(expected[f]))
            << "function " << f << " lane " << l << " of " << N << " at x = " << xs;
    }
  }
}

TEST(VectorMath, SinCosGivesTheSineAndCosineAndHypotTheRoundedRoot) {
  // SinCos's two outputs are the sine and the cosine (within 2 ulp of libm's, errors under 1e-16
  // near their zeros not counted); Hypot is within an ulp of libm's hypot (which a step does not
  // call: its algorithm changed between glibc versions), on both signs, and zero at the origin.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-50, 50), length(-1e3, 1e3);
  for (int i = 0; i < 10000; ++i) {
    const double x = angle(rng);
    double s, c;
    SinCos(x, s, c);
    if (std::abs(s - std::sin(x)) > 1e-16) {
      ASSERT_LE(UlpDistance(s, std::sin(x)), 2.0) << x;
    }
    if (std::abs(c - std::cos(x)) > 1e-16) {
      ASSERT_LE(UlpDistance(c, std::cos(x)), 2.0) << x;
    }
    const double a = length(rng), b = length(rng);
    ASSERT_LE(UlpDistance(Hypot(a, b), std::hypot(a, b)), 1.0) << a << " " << b;
  }
  EXPECT_EQ(Hypot(0.0, -0.0), 0.0);
}

TEST(VectorMath, PackLanesAreBitForBitTheScalarResult) {
  ExpectLanesEqualScalar<1>();
  ExpectLanesEqualScalar<2>();
  ExpectLanesEqualScalar<4>();
  ExpectLanesEqualScalar<8>();
  ExpectLanesEqualScalar<16>();
}

TEST(VectorMath, JetValuesAreTheScalarFunctionsAndDerivativesTheAnalyticOnes) {
  using J = ceres::Jet<double, 2>;
  const double x0 = 0.7, y0 = -1.3;
  const J x(x0, 0), y(y0, 1);
  auto check = [](const J& r, double value, double dx, double dy, const char* name) {
    EXPECT_EQ(r.a, value) << name;
    EXPECT_NEAR(r.v[0], dx, 1e-15 * (1 + std::abs(dx))) << name;
    EXPECT_NEAR(r.v[1], dy, 1e-15 * (1 + std::abs(dy))) << name;
  };
  check(Sin(x), Sin(x0), std::cos(x0), 0, "sin");
  check(Cos(x), Cos(x0), -std::sin(x0), 0, "cos");
  check(Atan(x), Atan(x0), 1 / (1 + x0 * x0), 0, "atan");
  check(Atan2(y, x), Atan2(y0, x0), -y0 / (x0 * x0 + y0 * y0), x0 / (x0 * x0 + y0 * y0), "atan2");
  check(Asin(x), Asin(x0), 1 / std::sqrt(1 - x0 * x0), 0, "asin");
  check(Exp(x), Exp(x0), std::exp(x0), 0, "exp");
  check(Log(x), Log(x0), 1 / x0, 0, "log");
  check(Pow(x, 1.5), Pow(x0, 1.5), 1.5 * std::sqrt(x0), 0, "pow");
  check(Tanh(x), Tanh(x0), 1 - std::tanh(x0) * std::tanh(x0), 0, "tanh");
  check(Sqrt(x), std::sqrt(x0), 0.5 / std::sqrt(x0), 0, "sqrt");
}

}  // namespace
}  // namespace deckwake::math
