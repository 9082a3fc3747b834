// Tests engine/pilot/pilot_remnant.h: the remnant added to a stick is white noise of intensity
// rho pi sigma^2 (sampled: variance rho pi sigma^2 / dt), sigma^2 the running variance of that
// stick's error-driven command; no error, no remnant; pack lanes add their doubles' remnant bit for bit.
#include "engine/pilot/pilot_remnant.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/pack.h"
#include "engine/random/philox_stream.h"

namespace deckwake::pilot {
namespace {

SticksOf<double> Normals(std::uint32_t step) {
  const random::NormalPair a = random::NormalsFromWords(random::PhiloxWords(7, 3, random::Stream::kPilotRemnant, 0, step));
  const random::NormalPair b = random::NormalsFromWords(random::PhiloxWords(7, 3, random::Stream::kPilotRemnant, 1, step));
  return {a.first, a.second, b.first, b.second};
}

TEST(PilotRemnant, ItsSampledVarianceIsRhoPiSigmaSquaredOverTheStep) {
  // Each stick's error-driven command a sinusoid of amplitude A_i at 1 Hz: sigma_i^2 = A_i^2 / 2 once
  // the 5 s running estimate has settled (its ripple, about 1 / (2 omega T) = 1.6 %, averages out).
  // Over N = 100000 steps the sample variance of the added noise has a relative standard error of
  // sqrt(2 / N) = 0.45 %; the bound of 3 % leaves room for the running estimate's small bias.
  const RemnantParameters p{kLevisonNoiseRatio, 5.0};
  const double dt = 0.01, amplitude[4] = {1.0, 2.0, 0.5, 4.0};
  RemnantState<double> s;
  double sum_square[4] = {};
  const int warm_up = 3000, n = 100000;
  for (int k = 0; k < warm_up + n; ++k) {
    SticksOf<double> error, command{};
    for (int i = 0; i < 4; ++i) error[i] = amplitude[i] * std::sin(2 * M_PI * k * dt + i);
    AddRemnant(p, dt, error, Normals(static_cast<std::uint32_t>(k)), s, command);
    if (k >= warm_up)
      for (int i = 0; i < 4; ++i) sum_square[i] += command[i] * command[i];
  }
  for (int i = 0; i < 4; ++i) {
    const double expected = p.noise_ratio * M_PI * (amplitude[i] * amplitude[i] / 2) / dt;
    EXPECT_NEAR(sum_square[i] / n / expected, 1.0, 0.03) << "stick " << i;
  }
}

TEST(PilotRemnant, NoErrorNoRemnant) {
  const RemnantParameters p{kLevisonNoiseRatio, 5.0};
  RemnantState<double> s;
  for (std::uint32_t k = 0; k < 1000; ++k) {
    SticksOf<double> command{10, 20, 30, 40};
    AddRemnant(p, 0.01, SticksOf<double>{}, Normals(k), s, command);
    EXPECT_EQ(command, (SticksOf<double>{10, 20, 30, 40})) << k;
  }
}

TEST(PilotRemnant, EachPackLaneAddsItsDoublesRemnant) {
  using Pack = simd::Pack<4>;
  const RemnantParameters p{0.02, 3.0};
  RemnantState<Pack> packed;
  RemnantState<double> lanes[4];
  for (std::uint32_t k = 0; k < 500; ++k) {
    SticksOf<Pack> error, normal, command;
    SticksOf<double> lane_error[4], lane_normal[4], lane_command[4];
    for (int lane = 0; lane < 4; ++lane) {
      lane_normal[lane] = Normals(k * 4 + static_cast<std::uint32_t>(lane));
      for (int i = 0; i < 4; ++i) {
        lane_error[lane][i] = std::cos(0.05 * k * (lane + 1) + i);
        lane_command[lane][i] = 50.0 + lane;
        error[i].v[lane] = lane_error[lane][i];
        normal[i].v[lane] = lane_normal[lane][i];
        command[i].v[lane] = lane_command[lane][i];
      }
    }
    AddRemnant(p, 0.01, error, normal, packed, command);
    for (int lane = 0; lane < 4; ++lane) {
      AddRemnant(p, 0.01, lane_error[lane], lane_normal[lane], lanes[lane], lane_command[lane]);
      for (int i = 0; i < 4; ++i) ASSERT_EQ(command[i].v[lane], lane_command[lane][i]) << "step " << k << " lane " << lane;
    }
  }
}

}  // namespace
}  // namespace deckwake::pilot
