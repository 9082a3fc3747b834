#include "studies/wake/point_wake_history.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/airwake/filter_turbulence.h"
#include "engine/core/input_error.h"
#include "engine/core/interpolation.h"
#include "engine/core/units.h"
#include "engine/turbulence/zone_psd_table.h"

namespace deckwake::wake {
namespace {

// A CSV row is ~90 bytes: 5e6 samples is a ~450 MB report, held in memory until it is complete.
constexpr std::size_t kMaxSamples = 5'000'000;
constexpr std::size_t kMaxTerms = 100'000;

// Log-spaced frequencies, for PSD tables that have no configuration axis to follow.
std::vector<double> LogSpaced(double lo, double hi, std::size_t n) {
  std::vector<double> f(n);
  for (std::size_t i = 0; i < n; ++i) f[i] = lo * std::pow(hi / lo, static_cast<double>(i) / static_cast<double>(n - 1));
  return f;
}

// Frequencies of the target-PSD output: the axis of the configuration with the largest weight,
// scaled to the queried wind by Strouhal similarity, up to the top of the synthesis band.
std::vector<double> OutputFrequencies(const airwake::ShipDatabase& db, const airwake::WakeState& s,
                                      const turbulence::SynthesisOptions& o) {
  int best = -1;
  double best_weight = 0;
  for (int k = 0; k < s.answer.count; ++k)
    if (std::abs(s.answer.weights[k].weight) > best_weight) {
      best_weight = std::abs(s.answer.weights[k].weight);
      best = static_cast<int>(s.answer.weights[k].configuration);
    }
  if (best < 0 || s.relative.speed_mps <= 0) return LogSpaced(o.min_frequency_hz, o.max_frequency_hz, 64);
  const auto& c = db.configurations[best];
  std::vector<double> f;
  for (double fc : c.psd.frequency_hz) {
    const double fq = fc * s.relative.speed_mps / units::KnotsToMps(c.wind_kt);
    if (fq <= o.max_frequency_hz) f.push_back(fq);
  }
  if (f.size() < 2) return LogSpaced(o.min_frequency_hz, o.max_frequency_hz, 64);
  return f;
}

}  // namespace

PointWakeHistory ComputePointWakeHistory(const airwake::AirwakeModel& model, const PointWakeRequest& r) {
  if (!(r.duration_s > 0) || !std::isfinite(r.duration_s))
    throw InputError("--duration", std::to_string(r.duration_s), "must be a finite number of seconds > 0");
  if (!(r.rate_hz > 0) || !std::isfinite(r.rate_hz))
    throw InputError("--rate", std::to_string(r.rate_hz), "must be a finite sample rate in Hz > 0");
  const double samples_d = std::floor(r.duration_s * r.rate_hz + 1e-9) + 1.0;
  if (samples_d > static_cast<double>(kMaxSamples))
    throw InputError("--duration x --rate", std::to_string(samples_d) + " samples",
                     "must not exceed " + std::to_string(kMaxSamples) + " samples");
  if (r.motion.end_time_s() < r.duration_s)
    throw InputError("--ship-motion", "history ends at t = " + std::to_string(r.motion.end_time_s()) + " s",
                     "must cover the whole duration " + std::to_string(r.duration_s) + " s");
  const airwake::ShipDatabase& db = model.database();
  const double deck = db.geometry.deck_height_m;

  PointWakeHistory out;
  const ship::ShipPose pose0 = r.motion.PoseAt(0.0, deck, r.static_bank_rad);
  out.initial_state = model.Resolve(r.condition, pose0);
  const double speed = out.initial_state.relative.speed_mps;

  turbulence::SynthesisOptions& o = out.synthesis;
  o.term_count = r.term_count;
  o.time_step_s = 1.0 / r.rate_hz;
  const double nyquist = 0.5 * r.rate_hz;
  if (r.term_count > kMaxTerms)
    throw InputError("--terms", std::to_string(r.term_count), "must not exceed " + std::to_string(kMaxTerms));
  const airwake::PointStencil stencil = model.Stencil(r.p_SQ_S);
  const airwake::AirwakeModel::Band table = speed > 0.1 ? model.TabulatedBand(out.initial_state) : airwake::AirwakeModel::Band{};
  o.max_frequency_hz = r.max_frequency_hz > 0 ? r.max_frequency_hz : (table.high_hz > 0 ? std::min(nyquist, table.high_hz) : nyquist);
  // Inside the measured volume the tables hold no energy below their lowest frequency: no terms
  // there. Elsewhere the atmosphere reaches down to the record's fundamental 1 / duration.
  const bool fully_inside = stencil.ship_share[0] == 1.0 && stencil.ship_share[1] == 1.0 && table.low_hz > 0 &&
                            std::abs(out.initial_state.answer.TotalWeight() - 1.0) < 1e-9;
  const double lowest = fully_inside ? std::max(1.0 / r.duration_s, table.low_hz) : 1.0 / r.duration_s;
  o.min_frequency_hz = r.min_frequency_hz > 0 ? r.min_frequency_hz : std::min(lowest, 0.1 * o.max_frequency_hz);
  turbulence::ValidateSynthesisOptions(o, "--");

  const std::uint32_t slots[3] = {0, 1, 2};
  turbulence::CosineSynthesizer synth(o, r.seed, r.trial_id, slots);
  std::vector<double> term_psd[3];
  for (auto& v : term_psd) v.resize(o.term_count);

  // Sets every channel's amplitudes from the PSD interpolated at the point for `state`, each at
  // its own jittered frequencies.
  auto set_interpolated = [&](const airwake::WakeState& state, const ship::ShipPose& pose) {
    for (int i = 0; i < 3; ++i) {
      model.PsdComponent(state, r.p_SQ_S, stencil, pose, i, synth.frequency_hz(i), term_psd[i]);
      synth.SetPsd(i, term_psd[i]);
    }
  };

  out.psd_frequency_hz = OutputFrequencies(db, out.initial_state, o);
  for (auto& v : out.psd_S) v.resize(out.psd_frequency_hz.size());
  model.Psd(out.initial_state, r.p_SQ_S, stencil, pose0, out.psd_frequency_hz, out.psd_S[0], out.psd_S[1], out.psd_S[2]);

  if (r.psd_mode == PsdMode::kZones) {
    // Zones: below / at / above hangar height, aft / mid / forward deck, port / centre / starboard.
    const auto& g = db.geometry;
    turbulence::ZoneSplits splits;
    splits.split_S_m[0] = {g.hangar_face_x_m - g.deck_length_m, g.hangar_face_x_m - 0.5 * g.deck_length_m};
    splits.split_S_m[1] = {-0.25 * g.beam_m, 0.25 * g.beam_m};
    splits.split_S_m[2] = {-1.5 * g.hangar_height_m, -g.hangar_height_m};
    const std::vector<double> fine = LogSpaced(o.min_frequency_hz, o.max_frequency_hz, 512);
    const turbulence::ZonePsdTable zones(model, out.initial_state, pose0, splits, fine);
    const std::size_t zone = zones.ZoneOf(r.p_SQ_S);
    for (int i = 0; i < 3; ++i) {
      for (std::size_t k = 0; k < o.term_count; ++k)
        term_psd[i][k] = InterpolateOnAxis(fine, zones.Psd(zone, i).data(), synth.frequency_hz(i)[k]);
      synth.SetPsd(i, term_psd[i]);
    }
  } else {
    set_interpolated(out.initial_state, pose0);
  }

  const bool filters = r.method == turbulence::TurbulenceMethod::kFilters;
  if (filters && r.psd_mode == PsdMode::kZones)
    throw InputError("--psd-mode", "zones", "applies to --turbulence cosines only (filters follow the nodes' own spectra)");
  std::optional<airwake::FilterTurbulence> filter_turbulence;
  if (r.high_frequency.enabled() && !filters)
    throw InputError("--hf-correction", "", "applies to --turbulence filters only");
  if (filters)
    filter_turbulence.emplace(model, out.initial_state,
                              airwake::FilterTurbulence::Options{o.time_step_s, r.seed, r.trial_id, 1, false, false, r.high_frequency});

  const bool moving = !r.motion.IsStatic();
  const std::size_t n = static_cast<std::size_t>(samples_d);
  out.samples.resize(n);
  double fluctuation[3];
  Vec3d filtered[1];
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / r.rate_hz;
    airwake::WakeState state = out.initial_state;
    ship::ShipPose pose = pose0;
    if (moving && k > 0) {
      pose = r.motion.PoseAt(t, deck, r.static_bank_rad);
      state = model.Resolve(r.condition, pose);  // quasi-static bank and yaw
      if (r.psd_mode == PsdMode::kInterpolated) set_interpolated(state, pose);
    }
    const airwake::MeanSample mean = model.Mean(state, r.p_SQ_S, stencil, pose);
    if (filters) {
      filter_turbulence->Step(state, {&r.p_SQ_S, 1}, {&stencil, 1}, pose, filtered);
      for (int i = 0; i < 3; ++i) fluctuation[i] = filtered[0][i];
    } else {
      synth.Step(fluctuation);
    }
    PointWakeSample& s = out.samples[k];
    s.t_s = t;
    s.mean_S = mean.va_S;
    s.va_S = mean.va_S + Vec3d{fluctuation[0], fluctuation[1], fluctuation[2]};
    s.domain = mean.domain;
  }
  return out;
}

}  // namespace deckwake::wake
