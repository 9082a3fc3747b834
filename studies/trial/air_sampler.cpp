#include "studies/trial/air_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/input_error.h"
#include "engine/core/units.h"

namespace deckwake::trial {

using namespace rotorcraft;

namespace {

// [m] An upper bound on the distance between any two sampled points whatever the flapping: the
// disc points stay on a sphere of 0.75 R about the hub (element_points.h), the others are fixed.
double ElementPointSpan(const Aircraft& aircraft) {
  const std::array<Vec3d, kElementPointCount> p = ElementPointsB(aircraft);
  const double disk = 0.75 * aircraft.main_rotor.radius_m;
  auto distance = [](const Vec3d& a, const Vec3d& b) { return std::sqrt(Dot(a - b, a - b)); };
  double span = 2 * disk;
  for (int i = 0; i < kDisk0; ++i) {
    span = std::max(span, distance(p[i], p[kHubPoint]) + disk);
    for (int j = 0; j < kDisk0; ++j) span = std::max(span, distance(p[i], p[j]));
  }
  return span;
}

}  // namespace

AirSampler::AirSampler(const TrialSpec& spec, const airwake::AirwakeModel& wake, const Aircraft& aircraft)
    : spec_(spec), wake_(wake), aircraft_(aircraft) {
  condition_ = {units::KnotsToMps(spec.wind_kt), units::DegToRad(spec.beta_deg), units::KnotsToMps(spec.ship_speed_kt)};
  point_count_ = spec.coupling == Coupling::kMultiElement ? kElementPointCount : 1;
  // The mean pose, and without ship motion the pose and the wake state it resolves to, are computed
  // once (a trial asks for the pose several times a step).
  mean_pose_ = ship::ShipPose::AtRest(wake.database().geometry.deck_height_m, units::DegToRad(spec.phi_deg));
  if (spec.ship_motion.IsAbsent()) {
    fixed_pose_ = Pose(0);
    fixed_state_ = State(*fixed_pose_);
  }
  shaft_down_B_ = HubToBody(aircraft.main_rotor) * Vec3d{0, 0, 1};
  // The flight deck for the rotor's ground effect: hangar face to stern, the ship's beam wide.
  const airwake::ShipGeometry& g = wake.database().geometry;
  deck_ = {g.hangar_face_x_m - g.deck_length_m, g.hangar_face_x_m, 0.5 * g.beam_m};
  // The interval rule is there for the ship's motion (spectrum_refresh.h): on a ship at rest the
  // wake at a point fixed in S does not change, and only the point's own move brings a refresh.
  airwake::SpectrumRefreshOptions refresh = spec.spectrum_refresh;
  if (spec.ship_motion.IsStatic() && !refresh.EveryStep()) refresh.interval_s = std::numeric_limits<double>::infinity();
  refresh_.fill(airwake::SpectrumRefresh(refresh));
  if (spec.turbulence) {
    const airwake::WakeState s0 = State(Pose(0));
    turbulence::SynthesisOptions o;
    o.term_count = spec.turbulence_terms;
    o.time_step_s = spec.time_step_s;
    const double nyquist = 0.5 / spec.time_step_s;
    // The database's tabulated band (also in the free stream alone, so that away from the ship both
    // airs synthesise the same turbulence).
    const airwake::AirwakeModel::Band band = wake.TabulatedBand(wake.Resolve(condition_, Pose(0)));
    o.max_frequency_hz = band.high_hz > 0 ? std::min(nyquist, band.high_hz) : nyquist;
    o.min_frequency_hz = std::min(1.0 / spec.duration_s, 0.1 * o.max_frequency_hz);
    // Convected: one set of three channels for the most upstream point, delayed to the others.
    convected_ = spec.phase == TurbulencePhase::kConvected && point_count_ > 1;
    if (convected_) {
      // The longest delay is the largest along-flow distance between two points at the 1 m/s floor
      // of the convection speed (AddConvectedTurbulence): the history holds that, and no more.
      const std::size_t steps = static_cast<std::size_t>(spec.duration_s / spec.time_step_s) + 2;
      const double longest_delay_s = ElementPointSpan(aircraft) / 1.0;
      history_.emplace(3, std::min<std::size_t>(steps, static_cast<std::size_t>(std::ceil(longest_delay_s / spec.time_step_s)) + 3),
                       spec.time_step_s);
    }
    if (spec.phase == TurbulencePhase::kCorrelated && spec.turbulence_method != turbulence::TurbulenceMethod::kFilters)
      throw InputError("turbulence.phase", "correlated", "needs turbulence.method filters (the correlation drives the filters' noise)");
    if (spec.turbulence_method == turbulence::TurbulenceMethod::kFilters) {
      // Identical phases: every point draws on the same processes; convected: one point's processes.
      filters_.emplace(wake, s0,
                       airwake::FilterTurbulence::Options{spec.time_step_s, spec.seed, spec.trial_id, convected_ ? 1 : point_count_,
                                                          spec.phase == TurbulencePhase::kIdentical,
                                                          spec.phase == TurbulencePhase::kCorrelated && point_count_ > 1,
                                                          spec.high_frequency});
      turbulence_.resize(3);
      return;
    }
    std::vector<std::uint32_t> slots;
    for (int p = 0; p < (convected_ ? 1 : point_count_); ++p)
      for (std::uint32_t c = 0; c < 3; ++c)
        slots.push_back(spec.phase == TurbulencePhase::kIndependent ? static_cast<std::uint32_t>(p * 3) + c : c);
    synth_.emplace(o, spec.seed, spec.trial_id, slots);
    psd_.resize(o.term_count);
    turbulence_.resize(slots.size());
  }
}

airwake::WakeState AirSampler::Resolve(const ship::ShipPose& pose) const {
  airwake::WakeState state = wake_.Resolve(condition_, pose);
  if (spec_.air == AirSource::kFreeStream) {
    state.answer.count = 0;
    state.answer.domain = airwake::Domain::kBoundaryLayerOnly;
  }
  return state;
}

AirAtElements<double> AirSampler::MeanAir(double t, const Vec3d& p_WB_W, const frames::Rotation<double>& R_WB, double omega,
                                          const double flap[3]) const {
  const SampledMean m = SampleMean(t, p_WB_W, R_WB, flap);
  return Assemble(m, R_WB, omega);
}

AirAtElements<double> AirSampler::Step(double t, const Vec3d& p_WB_W, const Vec3d& v_WB_W, const frames::Rotation<double>& R_WB,
                                       double omega, const double flap[3], Vec3d* mean_air_W, airwake::Domain* domain) {
  SampledMean m = SampleMean(t, p_WB_W, R_WB, flap, has_last_cells_ ? &last_cells_ : nullptr);
  for (int p = 0; p < point_count_; ++p) last_cells_[p] = {m.stencil[p].cell[0].cell, m.stencil[p].cell[1].cell};
  has_last_cells_ = true;
  if (mean_air_W) *mean_air_W = m.air_W[0];
  if (domain) *domain = m.domain;
  if (spec_.turbulence) {
    if (convected_) AddConvectedTurbulence(v_WB_W, R_WB, m);
    else AddTurbulence(m);
  }
  rotor_height_deck_m_ = m.rotor_height_deck_m;
  return Assemble(m, R_WB, omega);
}

AirSampler::SampledMean AirSampler::SampleMean(double t, const Vec3d& p_WB_W, const frames::Rotation<double>& R_WB, const double flap[3],
                                               const std::array<airwake::AirwakeModel::StencilCells, kElementPointCount>* near) const {
  SampledMean m;
  m.t_s = t;
  m.points_B = ElementPointsB(aircraft_, flap);
  m.pose = Pose(t);
  m.state = State(m.pose);  // quasi-static bank
  const Vec3d origin_W = ShipOrigin_W(t, m.pose);
  const frames::Rotation<double> R_SW = m.pose.R_WS.Transpose();
  for (int p = 0; p < point_count_; ++p) {
    const Vec3d point_B = point_count_ == 1 ? Vec3d{} : m.points_B[p];
    m.p_S[p] = R_SW * (p_WB_W + R_WB * point_B - origin_W);
    m.stencil[p] = near ? wake_.Stencil(m.p_S[p], (*near)[p]) : wake_.Stencil(m.p_S[p]);
    const airwake::MeanSample mean = wake_.Mean(m.state, m.p_S[p], m.stencil[p], m.pose);
    m.air_W[p] = m.pose.R_WS * mean.va_S + ShipVelocity_W();
    if (p == 0) m.domain = mean.domain;
  }
  // The rotor over the deck (ground_effect.h): the hub's height above the deck plane and the sea,
  // and the part of the disc over the deck, all moving with the deck.
  const Vec3d hub_W = p_WB_W + R_WB * aircraft_.main_rotor.hub_position_m;
  const Vec3d hub_S = R_SW * (hub_W - origin_W);
  const double radius = aircraft_.main_rotor.radius_m;
  m.rotor_height_deck_m = -hub_S.z;
  m.ground_effect = rotorcraft::GroundEffectImageTerm(m.rotor_height_deck_m, -hub_W.z,
                                                      rotorcraft::DeckCoverFraction(hub_S.x, hub_S.y, radius, deck_), radius);
  return m;
}

void AirSampler::AddTurbulence(SampledMean& m) {
  if (filters_) {
    std::array<Vec3d, kElementPointCount> fluctuation_S;
    const auto n = static_cast<std::size_t>(point_count_);
    filters_->Step(m.state, std::span<const Vec3d>(m.p_S.data(), n), std::span<const airwake::PointStencil>(m.stencil.data(), n), m.pose,
                   std::span<Vec3d>(fluctuation_S.data(), n));
    for (int p = 0; p < point_count_; ++p) m.air_W[p] += m.pose.R_WS * fluctuation_S[p];
    return;
  }
  for (int p = 0; p < point_count_; ++p) {
    if (!SpectrumDue(p, m)) continue;
    for (int c = 0; c < 3; ++c) {
      wake_.PsdComponent(m.state, m.p_S[p], m.stencil[p], m.pose, c, synth_->frequency_hz(p * 3 + c), psd_);
      synth_->SetPsd(p * 3 + c, psd_);
    }
  }
  synth_->Step(turbulence_);
  for (int p = 0; p < point_count_; ++p)
    m.air_W[p] += m.pose.R_WS * Vec3d{turbulence_[p * 3], turbulence_[p * 3 + 1], turbulence_[p * 3 + 2]};
}

void AirSampler::AddConvectedTurbulence(const Vec3d& v_WB_W, const frames::Rotation<double>& R_WB, SampledMean& m) {
  const Vec3d relative = m.air_W[kHubPoint] - v_WB_W;
  const double speed = std::max(std::sqrt(Dot(relative, relative)), 1.0);
  const Vec3d along = (1.0 / speed) * relative;
  double s[kElementPointCount];
  int upstream = 0;
  for (int p = 0; p < point_count_; ++p) {
    s[p] = Dot(R_WB * m.points_B[p], along);
    if (s[p] < s[upstream]) upstream = p;
  }
  if (filters_) {
    // The upstream point's filter turbulence, delayed to the others and scaled by target variances.
    for (int p = 0; p < point_count_; ++p) {
      const Vec3d v = filters_->TargetVariance(m.state, m.p_S[p], m.stencil[p], m.pose);
      for (int c = 0; c < 3; ++c) variance_[p][c] = v[c];
    }
    Vec3d upstream_S[1];
    filters_->Step(m.state, {&m.p_S[upstream], 1}, {&m.stencil[upstream], 1}, m.pose, upstream_S);
    for (int c = 0; c < 3; ++c) turbulence_[c] = upstream_S[0][c];
  } else {
    // The synthesiser follows the upstream point: a new one is evaluated now.
    if (upstream != upstream_) refresh_[upstream].Reset();
    upstream_ = upstream;
    for (int p = 0; p < point_count_; ++p) {
      if (!SpectrumDue(p, m)) continue;
      for (int c = 0; c < 3; ++c) {
        wake_.PsdComponent(m.state, m.p_S[p], m.stencil[p], m.pose, c, synth_->frequency_hz(c), psd_);
        double v = 0;
        for (std::size_t k = 0; k < psd_.size(); ++k) v += psd_[k] * synth_->bandwidth_hz()[k];
        variance_[p][c] = v;
        if (p == upstream) synth_->SetPsd(c, psd_);
      }
    }
    synth_->Step(turbulence_);
  }
  history_->Push(turbulence_.data());
  for (int p = 0; p < point_count_; ++p) {
    const double delay_s = (s[p] - s[upstream]) / speed;
    Vec3d fluctuation;
    for (int c = 0; c < 3; ++c) {
      const double scale = variance_[upstream][c] > 0 ? std::sqrt(variance_[p][c] / variance_[upstream][c]) : 0.0;
      fluctuation[c] = scale * history_->Read(c, delay_s);
    }
    m.air_W[p] += m.pose.R_WS * fluctuation;
  }
}

std::optional<std::size_t> AirSampler::HeapBytes() const {
  if (filters_) return std::nullopt;
  std::size_t bytes = (psd_.capacity() + turbulence_.capacity()) * sizeof(double);
  if (synth_) bytes += synth_->HeapBytes();
  if (history_) bytes += history_->HeapBytes();
  return bytes;
}

bool AirSampler::SpectrumDue(int p, const SampledMean& m) {
  // The point's stencil has located its cell and its mirror's (both clamped into the grid, as
  // SpectrumRefresh::Locate does): the rule reuses them.
  const airwake::RectilinearGrid& grid = wake_.database().grid;
  const airwake::PointStencil& st = m.stencil[p];
  return refresh_[static_cast<std::size_t>(p)].Due(m.p_S[p], m.t_s, airwake::SpectrumRefresh::Of(grid, st.cell[0].cell),
                                                   airwake::SpectrumRefresh::Of(grid, st.cell[1].cell));
}

AirAtElements<double> AirSampler::Assemble(const SampledMean& m, const frames::Rotation<double>& R_WB, double omega) const {
  const std::array<Vec3d, kElementPointCount>& air_W = m.air_W;
  AirAtElements<double> a = AirAtElements<double>::Uniform(air_W[0]);
  a.ground_effect = m.ground_effect;
  if (point_count_ == 1) return a;
  a.fuselage_W = air_W[kFuselagePoint];
  a.horizontal_stabiliser_W = air_W[kStabiliserPoint];
  a.fin_W = air_W[kFinPoint];
  a.tail_rotor_W = air_W[kTailRotorPoint];
  a.main_rotor_hub_W = air_W[kHubPoint];
  // Disc-normal air velocities (positive down along the shaft) -> inflow perturbation.
  const Vec3d shaft_down_W = R_WB * shaft_down_B_;
  double w_disk[4];
  for (int k = 0; k < 4; ++k) w_disk[k] = Dot(air_W[kDisk0 + k], shaft_down_W);
  const std::array<double, 3> v_sh =
      RotorInflowPerturbation(Dot(air_W[kHubPoint], shaft_down_W), w_disk, omega * aircraft_.main_rotor.radius_m);
  for (int i = 0; i < 3; ++i) a.rotor_inflow_perturbation[i] = v_sh[i];
  return a;
}


}  // namespace deckwake::trial
