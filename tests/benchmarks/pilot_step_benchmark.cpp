// Pilot benchmarks, beside the model's (rotorcraft_step_benchmark.cpp): one step of the multi-loop
// pilot (the control law with its scheduled gains and the human operator: delay line, lag, rate
// limits), for a double and per lane of a 4-lane pack; a whole piloted trial step; and the gain
// synthesis of one aircraft (once per study, not per step).
#include <benchmark/benchmark.h>

#include <cmath>

#include "engine/airwake/database_io.h"
#include "engine/core/pack.h"
#include "engine/pilot/multi_loop_pilot.h"
#include "engine/rotorcraft/aircraft_io.h"
#include "fits/pilot_gain_synthesis.h"
#include "studies/trial/flight_trial.h"
#include "tests/benchmarks/benchmark_trial.h"

namespace {

using namespace deckwake;
const std::string kRoot = DECKWAKE_SOURCE_DIR;

const pilot::PilotGainSchedule& LynxGains() {
  static const pilot::PilotGainSchedule g =
      fits::SynthesizePilotGains(rotorcraft::LoadAircraft(kRoot + "/studies/aircraft/lynx.json")).schedule;
  return g;
}

template <typename T>
pilot::PilotInput<T> Input(int k) {
  pilot::PilotInput<T> in;
  const double a = 0.01 * k;
  in.position_error_m = {T(std::sin(a)), T(0.5 * std::cos(a)), T(-0.2)};
  in.velocity_mps = {T(0.1), T(-0.05), T(0.02)};
  in.roll_rad = T(-0.05);
  in.pitch_rad = T(0.07);
  in.heading_error_rad = T(0.01);
  in.rates_rad_s = {T(0.01), T(-0.02), T(0.005)};
  in.airspeed_forward_mps = T(12.0 + std::sin(a));
  in.airspeed_right_mps = T(3.0 * std::cos(a));  // between two rays of the schedule
  return in;
}

// T = double (one trial) or a 4-lane pack (four trials; the counter is per lane).
template <typename T>
constexpr int LanesOf() {
  if constexpr (kIsPack<T>) return T::kLanes;
  else return 1;
}

template <typename T>
void BM_PilotStep(benchmark::State& state) {
  constexpr int kLanes = LanesOf<T>();
  const pilot::PilotGainSchedule& g = LynxGains();
  pilot::PilotTrim trim;
  trim.sticks_pct = {48.8, 49.5, 62.8, 40.9};
  const pilot::HumanOperatorParameters human;
  pilot::PilotState<T> s;
  pilot::ResetPilot(trim, s);
  const pilot::PilotInput<T> in = Input<T>(7);
  for (auto _ : state) benchmark::DoNotOptimize(pilot::ActPilot(g, trim, human, in, s, 0.01).data());
  state.counters["ns_per_lane_step"] = benchmark::Counter(kLanes * static_cast<double>(state.iterations()),
                                                          benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PilotStep<double>);
BENCHMARK(BM_PilotStep<simd::Pack<4>>);

// A whole piloted hover of 2 s at 100 Hz in 40 kt at 10 deg, where BM_TrialStep flies open loop (its trim, then 200 steps of air
// sampling, pilot and RK4, 64 turbulence terms, metrics), per step; the gains are given (the
// synthesis is done once per aircraft, BM_PilotGainSynthesis).
void BM_PilotedTrialStep(benchmark::State& state) {
  const airwake::ShipDatabase db = airwake::LoadShipDatabase(kRoot + "/studies/ships/la_fayette_synthetic");
  const airwake::AirwakeModel wake(db);
  const rotorcraft::Aircraft a = rotorcraft::LoadAircraft(kRoot + "/studies/aircraft/lynx.json");
  trial::TrialSpec spec = benchmarks::BenchmarkTrialSpec(state.range(0) != 0);
  spec.has_manoeuvre = true;
  spec.pilot = trial::PilotType::kMultiLoop;
  spec.manoeuvre.spot_S_m = spec.start_S_m;  // hold the start point
  trial::TrialOptions options;
  options.gains = &LynxGains();
  options.record_samples = false;
  for (auto _ : state) benchmark::DoNotOptimize(trial::RunTrial(spec, wake, a, options));
  state.counters["per_step"] = benchmark::Counter(static_cast<double>(state.iterations()) * benchmarks::kBenchmarkTrialSteps,
                                                  benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(state.range(0) ? "multi-element" : "mass-point");
}
BENCHMARK(BM_PilotedTrialStep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_PilotGainSynthesis(benchmark::State& state) {
  const rotorcraft::Aircraft a = rotorcraft::LoadAircraft(kRoot + "/studies/aircraft/lynx.json");
  for (auto _ : state) benchmark::DoNotOptimize(fits::SynthesizePilotGains(a));
}
BENCHMARK(BM_PilotGainSynthesis)->Unit(benchmark::kMillisecond);

}  // namespace
