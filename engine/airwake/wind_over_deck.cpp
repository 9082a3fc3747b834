#include "engine/airwake/wind_over_deck.h"

#include <cmath>

#include "engine/airwake/ship_database.h"
#include "engine/core/vector_math.h"

namespace deckwake::airwake {

RelativeWind ComputeRelativeWind(const WindCondition& c) {
  RelativeWind r;
  r.wind_W = c.wind_mps * AirDirectionFromSideslip(c.beta_rad);
  r.ship_W = {c.ship_speed_mps, 0.0, 0.0};
  r.relative_W = r.wind_W - r.ship_W;
  r.speed_mps = math::Hypot(r.relative_W.x, r.relative_W.y);
  // Inverse of AirDirectionFromSideslip: e = (-cos beta, sin beta). No relative wind: beta = 0.
  r.beta_rad = r.speed_mps > 0 ? math::Atan2(r.relative_W.y, -r.relative_W.x) : 0.0;
  return r;
}

WindCondition TrueWindFromRelative(double relative_speed_mps, double relative_beta_rad, double ship_speed_mps) {
  const Vec3d wind_W = relative_speed_mps * AirDirectionFromSideslip(relative_beta_rad) + Vec3d{ship_speed_mps, 0.0, 0.0};
  WindCondition c;
  c.wind_mps = math::Hypot(wind_W.x, wind_W.y);
  c.beta_rad = c.wind_mps > 0 ? math::Atan2(wind_W.y, -wind_W.x) : 0.0;
  c.ship_speed_mps = ship_speed_mps;
  return c;
}

}  // namespace deckwake::airwake
