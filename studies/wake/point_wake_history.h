#pragma once
// The air-wake seen at one point of the ship frame over time: mean plus synthesised turbulence,
// sample by sample, with the ship moving if a motion is given. This is what `deckwake wake` writes,
// and what a user checks a trial's wake against.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/airwake/airwake_model.h"
#include "engine/ship/ship_motion.h"
#include "engine/turbulence/high_frequency_correction.h"
#include "engine/turbulence/sum_of_cosines.h"
#include "engine/turbulence/turbulence_method.h"

namespace deckwake::wake {

enum class PsdMode {
  kInterpolated,  ///< PSDs interpolated at the point (seed 000 sec. 3.1 b)
  kZones,         ///< characteristic PSDs per zone, computed once (seed 000 sec. 5, real time)
};

struct PointWakeRequest {
  airwake::WindCondition condition;
  ship::ShipMotion motion;          ///< none by default
  double static_bank_rad = 0;       ///< [rad] bank of a ship without motion (--phi-deg)
  Vec3d p_SQ_S;                     ///< [m] the point, in S
  double duration_s = 60;           ///< [s]
  double rate_hz = 20;              ///< [Hz] samples per second
  std::uint64_t seed = 1;
  std::uint64_t trial_id = 0;
  std::size_t term_count = 256;
  double min_frequency_hz = 0;      ///< [Hz] 0: chosen (docs/turbulence_synthesis.md)
  double max_frequency_hz = 0;      ///< [Hz] 0: chosen
  PsdMode psd_mode = PsdMode::kInterpolated;
  turbulence::TurbulenceMethod method = turbulence::TurbulenceMethod::kCosines;  ///< filters: a fitted database
  turbulence::HighFrequencyCorrection high_frequency;  ///< seed 001's band-pass correction (filters only)
};

struct PointWakeSample {
  double t_s = 0;
  Vec3d va_S;       ///< [m/s] total: mean + turbulence
  Vec3d mean_S;     ///< [m/s] mean
  airwake::Domain domain = airwake::Domain::kBoundaryLayerOnly;
};

struct PointWakeHistory {
  std::vector<PointWakeSample> samples;
  airwake::WakeState initial_state;           ///< the condition resolved at t = 0
  turbulence::SynthesisOptions synthesis;     ///< as used (band chosen if not given)
  std::vector<double> psd_frequency_hz;       ///< target PSD at the point at t = 0 ...
  std::vector<double> psd_S[3];               ///< ... [(m/s)^2/Hz] u, v, w
};

/// @throws InputError for an invalid request (non-positive duration or rate, a motion history too
///   short for the duration, synthesis options out of range; filters on a database without fits, or
///   with a failed fit at a node the point uses; filters with zones).
PointWakeHistory ComputePointWakeHistory(const airwake::AirwakeModel& model, const PointWakeRequest& request);

}  // namespace deckwake::wake
