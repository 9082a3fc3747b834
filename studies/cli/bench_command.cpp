// `deckwake bench [--json] --aircraft FILE [--quadrature RULE:AZxRAD] [--trials N] [--steps S]`: this machine's throughput of
// the batched rotorcraft kernel (kernels/rotorcraft_batch.h), in trial-steps per second on one core,
// for its scalar reference build and its SIMD path, mass-point and multi-element air, with the lane
// width, the rotor quadrature and the bytes each trial holds in the batch. The two paths must agree
// bit for bit (checked here on every lane; the command fails otherwise). Wall-clock timing of whole
// runs, best of three: a benchmark, never a test (the numbers depend on the machine and its load).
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
#include "kernels/rotorcraft_batch.h"
#include "studies/cli/commands.h"

namespace deckwake::cli {
namespace {

struct BenchOptions {
  std::string aircraft;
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
  rotor.quadrature.radial_rule = rule == "gauss" ? rotorcraft::RotorQuadrature::RadialRule::kGauss : rotorcraft::RotorQuadrature::RadialRule::kMidpoint;
  rotor.quadrature.azimuth_points = azimuth;
  rotor.quadrature.radial_points = radial;
  rotorcraft::MakeRotorQuadrature(rotor.quadrature, rotor.radius_m, rotor.root_cutout_m, rotor.tip_loss_factor);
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

Timing TimeBatch(const rotorcraft::Aircraft& aircraft, const kernels::RotorcraftBatch& start, int steps, bool scalar) {
  Timing t;
  double best = 1e300;
  for (int repeat = 0; repeat < 3; ++repeat) {
    kernels::RotorcraftBatch b = start;
    const auto t0 = std::chrono::steady_clock::now();
    kernels::AdvanceRotorcraftBatch(aircraft, b, 0.01, steps, scalar);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    t.result = std::move(b);
  }
  t.trial_steps_per_s = static_cast<double>(start.trials) * steps / best;
  return t;
}

bool BitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

int RunBench(const BenchOptions& o) {
  if (o.trials < 1) throw InputError("--trials", std::to_string(o.trials), "must be >= 1");
  if (o.steps < 1) throw InputError("--steps", std::to_string(o.steps), "must be >= 1");
  rotorcraft::Aircraft aircraft = rotorcraft::LoadAircraft(o.aircraft);
  if (!o.quadrature.empty()) OverrideQuadrature(o.quadrature, aircraft.main_rotor);
  const int width = kernels::RotorcraftBatchWidth();
  nlohmann::ordered_json j;
  j["aircraft"] = aircraft.name;
  j["isa"] = kernels::KernelInstructionSet();
  j["lanes"] = width;
  j["trials"] = o.trials;
  j["padded_lanes"] = kernels::MakeRotorcraftBatch(static_cast<std::size_t>(o.trials), width).lanes;
  j["steps"] = o.steps;
  j["time_step_s"] = 0.01;
  j["rotor_quadrature"] = rotorcraft::RotorQuadratureName(aircraft.main_rotor.quadrature);
  j["bytes_per_trial"] = kernels::RotorcraftBatch::BytesPerLane();
  j["scope"] = "rotorcraft model + RK4 + first-stage loads; wake sampling, pilot and metrics not in the kernel yet";
  bool identical = true;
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
    j[multi ? "multi_element" : "mass_point"] = c;
  }
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("deckwake bench: %s, %s SIMD (%d lanes), %d trials (%d lanes padded), %d steps of 0.01 s, rotor %s, %zu bytes per trial\n",
                aircraft.name.c_str(), kernels::KernelInstructionSet(), width, o.trials, j["padded_lanes"].get<int>(), o.steps,
                j["rotor_quadrature"].get<std::string>().c_str(), kernels::RotorcraftBatch::BytesPerLane());
    std::printf("  scope: %s\n", j["scope"].get<std::string>().c_str());
    for (const char* k : {"mass_point", "multi_element"}) {
      const auto& c = j[k];
      std::printf("  %-13s scalar %9.0f trial-steps/s (%6.2f us)  SIMD %9.0f trial-steps/s (%6.2f us)  x%.2f  %s\n", k,
                  c["scalar_trial_steps_per_s"].get<double>(), c["scalar_us_per_trial_step"].get<double>(),
                  c["simd_trial_steps_per_s"].get<double>(), c["simd_us_per_trial_step"].get<double>(), c["simd_over_scalar"].get<double>(),
                  c["bit_identical"].get<bool>() ? "bit-identical" : "DIFFERENT");
    }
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
  CLI::App* c = app.add_subcommand("bench", "Throughput of the batched rotorcraft kernel on this machine: scalar build and SIMD path");
  c->add_option("--aircraft", o.aircraft, "Aircraft file (studies/aircraft/*.json)")->required();
  c->add_option("--quadrature", o.quadrature, "Main-rotor quadrature instead of the aircraft file's: gauss:8x5, midpoint:16x10");
  c->add_option("--trials", o.trials, "Trials in the batch (padded to the lane width)")->capture_default_str();
  c->add_option("--steps", o.steps, "RK4 steps of 0.01 s per timing")->capture_default_str();
  c->add_flag("--json", o.json, "Print JSON instead of text");
  c->callback([&run] { run = [] { return RunBench(o); }; });
}

}  // namespace deckwake::cli
