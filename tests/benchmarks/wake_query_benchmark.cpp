// Wake-query benchmarks (`build/tests/deckwake_bench`): what a helicopter step costs in the air-wake.
// A helicopter needs the wake at seven points per step (seed 001: fuselage, tail-rotor hub and five
// rotor-disk points). Reported as ns per point-sample and ns per cosine term.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "engine/airwake/airwake_model.h"
#include "engine/airwake/database_io.h"
#include "engine/airwake/filter_turbulence.h"
#include "engine/core/units.h"
#include "engine/turbulence/sum_of_cosines.h"
#include "engine/turbulence/zone_psd_table.h"

namespace {

using namespace deckwake;

const std::string kShipped = std::string(DECKWAKE_SOURCE_DIR) + "/studies/ships/la_fayette_synthetic";

const airwake::ShipDatabase& Database() {
  static const airwake::ShipDatabase db = airwake::LoadShipDatabase(kShipped);
  return db;
}

// Seven points around a helicopter hovering over point A, 6 m above the deck, moving 1 cm a step.
std::array<Vec3d, 7> Points(int step) {
  const double dx = 0.01 * (step % 1000);
  return {Vec3d{dx, 0, -6}, {dx - 9, 0, -6.5}, {dx, 0, -7.7}, {dx - 6, 0, -7.7}, {dx, 6, -7.7}, {dx + 6, 0, -7.7}, {dx, -6, -7.7}};
}

// What every seven-point step benchmark shares: the model at 50 kt and 10 deg sideslip, a still ship
// and a synthesiser of 21 channels (seven points x three components).
struct SevenPointSetup {
  explicit SevenPointSetup(std::size_t term_count, double max_frequency_hz = 4.0)
      : model(Database()),
        pose(ship::ShipPose::AtRest(Database().geometry.deck_height_m)),
        state(model.Resolve({units::KnotsToMps(50), units::DegToRad(10), 0}, pose)),
        synth(Options(term_count, max_frequency_hz), 1, 0, Slots()) {}

  static turbulence::SynthesisOptions Options(std::size_t term_count, double max_frequency_hz) {
    turbulence::SynthesisOptions o;
    o.term_count = term_count;
    o.min_frequency_hz = 0.02;
    o.max_frequency_hz = max_frequency_hz;
    o.time_step_s = 0.01;
    return o;
  }
  static std::vector<std::uint32_t> Slots() {
    std::vector<std::uint32_t> slots(21);
    for (std::uint32_t i = 0; i < 21; ++i) slots[i] = i;
    return slots;
  }

