#include "engine/airwake/filter_turbulence.h"

#include "engine/airwake/grid_mapping.h"

#include <algorithm>
#include <cmath>

#include "engine/core/demand.h"
#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "engine/turbulence/von_karman_filter.h"

namespace deckwake::airwake {
namespace {

constexpr std::uint32_t kAtmosphereForms = 5;  ///< u: long, trans; v: long, trans; w: trans
constexpr std::uint32_t kCorrectionKeys = 3;   ///< the high-frequency correction's u, v, w
constexpr std::uint32_t kExtraKeys = kAtmosphereForms + kCorrectionKeys;  ///< keys after the wake's
constexpr std::uint32_t kStationarySlotBit = 0x80000000u;
constexpr const char* kComponentNames[3] = {"u", "v", "w"};

}  // namespace

FilterTurbulence::FilterTurbulence(const AirwakeModel& model, const WakeState& state, const Options& options)
    : model_(model), options_(options) {
  const ShipDatabase& db = model.database();
  for (int k = 0; k < state.answer.count; ++k) {
    const Configuration& c = db.configurations[state.answer.weights[k].configuration];
    if (!c.filters)
      throw InputError("--turbulence filters", c.name,
                       "configuration has no spectral filters: fit the database first (deckwake db fit " + db.directory + " --out DIR)");
  }
  DECKWAKE_DEMAND(!(options.correlated && options.identical_phases));
  DECKWAKE_DEMAND_MSG(!options.correlated || options.point_count <= 16, "correlated turbulence supports at most 16 points");
  if (options.correlated)
    for (int k = 0; k < state.answer.count; ++k) {
      const Configuration& c = db.configurations[state.answer.weights[k].configuration];
      if (!c.correlation)
        throw InputError("turbulence phase correlated", c.name,
                         "configuration has no spatial correlation model: import time histories (deckwake import) to measure one");
    }
  std::uint32_t key = 0;
  for (std::uint32_t ci = 0; ci < db.configurations.size(); ++ci) {
    const Configuration& c = db.configurations[ci];
    config_offset_.push_back(key);
    const std::size_t filters = c.filters ? c.filters->filters.size() : 0;
    key += 2u * static_cast<std::uint32_t>(filters);  // plain and mirrored
    if (!options.correlated) continue;
    // Each filter's component: the component of the nodes that use it (groups never mix components).
    std::vector<int> component(filters, 0);
    if (c.filters)
      for (std::size_t k = 0; k < c.filters->node.size(); ++k) component[c.filters->node[k].filter] = static_cast<int>(k % 3);
    for (std::size_t f = 0; f < filters; ++f)
      for (int m = 0; m < 2; ++m) key_configuration_.push_back(ci), key_component_.push_back(component[f]);
  }
  wake_keys_ = key;
  key_active_.assign(wake_keys_, 0);
  active_keys_.reserve(wake_keys_);
  positions_S_.resize(static_cast<std::size_t>(options.point_count));
  DECKWAKE_DEMAND_MSG(wake_keys_ + kExtraKeys < (1u << 19), "too many filters for the Philox slot layout");
  const int point_slots = options.identical_phases ? 1 : options.point_count;
  DECKWAKE_DEMAND(point_slots >= 1 && point_slots < (1 << 11));
  index_.assign(static_cast<std::size_t>(point_slots) * (wake_keys_ + kExtraKeys), -1);
  // Room for every process a trial could plausibly use, so that Step() does not allocate.
  processes_.reserve(std::min<std::size_t>(index_.size(), 4096));
}

template <typename MakeFilter>
FilterTurbulence::Process& FilterTurbulence::Use(int point_slot, std::uint32_t key, const MakeFilter& make_filter) {
  int& index = index_[static_cast<std::size_t>(point_slot) * (wake_keys_ + kExtraKeys) + key];
  if (index < 0) {
    Process p;
    p.filter = make_filter();
    p.slot = (static_cast<std::uint32_t>(point_slot) << 20) | key;
    p.variance = turbulence::OutputVariance(p.filter);
    double z[turbulence::kMaxFilterOrder];
    turbulence::FilterNormals(options_.seed, options_.trial_id, p.slot | kStationarySlotBit, step_, p.filter.order, z);
    turbulence::StationaryState(p.filter, z, p.state);
    p.output = turbulence::FilterOutput(p.filter, p.state);
    index = static_cast<int>(processes_.size());
    processes_.push_back(p);
    if (options_.correlated && key < wake_keys_ && !key_active_[key]) {
      key_active_[key] = 1;
      active_keys_.push_back(key);
    }
  }
  return processes_[static_cast<std::size_t>(index)];
}

int FilterTurbulence::GatherTerms(const WakeState& state, const Vec3d& p_S, const PointStencil& stencil, const ship::ShipPose& pose,
                                   int point_slot, int i, bool activate, bool retune, Term (&terms)[kMaxTerms]) {
  const ShipDatabase& db = model_.database();
  const double speed = state.relative.speed_mps;
  int count = 0;
  // Terms of the same process merge (nodes sharing a filter); variance-only terms merge by key too.
  std::uint32_t keys[kMaxTerms];
  auto add = [&](std::uint32_t key, int process, double weight, double variance) {
    for (int t = 0; t < count; ++t)
      if (keys[t] == key) {
        terms[t].weight += weight;
        return;
      }
    DECKWAKE_DEMAND(count < kMaxTerms);
    keys[count] = key;
    terms[count++] = {process, weight, variance};
  };
  const double ship_share_total = VisitShipContributions(db, state, stencil, [&](double configuration_weight, const Configuration& config,
                                                                                std::uint32_t configuration, int m, double share) {
    // The configurations answering can change during a trial (ship yaw and roll): each is checked when used.
    if (!config.filters)
      throw InputError("--turbulence filters", config.name,
                       "configuration has no spectral filters: fit the database first (deckwake db fit " + db.directory + " --out DIR)");
    if (options_.correlated && !config.correlation)
      throw InputError("turbulence phase correlated", config.name,
                       "configuration has no spatial correlation model: import time histories (deckwake import) to measure one");
    const FilterTable& table = *config.filters;
    const double v_c = units::KnotsToMps(config.wind_kt);
    const CellWeights& cell = stencil.cell[m];
    for (int n = 0; n < 8; ++n) {
      if (cell.weight[n] == 0.0) continue;
      const NodeFilter& nf = table.At(cell.node[n], i);
      if (!nf.passed)
        throw InputError(table.path + ": node " + DescribeNode(db.grid, db.data_axes, cell.node[n]) + " component " + kComponentNames[i] +
                             " (S axes)",
                         nf.failure, "its fit failed, so its filter is not used; refit the database, or use the sum of cosines "
                         "(--turbulence cosines; a trial's or study's turbulence method \"cosines\")");
      const std::uint32_t key = config_offset_[configuration] + 2u * nf.filter + static_cast<std::uint32_t>(m);
      const double weight = configuration_weight * share * cell.weight[n] * nf.gain * nf.gain;
      // Strouhal similarity: time compressed by V / V_c, output scaled by sqrt(V V_c): variance x V^2.
      if (!activate) {
        add(key, -1, weight, speed * speed * table.variance[nf.filter]);
        continue;
      }
      const Process& p = Use(point_slot, key, [&] {
        return turbulence::Discretise(table.filters[nf.filter], options_.time_step_s, speed / v_c, std::sqrt(speed * v_c));
      });
      add(key, static_cast<int>(&p - processes_.data()), weight, p.variance);
    }
  });
  // The atmosphere's share (outside the grid, in the transition, or where the rules give the ship less).
  const double atmosphere_share = 1.0 - ship_share_total;
  if (std::abs(atmosphere_share) > 1e-12) {
    const AtmosphereSpectrum atm = model_.AtmosphereAt(state, pose.HeightAboveSea(p_S));
    // Forms: 0 u-longitudinal, 1 u-transverse, 2 v-longitudinal, 3 v-transverse, 4 w-transverse.
    auto form = [&](std::uint32_t f, int vk_component, double split) {
      if (split == 0.0) return;
      const bool transverse = vk_component > 0;
      const double sigma = atm.row.intensity[vk_component] * atm.u_mean_mps;
      const double t = turbulence::VonKarmanTimeScale(transverse, atm.row.length_m[vk_component], atm.convection_mps);
      const std::uint32_t key = wake_keys_ + f;
      if (!activate) {
        static const double unit_variance[2] = {turbulence::StationaryVariance(turbulence::VonKarmanFilter(false)),
                                                turbulence::StationaryVariance(turbulence::VonKarmanFilter(true))};
        add(key, -1, atmosphere_share * split, sigma * sigma * unit_variance[transverse ? 1 : 0]);
        return;
      }
      auto make = [&] {
        return turbulence::Discretise(turbulence::VonKarmanFilter(transverse), options_.time_step_s, 1.0 / t, sigma * std::sqrt(t));
      };
      Process& p = Use(point_slot, key, make);
      // The first point to use a shared process in a step decides its retune (identical phases).
      const bool first_user = p.checked_step != step_ + 1;
      if (retune && first_user) p.checked_step = step_ + 1;
      if (p.time_scale_s == 0) {
        p.sigma_mps = sigma, p.time_scale_s = t;
      } else if (retune && first_user &&
                 (std::abs(sigma / p.sigma_mps - 1.0) > kAtmosphereRetune || std::abs(t / p.time_scale_s - 1.0) > kAtmosphereRetune)) {
        // Retune for the new height, keeping the state stationary (its covariance is P_1 / T).
        const double rescale = std::sqrt(p.time_scale_s / t);
        p.filter = make();
        p.variance = turbulence::OutputVariance(p.filter);
        for (int j = 0; j < p.filter.order; ++j) p.state[j] *= rescale;
        p.output = turbulence::FilterOutput(p.filter, p.state);
        p.sigma_mps = sigma, p.time_scale_s = t;
      }
      add(key, static_cast<int>(&p - processes_.data()), atmosphere_share * split, p.variance);
    };
    const double c2 = atm.cos_beta * atm.cos_beta, s2 = atm.sin_beta * atm.sin_beta;
    if (i == 0) form(0, 0, c2), form(1, 1, s2);
    if (i == 1) form(2, 0, s2), form(3, 1, c2);
    if (i == 2) form(4, 2, 1.0);
  }
  return count;
}

Vec3d FilterTurbulence::TargetVariance(const WakeState& state, const Vec3d& p_S, const PointStencil& stencil,
                                       const ship::ShipPose& pose) {
  Vec3d out;
  Term terms[kMaxTerms];
  for (int i = 0; i < 3; ++i) {
    const int count = GatherTerms(state, p_S, stencil, pose, 0, i, false, false, terms);  // activates nothing
    double target = 0;
    for (int t = 0; t < count; ++t) target += terms[t].weight * terms[t].variance;
    out[i] = std::max(target, 0.0);
  }
  return out;
}

void FilterTurbulence::Step(const WakeState& state, std::span<const Vec3d> p_S, std::span<const PointStencil> stencils,
                            const ship::ShipPose& pose, std::span<Vec3d> out) {
  DECKWAKE_DEMAND(p_S.size() == static_cast<std::size_t>(options_.point_count) && stencils.size() == p_S.size() && out.size() == p_S.size());
  Term terms[kMaxTerms];
  for (std::size_t q = 0; q < p_S.size(); ++q) {
    const int point_slot = options_.identical_phases ? 0 : static_cast<int>(q);
    for (int i = 0; i < 3; ++i) {
      // With identical phases the points share the atmosphere's processes: only the first point using one
      // in a step retunes it, so points at different heights do not retune it back and forth.
      const int count = GatherTerms(state, p_S[q], stencils[q], pose, point_slot, i, true, true, terms);
      // Independent processes add in power; negative weights are dropped and the rest rescaled to the
      // target variance (see the header).
      double target = 0, positive = 0;
      for (int t = 0; t < count; ++t) {
        const double v = terms[t].weight * terms[t].variance;
        target += v;
        if (terms[t].weight > 0) positive += v;
      }
      double value = 0;
      if (target > 0 && positive > 0) {
        const double scale = target < positive ? std::sqrt(target / positive) : 1.0;
        for (int t = 0; t < count; ++t)
          if (terms[t].weight > 0) value += std::sqrt(terms[t].weight) * processes_[static_cast<std::size_t>(terms[t].process)].output;
        value *= scale;
      }
      // The high-frequency correction: an independent band-pass process per point and component.
      const turbulence::HighFrequencyCorrection& hf = options_.high_frequency;
      if (hf.enabled() && hf.sigma_ratio[i] > 0) {
        const Process& p = Use(point_slot, wake_keys_ + kAtmosphereForms + static_cast<std::uint32_t>(i), [&] {
          return turbulence::Discretise(turbulence::BandPassFilter(hf.center_hz, hf.zeta, hf.sigma_ratio[i] * state.relative.speed_mps),
                                        options_.time_step_s);
        });
        value += p.output;
      }
      out[q][i] = value;
    }
  }
  // Advance every active process with this step's noise.
  for (std::size_t q = 0; q < p_S.size(); ++q) positions_S_[q] = p_S[q];
  ++step_;
  if (options_.correlated)
    for (std::uint32_t key : active_keys_) AdvanceCorrelated(key);
  double z[turbulence::kMaxFilterOrder];
  for (Process& p : processes_) {
    if (options_.correlated && (p.slot & 0xFFFFFu) < wake_keys_) continue;  // advanced above
    turbulence::FilterNormals(options_.seed, options_.trial_id, p.slot, step_, p.filter.order, z);
    turbulence::StepFilter(p.filter, p.state, z);  // returns the old output; keep the new one
    p.output = turbulence::FilterOutput(p.filter, p.state);
  }
}

void FilterTurbulence::AdvanceCorrelated(std::uint32_t key) {
  constexpr int kMaxPoints = 16, K = turbulence::kMaxFilterOrder;
  const std::size_t keys = wake_keys_ + kExtraKeys;
  int members[kMaxPoints];
  int count = 0;
  for (int q = 0; q < options_.point_count && count < kMaxPoints; ++q)
    if (index_[static_cast<std::size_t>(q) * keys + key] >= 0) members[count++] = q;
  DECKWAKE_DEMAND_MSG(count <= kMaxPoints, "correlated turbulence supports at most 16 points");
  const turbulence::CorrelationModel& model = model_.database().configurations[key_configuration_[key]].correlation->model;
  const int component = key_component_[key];
  // Cholesky factor of rho(p_q - p_r) over the members (lower-triangular, in place).
  double l[kMaxPoints][kMaxPoints] = {};
  for (int a = 0; a < count; ++a)
    for (int b = 0; b <= a; ++b) {
      double sum = model.Rho(component, positions_S_[members[a]] - positions_S_[members[b]]);
      for (int k = 0; k < b; ++k) sum -= l[a][k] * l[b][k];
      l[a][b] = a == b ? std::sqrt(std::max(sum, 0.0)) : (l[b][b] > 0 ? sum / l[b][b] : 0.0);
    }
  double z[kMaxPoints][K];
  for (int a = 0; a < count; ++a) {
    const Process& p = processes_[static_cast<std::size_t>(index_[static_cast<std::size_t>(members[a]) * keys + key])];
    turbulence::FilterNormals(options_.seed, options_.trial_id, p.slot, step_, p.filter.order, z[a]);
  }
  for (int a = 0; a < count; ++a) {
    Process& p = processes_[static_cast<std::size_t>(index_[static_cast<std::size_t>(members[a]) * keys + key])];
    double xi[K] = {};
    for (int j = 0; j < p.filter.order; ++j)
      for (int b = 0; b <= a; ++b) xi[j] += l[a][b] * z[b][j];
    turbulence::StepFilter(p.filter, p.state, xi);
    p.output = turbulence::FilterOutput(p.filter, p.state);
  }
}

}  // namespace deckwake::airwake
