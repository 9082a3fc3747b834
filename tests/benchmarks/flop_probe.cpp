// The program whose floating-point operations tests/benchmarks/count_flops.py counts under callgrind:
//   deckwake_flop_probe TRIAL_FILE STEPS [mass-point] [gauss|midpoint AZIMUTH RADIAL]
// It flies one batch of the kernels' pack width (seeds seed, seed + 1, ...) of STEPS steps each (no
// samples recorded) through the scalar reference build of the kernel (trial::RunTrialBatch with
// TrialOptions::scalar_kernel), the way the study runner flies a batch: wake sampling and turbulence, the pilot, the model's RK4 step, the metrics. "mass-point"
// flies it at the mass-point coupling (convected phase becomes identical, as `deckwake bench` does);
// the quadrature arguments replace the aircraft file's main-rotor quadrature. Run at two step counts,
// the difference is the steps' own work, free of set-up and trim. Prints the number of trials, which
// the counter divides by.
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "engine/airwake/database_io.h"
#include "engine/rotorcraft/aircraft_io.h"
#include "fits/pilot_gain_synthesis.h"
#include "kernels/rotorcraft_batch.h"
#include "studies/trial/flight_trial.h"
#include "studies/trial/trial_metrics.h"
#include "studies/trial/trial_spec.h"

int main(int argc, char** argv) {
  using namespace deckwake;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s TRIAL_FILE STEPS [mass-point] [gauss|midpoint AZIMUTH RADIAL]\n", argv[0]);
    return 2;
  }
  trial::TrialSpec spec = trial::LoadTrialSpec(argv[1]);
  const int steps = std::atoi(argv[2]);
  rotorcraft::Aircraft aircraft = rotorcraft::LoadAircraft(spec.aircraft);
  for (int a = 3; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "mass-point") {
      spec.coupling = trial::Coupling::kMassPoint;
      if (spec.phase == trial::TurbulencePhase::kConvected) spec.phase = trial::TurbulencePhase::kIdentical;
    } else if ((arg == "gauss" || arg == "midpoint") && a + 2 < argc) {
      rotorcraft::SetRotorQuadrature(aircraft.main_rotor,
                                     arg == "gauss" ? rotorcraft::RotorQuadrature::RadialRule::kGauss : rotorcraft::RotorQuadrature::RadialRule::kMidpoint,
                                     std::atoi(argv[a + 1]), std::atoi(argv[a + 2]));
      a += 2;
    } else {
      std::fprintf(stderr, "%s: unknown argument %s\n", argv[0], arg.c_str());
      return 2;
    }
  }
  spec.duration_s = steps * spec.time_step_s;
  const airwake::ShipDatabase db = airwake::LoadShipDatabase(spec.ship_database);
  const airwake::AirwakeModel wake(db);
  std::optional<fits::PilotDesign> design;
  if (spec.pilot == trial::PilotType::kMultiLoop) design.emplace(fits::SynthesizePilotGains(aircraft, spec.pilot_design));
  trial::TrialOptions options;
  options.record_samples = false;
  options.gains = design ? &design->schedule : nullptr;
  options.scalar_kernel = true;
  // One full batch (no padding lane, which the scalar build would fly too): seeds seed .. seed + width - 1.
  std::vector<trial::TrialSpec> specs(static_cast<std::size_t>(kernels::RotorcraftBatchWidth()), spec);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    specs[i].seed = spec.seed + i;
    specs[i].trial_id = i;
  }
  const std::vector<trial::TrialResult> results = trial::RunTrialBatch(specs, wake, aircraft, options);
  int completed = 0;
  for (const trial::TrialResult& r : results) completed += r.status == trial::TrialStatus::kCompleted;
  std::printf("trials %zu completed %d steps %d\n", results.size(), completed, steps);
  return completed == static_cast<int>(results.size()) ? 0 : 1;
}
