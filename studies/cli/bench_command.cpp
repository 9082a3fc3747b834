// `deckwake bench --trial FILE [--quadrature RULE:AxR] [--trials N] [--steps S] [--json]`: this
// machine's throughput on one core, in trial-steps per second, for the scalar reference build of the
// kernel and its SIMD path (kernels/rotorcraft_batch.h), two ways:
//  - closed loop: the trial file flown as N trials (seeds seed .. seed + N - 1) in batches of one
//    pack width through trial::RunTrialBatch, the way the study runner flies them: wake sampling and
//    turbulence at the trial's coupling and term count, the pilot, the model step, the metrics; once
//    at the file's coupling and once mass-point; the trims timed apart (a run of no steps);
//  - model only: the rotorcraft model's RK4 steps in the batch, mass-point and multi-element air.
// With the lane width, the rotor quadrature, the bytes each trial holds, and one core's measured FP64
// peak (kernels/fp64_peak.h: the denominator of the fraction of peak, with the FLOP counts of
// tests/benchmarks/count_flops.py). The two builds must agree bit for bit (the kernel's state, and
// every closed-loop trial's metrics; the command fails otherwise). Wall-clock timing of whole runs,
// best of three: a benchmark, never a test.
#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/input_error.h"
#include "engine/rotorcraft/aircraft_io.h"
#include "engine/rotorcraft/main_rotor.h"
#include "fits/trim.h"
#include "engine/airwake/database_io.h"
#include "kernels/fp64_peak.h"
#include "kernels/rotorcraft_batch.h"
#include "studies/trial/flight_trial.h"
#include "studies/trial/trial_spec.h"
#include "fits/pilot_gain_synthesis.h"
#include "studies/cli/commands.h"

