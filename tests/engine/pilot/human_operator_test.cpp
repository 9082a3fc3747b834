// Tests engine/pilot/human_operator.h: the delay shifts a command by exactly its length (fractional
// delays interpolate), the lag is first order, the rate limit and the stops hold, a pack of lanes
// moves like doubles.
#include "engine/pilot/human_operator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/pack.h"

namespace deckwake::pilot {
namespace {

HumanOperatorParameters Pure(double delay_s) {
  HumanOperatorParameters p;
  p.delay_s = delay_s;
  p.neuromuscular_lag_s = 0;
  for (double& r : p.rate_limit_pct_per_s) r = 1e6;
  return p;
}

TEST(HumanOperator, PureDelayShiftsTheCommandByItsLength) {
  const double dt = 0.01;
  const HumanOperatorParameters p = Pure(0.15);
  HumanOperatorState<double> s;
  ResetHumanOperator<double>({50, 50, 50, 50}, s);
  // A step from 50 % to 60 % at step 0 appears 15 steps later, not before.
  for (int k = 0; k < 40; ++k) {
    const SticksOf<double>& out = ActHumanOperator<double>(p, dt, {60, 50, 50, 50}, s);
    EXPECT_NEAR(out[0], k >= 15 ? 60.0 : 50.0, 1e-9) << k;
  }
  // A fractional delay (0.155 s = 15.5 steps) interpolates between the two stored steps.
  ResetHumanOperator<double>({0, 0, 0, 0}, s);
  const HumanOperatorParameters q = Pure(0.155);
  for (int k = 0; k < 30; ++k) {
    const double out = ActHumanOperator<double>(q, dt, {static_cast<double>(k), 0, 0, 0}, s)[0];
    EXPECT_NEAR(out, std::max(0.0, k - 15.5), 1e-9) << k;
  }
}

TEST(HumanOperator, ADelayLineOfTheDelaysOwnLengthMovesTheSticksAsTheLongestOne) {
  // The ring sized by DelayLineSteps (a trial's) against the full kMaxDelaySteps ring, bit for bit,
  // over a command that changes every step, for delays from none to 0.5 s at 10 ms and 1 ms steps.
  HumanOperatorParameters p;
  for (const double dt : {0.01, 0.001})
    for (const double delay : {0.0, 0.004, 0.15, 0.155, 0.5}) {
      p.delay_s = delay;
      HumanOperatorState<double> sized, longest;
      ResetHumanOperator<double>({40, 50, 60, 70}, sized, DelayLineSteps(delay, dt));
      ResetHumanOperator<double>({40, 50, 60, 70}, longest);
      EXPECT_LT(sized.commands.size(), longest.commands.size());
      for (int k = 0; k < 1200; ++k) {
        const SticksOf<double> command{50 + 20 * std::sin(0.05 * k), 50 + 10 * std::cos(0.03 * k), 55.0 + (k % 7), 45.0 - (k % 5)};
        const SticksOf<double> a = ActHumanOperator(p, dt, command, sized), b = ActHumanOperator(p, dt, command, longest);
        ASSERT_EQ(a, b) << "dt " << dt << " delay " << delay << " step " << k;
      }
    }
}

TEST(HumanOperator, LagIsFirstOrderAndRateLimitAndStopsHold) {
  const double dt = 0.001;
  HumanOperatorParameters p = Pure(0.0);
  p.neuromuscular_lag_s = 0.1;
  HumanOperatorState<double> s;
  ResetHumanOperator<double>({0, 0, 0, 0}, s);
  double out = 0;
  for (int k = 0; k < 100; ++k) out = ActHumanOperator<double>(p, dt, {10, 0, 0, 0}, s)[0];
  EXPECT_NEAR(out, 10.0 * (1 - std::exp(-1.0)), 1e-9);  // one time constant: 63.2 %
  // Rate limit: 20 %/s moves at most 0.02 % a step; the stops keep the sticks in 0..100 %.
  p = Pure(0.0);
  p.rate_limit_pct_per_s = {20, 20, 20, 20};
  ResetHumanOperator<double>({99, 1, 50, 50}, s);
  for (int k = 0; k < 1000; ++k) {
    const SticksOf<double> before = s.sticks;
    const SticksOf<double>& now = ActHumanOperator<double>(p, dt, {150, -50, 80, 50}, s);
    for (int i = 0; i < 4; ++i) EXPECT_LE(std::abs(now[i] - before[i]), 20 * dt + 1e-12);
  }
  EXPECT_EQ(s.sticks[0], 100.0);
  EXPECT_EQ(s.sticks[1], 0.0);
  EXPECT_NEAR(s.sticks[2], 50 + 20 * 1.0, 1e-9);
}

TEST(HumanOperator, PackLanesMoveExactlyLikeDoubles) {
  using Pack = simd::Pack<4>;
  const HumanOperatorParameters p;  // defaults: delay, lag, rate limits
  const double dt = 0.01;
  HumanOperatorState<Pack> packed;
  HumanOperatorState<double> lanes[4];
  SticksOf<Pack> start;
  for (int i = 0; i < 4; ++i)
    for (int lane = 0; lane < 4; ++lane) start[i].v[lane] = 10.0 * lane + i;
  ResetHumanOperator(start, packed);
  for (int lane = 0; lane < 4; ++lane) ResetHumanOperator<double>({10.0 * lane, 10.0 * lane + 1, 10.0 * lane + 2, 10.0 * lane + 3}, lanes[lane]);
  for (int k = 0; k < 200; ++k) {
    SticksOf<Pack> command;
    for (int i = 0; i < 4; ++i)
      for (int lane = 0; lane < 4; ++lane) command[i].v[lane] = 50 + 60 * std::sin(0.05 * k * (lane + 1) + i);
    const SticksOf<Pack>& out = ActHumanOperator(p, dt, command, packed);
    for (int lane = 0; lane < 4; ++lane) {
      SticksOf<double> c;
      for (int i = 0; i < 4; ++i) c[i] = command[i].v[lane];
      const SticksOf<double>& expected = ActHumanOperator(p, dt, c, lanes[lane]);
      for (int i = 0; i < 4; ++i) ASSERT_EQ(out[i].v[lane], expected[i]) << "step " << k << " lane " << lane;
    }
  }
}

}  // namespace
}  // namespace deckwake::pilot
