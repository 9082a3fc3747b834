#include "engine/airwake/airwake_model.h"

#include <algorithm>
#include <cmath>

#include "engine/core/demand.h"
#include "engine/core/interpolation.h"
#include "engine/core/units.h"
#include "engine/core/vector_math.h"

namespace deckwake::airwake {
namespace {

Vec3d Mirror(const Vec3d& v) { return {v.x, -v.y, v.z}; }

}  // namespace

AirwakeModel::AirwakeModel(const ShipDatabase& database) : db_(database), domain_(database, database.directory) {}

WakeState AirwakeModel::Resolve(const WindCondition& condition, const ship::ShipPose& pose) const {
  WakeState s;
  s.condition = condition;
  s.relative = ComputeRelativeWind(condition);
  s.domain_beta_rad = s.relative.beta_rad + pose.yaw_rad;
  s.domain_phi_rad = pose.roll_rad;
  s.answer = domain_.Evaluate(units::MpsToKnots(s.relative.speed_mps), units::RadToDeg(s.domain_beta_rad),
                              units::RadToDeg(s.domain_phi_rad));
  return s;
}

double AirwakeModel::ShipShare(const Vec3d& p_S) const {
  const Vec3d lo = db_.grid.lower_corner(), hi = db_.grid.upper_corner();
  double keep = 1.0;
  for (int i = 0; i < 3; ++i) {
    const Face& lower = db_.faces[2 * i];      // aft, port, top (z is down: top is the smallest z)
    const Face& upper = db_.faces[2 * i + 1];  // forward, starboard, bottom
    double s = 0.0;
    if (p_S[i] < lo[i] && !lower.held) s = (lo[i] - p_S[i]) / lower.transition_m;
    if (p_S[i] > hi[i] && !upper.held) s = (p_S[i] - hi[i]) / upper.transition_m;
    keep *= 1.0 - SmoothStep(s);
  }
  return keep;
}

PointStencil AirwakeModel::Stencil(const Vec3d& p_S) const { return StencilNear(p_S, nullptr); }

PointStencil AirwakeModel::Stencil(const Vec3d& p_S, const StencilCells& near) const { return StencilNear(p_S, &near); }

PointStencil AirwakeModel::StencilNear(const Vec3d& p_S, const StencilCells* near) const {
  PointStencil st;
  const Vec3d lo = db_.grid.lower_corner(), hi = db_.grid.upper_corner();
  const Vec3d points[2] = {p_S, Mirror(p_S)};
  for (int m = 0; m < 2; ++m) {
    Vec3d clamped = points[m];
    for (int i = 0; i < 3; ++i) clamped[i] = std::clamp(clamped[i], lo[i], hi[i]);
    st.cell[m] = near ? db_.grid.Weights(clamped, (*near)[m]) : db_.grid.Weights(clamped);
    st.ship_share[m] = ShipShare(points[m]);
  }
  return st;
}

MeanSample AirwakeModel::Mean(const WakeState& state, const Vec3d& p_S, const ship::ShipPose& pose) const {
  return Mean(state, p_S, Stencil(p_S), pose);
}

MeanSample AirwakeModel::Mean(const WakeState& state, const Vec3d& p_S, const PointStencil& stencil,
                              const ship::ShipPose& pose) const {
  MeanSample out;
  Vec3d delta{};
  bool inside_any = false;
  for (int k = 0; k < state.answer.count; ++k) {
    const ConfigurationWeight& cw = state.answer.weights[k];
    const int m = cw.mirrored ? 1 : 0;
    const double share = stencil.ship_share[m];
    if (share == 0.0) continue;
    inside_any = true;
    const Configuration& config = db_.configurations[cw.configuration];
    Vec3d d = stencil.cell[m].Interpolate([&](std::size_t node) { return config.ship_effect_S[node]; });
    if (cw.mirrored) d = Mirror(d);
    delta += (cw.weight * share) * d;
  }
  out.ship_effect_S = delta;
  out.height_m = pose.HeightAboveSea(p_S);
  const double f = db_.boundary_layer.SpeedRatio(out.height_m);
  const Vec3d free_W = f * state.relative.wind_W - state.relative.ship_W;
  out.va_S = state.relative.speed_mps * delta + pose.R_WS.Transpose() * free_W;
  out.domain = inside_any ? state.answer.domain : Domain::kBoundaryLayerOnly;
  return out;
}

AirwakeModel::Band AirwakeModel::TabulatedBand(const WakeState& state) const {
  Band band;
  for (int k = 0; k < state.answer.count; ++k) {
    const Configuration& c = db_.configurations[state.answer.weights[k].configuration];
    const double scale = state.relative.speed_mps / units::KnotsToMps(c.wind_kt);
    band.high_hz = std::max(band.high_hz, c.psd.frequency_hz.back() * scale);
    const double low = c.psd.frequency_hz.front() * scale;
    band.low_hz = band.low_hz == 0 ? low : std::min(band.low_hz, low);
  }
  return band;
}

AtmosphereSpectrum AirwakeModel::AtmosphereAt(const WakeState& state, double height_m) const {
  const BoundaryLayerRow bl = db_.boundary_layer.At(height_m);
  // The local air velocity at this height sets both the convection speed and the along-wind axis
  // (seen from the ship's bow, which the yaw turns).
  const Vec3d air_W = bl.speed_ratio * state.relative.wind_W - state.relative.ship_W;
  const double yaw_rad = state.domain_beta_rad - state.relative.beta_rad;
  const double local_beta_rad = math::Atan2(air_W.y, -air_W.x) + yaw_rad;
  return AtmosphereSpectrum(bl, state.condition.wind_mps, math::Hypot(air_W.x, air_W.y), local_beta_rad);
}

void AirwakeModel::AtmospherePsd(const WakeState& state, double height_m, double frequency_hz, double psd_S[3]) const {
  AtmosphereAt(state, height_m).At(frequency_hz, psd_S);
}

void AirwakeModel::Psd(const WakeState& state, const Vec3d& p_S, const PointStencil& stencil, const ship::ShipPose& pose,
                       std::span<const double> frequency_hz, std::span<double> psd_u, std::span<double> psd_v,
                       std::span<double> psd_w) const {
  const std::span<double> out[3] = {psd_u, psd_v, psd_w};
  AccumulatePsd(state, p_S, stencil, pose, frequency_hz, out, 0, 3);
}

void AirwakeModel::PsdComponent(const WakeState& state, const Vec3d& p_S, const PointStencil& stencil,
                                const ship::ShipPose& pose, int component, std::span<const double> frequency_hz,
                                std::span<double> psd) const {
  DECKWAKE_DEMAND(component >= 0 && component < 3);
  std::span<double> out[3];
  out[component] = psd;
  AccumulatePsd(state, p_S, stencil, pose, frequency_hz, out, component, component + 1);
}

namespace {

// A synthesis frequency located on a configuration's frequency axis.
struct Located {
  std::size_t term;
  AxisPosition position;
};
// Per-thread work arrays of AccumulatePsd: they grow to the largest term count once, then the
// accumulation allocates nothing.
struct PsdScratch {
  std::vector<Located> located;
  std::vector<double> sum;
};
thread_local PsdScratch scratch;

}  // namespace

void AirwakeModel::AccumulatePsd(const WakeState& state, const Vec3d& p_S, const PointStencil& stencil,
                                 const ship::ShipPose& pose, std::span<const double> frequency_hz,
                                 const std::span<double> (&out)[3], int first_component, int end_component) const {
  for (int i = first_component; i < end_component; ++i) {
    DECKWAKE_DEMAND(out[i].size() == frequency_hz.size());
    std::fill(out[i].begin(), out[i].end(), 0.0);
  }
  const double speed = state.relative.speed_mps;
  const double ship_share_total = VisitShipContributions(db_, state, stencil, [&](double weight, const Configuration& config, std::uint32_t,
                                                                                 int m, double share) {
    const double v_c = units::KnotsToMps(config.wind_kt);
    const double scale = weight * share * speed * v_c;
    const CellWeights& cell = stencil.cell[m];
    const std::vector<double>& f_axis = config.psd.frequency_hz;
    // Strouhal similarity: the configuration's normalised PSD at the frequency of equal f L / V.
    // Outside the tabulated band there is nothing measured, so nothing is added. The frequencies
    // are located once for every component and node, walking up the axis while they increase (the
    // synthesis frequencies do): the same cell and fraction as LocateOnAxis, without its search.
    std::vector<Located>& located = scratch.located;
    located.clear();
    std::size_t walk = 0;
    double previous = -1;
    for (std::size_t j = 0; j < frequency_hz.size(); ++j) {
      const double f_c = frequency_hz[j] * v_c / speed;
      if (f_c < f_axis.front() || f_c > f_axis.back()) continue;
      if (f_c < previous) walk = 0;
      previous = f_c;
      AxisPosition pos;
      if (!(f_c > f_axis.front())) {
        pos = {0, 0.0};
      } else if (f_c >= f_axis.back()) {
        pos = {f_axis.size() - 2, 1.0};
      } else {
        while (f_axis[walk + 1] <= f_c) ++walk;  // the last point at or below f_c, as upper_bound - 1
        pos = {walk, (f_c - f_axis[walk]) / (f_axis[walk + 1] - f_axis[walk])};
      }
      located.push_back({j, pos});
    }
    // Node by node over the located frequencies: each frequency's sum over the eight nodes is
    // formed in the same order as CellWeights::Interpolate, so the result is the same to the bit.
    std::vector<double>& sum = scratch.sum;
    for (int i = first_component; i < end_component; ++i) {
      sum.assign(located.size(), 0.0);
      for (int n = 0; n < 8; ++n) {
        const double w = cell.weight[n];
        const double* row = config.psd.Row(cell.node[n], i);
        for (std::size_t k = 0; k < located.size(); ++k) {
          const AxisPosition& pos = located[k].position;
          sum[k] += w * (row[pos.cell] + pos.fraction * (row[pos.cell + 1] - row[pos.cell]));
        }
      }
      for (std::size_t k = 0; k < located.size(); ++k) out[i][located[k].term] += scale * sum[k];
    }
  });
  // The rest of the weight is the undisturbed atmosphere (outside the grid, in the transition, or
  // where the rules give the ship less than a full share).
  const double atmosphere_share = 1.0 - ship_share_total;
  if (std::abs(atmosphere_share) > 1e-12) {
    const AtmosphereSpectrum atmosphere = AtmosphereAt(state, pose.HeightAboveSea(p_S));
    for (std::size_t j = 0; j < frequency_hz.size(); ++j) {
      double atm[3];
      atmosphere.At(frequency_hz[j], atm, first_component, end_component);
      for (int i = first_component; i < end_component; ++i) out[i][j] += atmosphere_share * atm[i];
    }
  }
  // Extrapolation may push a combination below zero; a PSD cannot be negative.
  for (int i = first_component; i < end_component; ++i)
    for (double& v : out[i]) v = std::max(v, 0.0);
}

}  // namespace deckwake::airwake