  airwake::AirwakeModel model;
  ship::ShipPose pose;
  airwake::WakeState state;
  turbulence::CosineSynthesizer synth;
};

void SetPointSampleCounter(benchmark::State& state) {
  state.counters["ns_per_point_sample"] = benchmark::Counter(static_cast<double>(state.iterations()) * 7,
                                                             benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_LoadShippedDatabase(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(airwake::LoadShipDatabase(kShipped));
}
BENCHMARK(BM_LoadShippedDatabase)->Unit(benchmark::kMillisecond);

void BM_MeanWakeSevenPoints(benchmark::State& state) {
  SevenPointSetup s(1);
  int step = 0;
  for (auto _ : state) {
    for (const Vec3d& p : Points(step++)) benchmark::DoNotOptimize(s.model.Mean(s.state, p, s.pose));
  }
  SetPointSampleCounter(state);
}
BENCHMARK(BM_MeanWakeSevenPoints);

void BM_CosineSynthesisSevenPoints(benchmark::State& state) {
  const turbulence::SynthesisOptions o = SevenPointSetup::Options(static_cast<std::size_t>(state.range(0)), 5.0);
  turbulence::CosineSynthesizer synth(o, 1, 0, SevenPointSetup::Slots());
  std::vector<double> psd(o.term_count, 1.0), out(21);
  for (std::size_t c = 0; c < 21; ++c) synth.SetPsd(c, psd);
  for (auto _ : state) {
    synth.Step(out);
    benchmark::DoNotOptimize(out.data());
  }
  const double terms = static_cast<double>(state.iterations()) * 21.0 * static_cast<double>(o.term_count);
  state.counters["ns_per_cosine_term"] = benchmark::Counter(terms, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CosineSynthesisSevenPoints)->Arg(64)->Arg(256);

// A full step as the full model does it (seed 000 sec. 3.1): mean at seven points, the PSDs
// re-interpolated at each point's cell for its own term frequencies, then the cosine sums.
void BM_FullWakeStepSevenPoints(benchmark::State& state) {
  SevenPointSetup s(static_cast<std::size_t>(state.range(0)));
  std::vector<double> psd(s.synth.term_count()), out(21);
  int step = 0;
  for (auto _ : state) {
    const auto points = Points(step++);
    for (int p = 0; p < 7; ++p) {
      const airwake::PointStencil stencil = s.model.Stencil(points[p]);
      benchmark::DoNotOptimize(s.model.Mean(s.state, points[p], stencil, s.pose));
      for (int i = 0; i < 3; ++i) {
        s.model.PsdComponent(s.state, points[p], stencil, s.pose, i, s.synth.frequency_hz(p * 3 + i), psd);
        s.synth.SetPsd(p * 3 + i, psd);
      }
    }
    s.synth.Step(out);
    benchmark::DoNotOptimize(out.data());
  }
  SetPointSampleCounter(state);
}
BENCHMARK(BM_FullWakeStepSevenPoints)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);

// The real-time variant (seed 000 sec. 5): characteristic PSDs per zone, computed once; a step is
// a zone lookup per point (amplitudes reset only on a zone change), the mean and the cosine sums.
void BM_RealTimeWakeStepSevenPoints(benchmark::State& state) {
  SevenPointSetup s(static_cast<std::size_t>(state.range(0)));
  turbulence::ZoneSplits splits;
  splits.split_S_m = {{{-12.5, 0.0}, {-3.85, 3.85}, {-9.9, -6.6}}};
  // Every channel's zone PSDs at its own frequencies would be exact; the benchmark uses channel 0's
  // for all, which costs the same.
  const turbulence::ZonePsdTable zones(s.model, s.state, s.pose, splits, s.synth.layout(0).frequency_hz);
  std::vector<std::size_t> zone_of_point(7, static_cast<std::size_t>(-1));
  std::vector<double> out(21);
  int step = 0;
  for (auto _ : state) {
    const auto points = Points(step++);
    for (int p = 0; p < 7; ++p) {
      benchmark::DoNotOptimize(s.model.Mean(s.state, points[p], s.pose));
      const std::size_t zone = zones.ZoneOf(points[p]);
      if (zone != zone_of_point[p]) {
        zone_of_point[p] = zone;
        for (int i = 0; i < 3; ++i) s.synth.SetPsd(p * 3 + i, zones.Psd(zone, i));
      }
    }
    s.synth.Step(out);
    benchmark::DoNotOptimize(out.data());
  }
  SetPointSampleCounter(state);
}
BENCHMARK(BM_RealTimeWakeStepSevenPoints)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);

// The spectral-filter method (seed 001) on the shipped database fitted by `deckwake db fit`: the mean at
// seven points and the filter turbulence (every process the points use, stepped). A filter record has a
// continuous spectrum, exact in distribution at any analysis resolution; the cosine sum reaches that
// only as its term count grows (docs/turbulence_synthesis.md: 620 terms for 0.05 Hz up to 4 Hz), so
// compare this with BM_FullWakeStepSevenPoints at the term count your resolution needs.
const std::string kFitted = std::string(DECKWAKE_SOURCE_DIR) + "/build/la_fayette_fitted";

void BM_FilterWakeStepSevenPoints(benchmark::State& state) {
  if (!std::filesystem::exists(kFitted + "/ship.json")) {
    state.SkipWithError(("no fitted database: run `deckwake db fit studies/ships/la_fayette_synthetic --dof 28.5 --out " + kFitted +
                         "` first (about 2.5 min on 2 cores)").c_str());
    return;
  }
  static const airwake::ShipDatabase db = airwake::LoadShipDatabase(kFitted);
  const airwake::AirwakeModel model(db);
  const ship::ShipPose pose = ship::ShipPose::AtRest(db.geometry.deck_height_m);
  const airwake::WakeState wake = model.Resolve({units::KnotsToMps(50), units::DegToRad(10), 0}, pose);
  airwake::FilterTurbulence turbulence(model, wake, {0.01, 1, 0, 7, false, false, {}});
  std::array<airwake::PointStencil, 7> stencils;
  std::array<Vec3d, 7> out;
  int step = 0;
  for (auto _ : state) {
    const auto points = Points(step++);
    for (int p = 0; p < 7; ++p) {
      stencils[p] = model.Stencil(points[p]);
      benchmark::DoNotOptimize(model.Mean(wake, points[p], stencils[p], pose));
    }
    turbulence.Step(wake, points, stencils, pose, out);
    benchmark::DoNotOptimize(out.data());
  }
  SetPointSampleCounter(state);
  state.counters["processes"] = static_cast<double>(turbulence.active_process_count());
}
BENCHMARK(BM_FilterWakeStepSevenPoints)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