namespace deckwake::cli {
namespace {

struct BenchOptions {
  std::string trial;
  bool json = false;
  std::string quadrature;  ///< "gauss:8x5": overrides the aircraft file's main-rotor quadrature
  int trials = 64;
  int steps = 200;
};

// "gauss:8x5" or "midpoint:16x10" into the rotor's quadrature, its nodes remade.
void OverrideQuadrature(const std::string& text, rotorcraft::MainRotorParameters& rotor) {
  const std::size_t colon = text.find(':'), x = text.find('x', colon == std::string::npos ? 0 : colon);
  const std::string rule = text.substr(0, colon);
  int azimuth = 0, radial = 0;
  std::size_t used_a = 0, used_r = 0;
  try {
    if (colon == std::string::npos || x == std::string::npos) throw std::invalid_argument("");
    azimuth = std::stoi(text.substr(colon + 1, x - colon - 1), &used_a);
    radial = std::stoi(text.substr(x + 1), &used_r);
  } catch (const std::exception&) {
    used_a = 0;
  }
  if ((rule != "gauss" && rule != "midpoint") || used_a != x - colon - 1 || used_r != text.size() - x - 1 || used_a == 0 ||
      azimuth < 4 || azimuth > rotorcraft::RotorQuadrature::kMaxAzimuthPoints || radial < 1 ||
      radial > rotorcraft::RotorQuadrature::kMaxRadialNodes - 1)
    throw InputError("--quadrature", text, "must be gauss:AxR or midpoint:AxR with 4 <= A <= 64 azimuth and 1 <= R <= 16 radial points");
  rotorcraft::SetRotorQuadrature(rotor, rule == "gauss" ? rotorcraft::RotorQuadrature::RadialRule::kGauss : rotorcraft::RotorQuadrature::RadialRule::kMidpoint,
                                 azimuth, radial);
}

// A batch of `trials` lanes from one 40 kt trim, each lane's air offset a little so that no two lanes
// compute the same numbers; multi-element: a different velocity per element and an inflow perturbation.
kernels::RotorcraftBatch TrimmedBatch(const rotorcraft::Aircraft& aircraft, int trials, int width, bool multi_element) {
  fits::FlightCondition c;
  c.forward_speed_mps = 20;
  const fits::TrimResult trim = fits::Trim(aircraft, c);
  if (!trim.converged) throw InputError("bench", aircraft.name, "does not trim at 20 m/s: " + trim.failure);
  kernels::RotorcraftBatch b = kernels::MakeRotorcraftBatch(static_cast<std::size_t>(trials), width);
  for (std::size_t l = 0; l < b.trials; ++l) {
    const double d = 0.01 * static_cast<double>(l);
    for (std::size_t i = 0; i < rotorcraft::state::kCount; ++i) b.state[i * b.lanes + l] = trim.state[i];
    for (std::size_t i = 0; i < 4; ++i) b.controls[i * b.lanes + l] = trim.controls[i];
    rotorcraft::AirAtElements<double> air;
    Vec3d* element_air[5] = {&air.fuselage_W, &air.horizontal_stabiliser_W, &air.fin_W, &air.tail_rotor_W, &air.main_rotor_hub_W};
    for (int e = 0; e < 5; ++e) {
      const double element = multi_element ? 0.3 * e : 0.0;
      *element_air[e] = {1.0 + d + element, -0.5 * d - element, 0.2 * d + 0.5 * element};
    }
    if (multi_element) {
      air.rotor_inflow_perturbation[0] = 0.002 + 0.0001 * d;
      air.rotor_inflow_perturbation[2] = -0.001;
    }
    kernels::SetTrialAir(b, l, air);
  }
  kernels::PadRotorcraftBatch(b);
  return b;
}

struct Timing {
  double trial_steps_per_s = 0;  ///< real trials only: padding lanes count as cost
  kernels::RotorcraftBatch result;
};

// [s] the shortest of three runs of `run` (the machine is shared: the fastest run is the least disturbed).
template <typename Run>
double BestOfThree(Run&& run) {
  double best = 1e300;
  for (int repeat = 0; repeat < 3; ++repeat) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

Timing TimeBatch(const rotorcraft::Aircraft& aircraft, const kernels::RotorcraftBatch& start, int steps, bool scalar) {
  Timing t;
  const double best = BestOfThree([&] {
    t.result = start;
    kernels::AdvanceRotorcraftBatch(aircraft, t.result, 0.01, steps, scalar);
  });
  t.trial_steps_per_s = static_cast<double>(start.trials) * steps / best;
  return t;
}

bool BitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The trial flown as `trials` trials (seed + i, trial id i) of `steps` steps, in batches of the pack
// width, as the study runner flies them: seconds for the whole, best of three.
struct ClosedLoop {
  double seconds = 1e300;
  std::vector<trial::TrialResult> results;
};
ClosedLoop FlyClosedLoop(const trial::TrialSpec& base, const airwake::AirwakeModel& wake, const rotorcraft::Aircraft& aircraft,
                         const pilot::PilotGainSchedule* gains, int trials, int steps, bool scalar) {
  trial::TrialSpec spec = base;
  spec.duration_s = steps * spec.time_step_s;
  std::vector<trial::TrialSpec> specs(static_cast<std::size_t>(trials), spec);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    specs[i].seed = base.seed + i;
    specs[i].trial_id = i;
  }
  trial::TrialOptions options;
  options.record_samples = false;
  options.gains = gains;
  options.scalar_kernel = scalar;
  const std::size_t width = static_cast<std::size_t>(kernels::RotorcraftBatchWidth());
  ClosedLoop c;
  c.seconds = BestOfThree([&] {
    c.results.clear();
    for (std::size_t first = 0; first < specs.size(); first += width) {
      const std::span<const trial::TrialSpec> batch(specs.data() + first, std::min(width, specs.size() - first));
      for (trial::TrialResult& r : trial::RunTrialBatch(batch, wake, aircraft, options)) c.results.push_back(std::move(r));
    }
  });
  return c;
}

// Every metric of every trial (the whole trial's and the hold's, as the metrics JSON prints them:
// shortest round-trip decimal, so equal text is equal bits), and the statuses.
bool SameMetrics(const std::vector<trial::TrialResult>& a, const std::vector<trial::TrialResult>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (trial::MetricsJson(a[i].status, a[i].reason, a[i].metrics, a[i].hold_metrics, true).dump() !=
        trial::MetricsJson(b[i].status, b[i].reason, b[i].metrics, b[i].hold_metrics, true).dump())
      return false;
  return true;
}

// One coupling's closed-loop numbers: per trial-step without the trims, the trims per trial, memory.
nlohmann::ordered_json ClosedLoopCase(const trial::TrialSpec& spec, const airwake::AirwakeModel& wake, const rotorcraft::Aircraft& aircraft,
                                      const pilot::PilotGainSchedule* gains, const BenchOptions& o, bool& identical) {
  nlohmann::ordered_json c;
  c["coupling"] = spec.coupling == trial::Coupling::kMultiElement ? "multi-element" : "mass-point";
  c["turbulence_terms"] = spec.turbulence ? spec.turbulence_terms : 0;
  const ClosedLoop trims = FlyClosedLoop(spec, wake, aircraft, gains, o.trials, 0, false);
  const ClosedLoop scalar = FlyClosedLoop(spec, wake, aircraft, gains, o.trials, o.steps, true);
  const ClosedLoop packed = FlyClosedLoop(spec, wake, aircraft, gains, o.trials, o.steps, false);
  const bool same = SameMetrics(scalar.results, packed.results);
  identical = identical && same;
  std::size_t completed = 0, bytes = 0;
  bool counted = true;
  for (const trial::TrialResult& r : packed.results) {
    completed += r.status == trial::TrialStatus::kCompleted;
    if (r.working_bytes) bytes = std::max(bytes, *r.working_bytes);
    else counted = false;
  }
  // Steps flown beyond the trim's: a run of n steps flies steps 0..n (n + 1 wake samples, n model steps).
  const double trial_steps = static_cast<double>(o.trials) * o.steps;
  const double scalar_s = std::max(scalar.seconds - trims.seconds, 1e-9), packed_s = std::max(packed.seconds - trims.seconds, 1e-9);
  c["trials_completed"] = completed;
  c["trim_and_setup_ms_per_trial"] = 1e3 * trims.seconds / o.trials;
  c["scalar_trial_steps_per_s"] = trial_steps / scalar_s;
  c["simd_trial_steps_per_s"] = trial_steps / packed_s;
  c["simd_over_scalar"] = scalar_s / packed_s;
  c["scalar_us_per_trial_step"] = 1e6 * scalar_s / trial_steps;
  c["simd_us_per_trial_step"] = 1e6 * packed_s / trial_steps;
  if (counted) c["bytes_per_trial"] = bytes;
  else c["bytes_per_trial"] = nullptr;
  c["metrics_bit_identical"] = same;
  return c;
}

int RunBench(const BenchOptions& o) {
  if (o.trials < 1) throw InputError("--trials", std::to_string(o.trials), "must be >= 1");
  if (o.steps < 1) throw InputError("--steps", std::to_string(o.steps), "must be >= 1");
  const trial::TrialSpec spec = trial::LoadTrialSpec(o.trial);
  rotorcraft::Aircraft aircraft = rotorcraft::LoadAircraft(spec.aircraft);
  if (!o.quadrature.empty()) OverrideQuadrature(o.quadrature, aircraft.main_rotor);
  const airwake::ShipDatabase db = airwake::LoadShipDatabase(spec.ship_database);
  const airwake::AirwakeModel wake(db);
  std::optional<fits::PilotDesign> design;
  if (spec.pilot == trial::PilotType::kMultiLoop) design.emplace(fits::SynthesizePilotGains(aircraft, spec.pilot_design));
  const pilot::PilotGainSchedule* gains = design ? &design->schedule : nullptr;

  const int width = kernels::RotorcraftBatchWidth();
  nlohmann::ordered_json j;
  j["trial_file"] = o.trial;
  j["aircraft"] = aircraft.name;
  j["isa"] = kernels::KernelInstructionSet();
  j["lanes"] = width;
  j["trials"] = o.trials;
  j["padded_lanes"] = kernels::MakeRotorcraftBatch(static_cast<std::size_t>(o.trials), width).lanes;
  j["steps"] = o.steps;
  j["time_step_s"] = spec.time_step_s;
  j["rotor_quadrature"] = rotorcraft::RotorQuadratureName(aircraft.main_rotor.quadrature);
  bool identical = true;
  trial::TrialSpec mass_point = spec;
  mass_point.coupling = trial::Coupling::kMassPoint;
  if (mass_point.phase == trial::TurbulencePhase::kConvected) mass_point.phase = trial::TurbulencePhase::kIdentical;
  nlohmann::ordered_json loop = nlohmann::ordered_json::array();
  loop.push_back(ClosedLoopCase(spec, wake, aircraft, gains, o, identical));
  if (spec.coupling == trial::Coupling::kMultiElement) loop.push_back(ClosedLoopCase(mass_point, wake, aircraft, gains, o, identical));
  j["closed_loop"] = loop;

  nlohmann::ordered_json model;
  model["bytes_per_lane"] = kernels::RotorcraftBatch::BytesPerLane();
  for (const bool multi : {false, true}) {
    const kernels::RotorcraftBatch start = TrimmedBatch(aircraft, o.trials, width, multi);
    const Timing scalar = TimeBatch(aircraft, start, o.steps, true), packed = TimeBatch(aircraft, start, o.steps, false);
    const bool same = BitIdentical(scalar.result.state, packed.result.state) && BitIdentical(scalar.result.loads, packed.result.loads);
    identical = identical && same;
    nlohmann::ordered_json c;
    c["scalar_trial_steps_per_s"] = scalar.trial_steps_per_s;
    c["simd_trial_steps_per_s"] = packed.trial_steps_per_s;
    c["simd_over_scalar"] = packed.trial_steps_per_s / scalar.trial_steps_per_s;
    c["scalar_us_per_trial_step"] = 1e6 / scalar.trial_steps_per_s;
    c["simd_us_per_trial_step"] = 1e6 / packed.trial_steps_per_s;
    c["bit_identical"] = same;
    model[multi ? "multi_element_air" : "mass_point_air"] = c;
  }
  j["model_only"] = model;
  const kernels::Fp64Peak peak = kernels::MeasureFp64Peak(1.0);
  nlohmann::ordered_json p;
  p["add_multiply_gflops"] = 1e-9 * peak.add_multiply_flops_per_s;
  if (peak.fused_flops_per_s) p["fused_multiply_add_gflops"] = 1e-9 * *peak.fused_flops_per_s;
  else p["fused_multiply_add_gflops"] = nullptr;
  j["fp64_peak_per_core"] = p;
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("deckwake bench: %s, %s SIMD (%d lanes), %d trials (%d lanes padded), %d steps of %g s, rotor %s\n", aircraft.name.c_str(),
                kernels::KernelInstructionSet(), width, o.trials, j["padded_lanes"].get<int>(), o.steps, spec.time_step_s,
                j["rotor_quadrature"].get<std::string>().c_str());
    std::printf("  closed loop (%s: wake, turbulence, pilot, model, metrics; trims apart):\n", o.trial.c_str());
    for (const auto& c : j["closed_loop"]) {
      std::printf("  %-13s %3zu terms  scalar %8.0f trial-steps/s (%6.2f us)  SIMD %8.0f trial-steps/s (%6.2f us)  x%.2f  trim %.1f ms/trial  %s B/trial  %s\n",
                  c["coupling"].get<std::string>().c_str(), c["turbulence_terms"].get<std::size_t>(), c["scalar_trial_steps_per_s"].get<double>(),
                  c["scalar_us_per_trial_step"].get<double>(), c["simd_trial_steps_per_s"].get<double>(), c["simd_us_per_trial_step"].get<double>(),
                  c["simd_over_scalar"].get<double>(), c["trim_and_setup_ms_per_trial"].get<double>(),
                  c["bytes_per_trial"].is_null() ? "-" : std::to_string(c["bytes_per_trial"].get<std::size_t>()).c_str(),
                  c["metrics_bit_identical"].get<bool>() ? "bit-identical" : "DIFFERENT");
    }
    std::printf("  model only (RK4 of the 11-DOF model, first-stage loads; %zu bytes per lane):\n", kernels::RotorcraftBatch::BytesPerLane());
    for (const char* k : {"mass_point_air", "multi_element_air"}) {
      const auto& c = j["model_only"][k];
      std::printf("  %-17s scalar %9.0f trial-steps/s (%6.2f us)  SIMD %9.0f trial-steps/s (%6.2f us)  x%.2f  %s\n", k,
                  c["scalar_trial_steps_per_s"].get<double>(), c["scalar_us_per_trial_step"].get<double>(),
                  c["simd_trial_steps_per_s"].get<double>(), c["simd_us_per_trial_step"].get<double>(), c["simd_over_scalar"].get<double>(),
                  c["bit_identical"].get<bool>() ? "bit-identical" : "DIFFERENT");
    }
    std::printf("  FP64 peak of one core at %d lanes (measured): %.1f GFLOP/s adds and multiplies (the kernels' uncontracted code)", width,
                p["add_multiply_gflops"].get<double>());
    if (peak.fused_flops_per_s) std::printf(", %.1f GFLOP/s fused multiply-adds\n", p["fused_multiply_add_gflops"].get<double>());
    else std::printf(", no fused multiply-add in this instruction set\n");
  }
  if (!identical) {
    std::fprintf(stderr, "deckwake bench: the SIMD path differs from the scalar build (a defect)\n");
    return 2;
  }
  return 0;
}

}  // namespace

void AddBenchCommand(CLI::App& app, RunStep& run) {
  static BenchOptions o;
  CLI::App* c = app.add_subcommand("bench", "Throughput on this machine: closed-loop trials and the model kernel, scalar build and SIMD path");
  c->add_option("--trial", o.trial, "Trial file flown closed loop (studies/flights/*.json); its aircraft for the model")->required();
  c->add_option("--quadrature", o.quadrature, "Main-rotor quadrature instead of the aircraft file's: gauss:8x5, midpoint:16x10");
  c->add_option("--trials", o.trials, "Trials (in batches of the lane width; the model-only batch padded to it)")->capture_default_str();
  c->add_option("--steps", o.steps, "Steps per trial per timing")->capture_default_str();
  c->add_flag("--json", o.json, "Print JSON instead of text");
  c->callback([&run] { run = [] { return RunBench(o); }; });
}

}  // namespace deckwake::cli
