// Tests engine/pilot/pilot_gains.h's look-up of the gain schedule over the relative wind: on a ray's
// points it returns that point's value; between rays and speeds it is bilinear in (speed, azimuth);
// nothing jumps where the azimuth wraps through 360 deg, where it crosses a ray, or as the speed
// goes to hover from any direction; beyond the last speed the values hold; a one-ray schedule is a
// table on speed alone; pack lanes in different cells give their doubles bit for bit; a ceres::Jet
// carries the interpolation's derivative.
#include "engine/pilot/pilot_gains.h"

#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <cmath>

#include "engine/core/pack.h"
#include "engine/core/units.h"

namespace deckwake::pilot {
namespace {

constexpr int kRays = 4;  // every 90 deg
const std::vector<double> kSpeeds{0.0, 5.0, 20.0};

// Value 0 of ray r at speed point s: 1 in hover (shared), 10 r + s elsewhere; value 1 doubles it.
PilotGainSchedule FourRays() {
  PilotGainSchedule g;
  g.airspeed_mps = kSpeeds;
  g.azimuth_count = kRays;
  for (std::vector<double>& v : g.values) v.assign(kRays * kSpeeds.size(), 0.0);
  for (int r = 0; r < kRays; ++r)
    for (std::size_t s = 0; s < kSpeeds.size(); ++s) {
      const double v = s == 0 ? 1.0 : 10.0 * r + static_cast<double>(s);
      g.values[0][r * kSpeeds.size() + s] = v;
      g.values[1][r * kSpeeds.size() + s] = 2 * v;
    }
  return g;
}

double At(const PilotGainSchedule& g, double speed_mps, double azimuth_deg, int index = 0) {
  const double a = units::DegToRad(azimuth_deg);
  return GainScheduleLookup<double>(g, speed_mps * std::cos(a), speed_mps * std::sin(a))(index);
}

TEST(GainScheduleLookup, OnARaysPointsGivesThatPointsValue) {
  const PilotGainSchedule g = FourRays();
  for (int r = 0; r < kRays; ++r)
    for (std::size_t s = 1; s < kSpeeds.size(); ++s) {
      EXPECT_NEAR(At(g, kSpeeds[s], 90.0 * r), 10.0 * r + static_cast<double>(s), 1e-12) << "ray " << r << " point " << s;
      EXPECT_NEAR(At(g, kSpeeds[s], 90.0 * r, 1), 2 * (10.0 * r + static_cast<double>(s)), 1e-12);
    }
  EXPECT_EQ(At(g, 0.0, 0.0), 1.0);
}

TEST(GainScheduleLookup, IsBilinearInSpeedAndAzimuth) {
  const PilotGainSchedule g = FourRays();
  // 12.5 m/s (halfway from point 1 to 2) at 30 deg (a third of the way from ray 0 to ray 1).
  const double ray0 = 1.5, ray1 = 11.5;
  EXPECT_NEAR(At(g, 12.5, 30.0), ray0 + (ray1 - ray0) / 3.0, 1e-12);
  // Between ray 3 (270 deg) and ray 0 (360 deg): the azimuth is periodic.
  EXPECT_NEAR(At(g, 20.0, 315.0), 0.5 * (32.0 + 2.0), 1e-12);
  EXPECT_NEAR(At(g, 20.0, -45.0), 0.5 * (32.0 + 2.0), 1e-12);
  // Below the first ring the azimuth's weight fades with the speed: at 2.5 m/s halfway to hover.
  EXPECT_NEAR(At(g, 2.5, 180.0), 0.5 * (1.0 + 21.0), 1e-12);
}

TEST(GainScheduleLookup, NothingJumpsAcrossRaysTheWrapOrIntoHover) {
  const PilotGainSchedule g = FourRays();
  const double tiny = 1e-9;
  for (double speed : {3.0, 5.0, 11.0, 20.0, 30.0}) {
    SCOPED_TRACE(speed);
    EXPECT_NEAR(At(g, speed, 360.0 - tiny), At(g, speed, tiny), 1e-6);  // the wrap
    for (int r = 1; r < kRays; ++r) EXPECT_NEAR(At(g, speed, 90.0 * r - tiny), At(g, speed, 90.0 * r + tiny), 1e-6);
  }
  for (double azimuth = 0; azimuth < 360; azimuth += 17) EXPECT_NEAR(At(g, 1e-9, azimuth), 1.0, 1e-6) << azimuth;
  // Beyond the last speed point the values hold.
  EXPECT_EQ(At(g, 40.0, 90.0), At(g, 20.0, 90.0));
}

TEST(GainScheduleLookup, OneRayIsATableOnSpeedAlone) {
  PilotGainSchedule g;
  g.airspeed_mps = {0.0, 10.0};
  g.values[0] = {2.0, 4.0};
  for (double azimuth : {0.0, 90.0, 180.0, 250.0}) EXPECT_NEAR(At(g, 5.0, azimuth), 3.0, 1e-12) << azimuth;
}

TEST(GainScheduleLookup, EachPackLaneIsItsDoubleLookup) {
  using Pack = simd::Pack<4>;
  const PilotGainSchedule g = FourRays();
  const double forward[4] = {3.0, -12.0, 0.0, 14.0}, right[4] = {1.0, 4.0, -8.0, -0.5};
  Pack f, r;
  for (int i = 0; i < 4; ++i) f.v[i] = forward[i], r.v[i] = right[i];
  const Pack packed = GainScheduleLookup<Pack>(g, f, r)(1);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(packed.v[i], GainScheduleLookup<double>(g, forward[i], right[i])(1)) << "lane " << i;
}

TEST(GainScheduleLookup, AJetCarriesTheInterpolationsDerivative) {
  using Jet = ceres::Jet<double, 1>;
  const PilotGainSchedule g = FourRays();
  // d/d(forward) at 12.5 m/s straight ahead: ray 0 only, slope (2 - 1) / 15 per m/s.
  const Jet forward(12.5, 0), right(0.0);
  EXPECT_NEAR(GainScheduleLookup<Jet>(g, forward, right)(0).v[0], 1.0 / 15.0, 1e-12);
  // d/d(right) there: toward ray 1 at (dazimuth/dright = 1 / 12.5 rad per m/s) x (11.5 - 1.5) per (pi/2).
  const Jet forward2(12.5), right2(0.0, 0);
  EXPECT_NEAR(GainScheduleLookup<Jet>(g, forward2, right2)(0).v[0], 10.0 / (units::kPi / 2) / 12.5, 1e-9);
}

}  // namespace
}  // namespace deckwake::pilot
