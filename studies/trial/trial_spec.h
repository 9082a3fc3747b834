#pragma once
// One open-loop trial (docs/trial_format.md): the ship database and wind, ship motion, aircraft,
// air-wake coupling, start point and flight condition, duration, time step and seed. The study
// engine will expand many of these from one study file; `deckwake fly` runs one.
#include <cstdint>
#include <string>

#include "engine/core/vec3.h"
#include "engine/io/json_file.h"
#include "engine/pilot/human_operator.h"
#include "engine/pilot/reference_trajectory.h"
#include "engine/io/output_path.h"
#include "engine/ship/ship_motion.h"
#include "engine/airwake/spectrum_refresh.h"
#include "engine/turbulence/high_frequency_correction.h"
#include "engine/turbulence/turbulence_method.h"
#include "engine/pilot/pilot_remnant.h"
#include "fits/pilot_gain_synthesis.h"

namespace deckwake::trial {

enum class Coupling { kMassPoint, kMultiElement };
/// Turbulence phase between the sampled points (seed 000 sec. 3.2 leaves it open): the same phases
/// everywhere (what seed 000 flew), independent phases per point, or convected: one field frozen in
/// the air flowing past the helicopter, seen by each point a convection time after the most upstream
/// one (scaled to the point's local turbulence level), or correlated: each point its own filter processes
/// with their noise correlated by the database's spatial correlation model (turbulence method filters only).
enum class TurbulencePhase { kIdentical, kIndependent, kConvected, kCorrelated };
/// The air a trial flies in: the ship's air-wake (mean and turbulence over the database's volume,
/// the free stream outside it), or the free stream alone everywhere (the same wind over the sea with
/// the database's boundary-layer profile and the atmosphere's turbulence, the ship's own effect left
/// out: a pilot's or an aircraft's behaviour without the wake, docs/trial_format.md).
enum class AirSource { kShipWake, kFreeStream };
/// Who flies: nobody (controls held at trim) or the multi-loop pilot (engine/pilot/multi_loop_pilot.h).
enum class PilotType { kOpenLoop, kMultiLoop };

/// [s] The default pursuit preview: the pilot's own delay plus his neuromuscular lag, 0.25 s for the
/// default human (docs/pilot_model.md, "Preview").
inline double DefaultPilotPreview(const pilot::HumanOperatorParameters& human) { return human.delay_s + human.neuromuscular_lag_s; }

struct TrialSpec {
  std::string path;                 ///< the spec file (relative paths inside it are relative to it)
  std::string ship_database, aircraft;
  double wind_kt = 0, beta_deg = 0, ship_speed_kt = 0;
  double phi_deg = 0;               ///< [deg] static ship bank (list), added to the ship motion's roll
  ship::ShipMotion ship_motion;
  std::string ship_motion_path;     ///< its file, empty when the ship does not move
  Coupling coupling = Coupling::kMassPoint;
  AirSource air = AirSource::kShipWake;
  bool turbulence = true;
  TurbulencePhase phase = TurbulencePhase::kIdentical;
  std::size_t turbulence_terms = 128;
  /// When the cosine amplitudes of a sampled point are re-evaluated (engine/airwake/spectrum_refresh.h).
  airwake::SpectrumRefreshOptions spectrum_refresh;
  turbulence::TurbulenceMethod turbulence_method = turbulence::TurbulenceMethod::kCosines;
  turbulence::HighFrequencyCorrection high_frequency;  ///< seed 001's band-pass correction (filters only)
  Vec3d start_S_m;                  ///< [m] CG start point in the ship frame S
  double speed_kt = 0, sideways_kt = 0, climb_deg = 0, heading_deg = 0;  ///< relative to the ship
  /// With a manoeuvre the start's speeds and heading above are the reference's at t = 0 (the trim's).
  bool has_manoeuvre = false;
  pilot::Manoeuvre manoeuvre;
  double approach_speed_mps = 0;    ///< [m/s] the approach's initial ground speed relative to the ship
  PilotType pilot = PilotType::kOpenLoop;
  pilot::HumanOperatorParameters human;  ///< the pilot's delay, lag and rate limits
  pilot::RemnantParameters remnant;      ///< the pilot's remnant (off unless the file asks for it)
  /// [s] pursuit preview of the reference's acceleration (multi_loop_pilot.h): by default
  /// DefaultPilotPreview of the pilot's delay and lag (docs/pilot_model.md, "Preview")
  double pilot_preview_s = DefaultPilotPreview(pilot::HumanOperatorParameters{});
  fits::PilotDesignTargets pilot_design; ///< the gain synthesis' targets (defaults, or the file's overrides)
  double duration_s = 10, time_step_s = 0.01;
  std::size_t output_every = 1;     ///< write every n-th step
  std::uint64_t seed = 1, trial_id = 0;
};

/// "mass-point" or "multi-element" (a trial file's "coupling", `deckwake trim --coupling`).
/// @throws InputError(where, text, rule) for anything else.
Coupling ParseCoupling(const std::string& where, const std::string& text);

/// @throws InputError naming the file, the field, the value and the rule.
TrialSpec LoadTrialSpec(const std::string& path);

/// The flight area (docs/valid_ranges.md): each coordinate of a point of S finite and within 1000 m
/// of the deck reference point, horizontally within 1 km of it, and, for a helicopter's position
/// (`helicopter`), not below the deck plane. @throws InputError(where, value, rule).
void CheckPointInFlightArea(const std::string& where, const Vec3d& p_S_m, bool helicopter);

/// The files and folders a trial reads (the spec, its ship database folder, aircraft and ship
/// motion): what no output of a command flying it may replace (io::RequireOutputNotAnInput).
std::vector<io::InputPath> TrialInputPaths(const TrialSpec& spec);

// The sections of a trial file, shared with the study file (studies/study/study_spec.h), which
// carries the same keys. Each @throws InputError naming the file, the field, the value and the rule.

/// `path` relative to the folder of the file `file` (unchanged when absolute).
std::string RelativeTo(const std::string& file, const std::string& path);
/// ship_database, aircraft (relative to `path`), coupling, turbulence, duration_s, time_step_s.
void ParseFlightSettings(const io::JsonObject& o, const std::string& path, TrialSpec& spec);
/// A `manoeuvre` object (sets has_manoeuvre).
void ParseManoeuvre(const io::JsonObject& manoeuvre, TrialSpec& spec);
/// A `start` object (with a manoeuvre: position_S_m and speed_kt only).
void ParseStart(const io::JsonObject& start, TrialSpec& spec);
/// The start against the manoeuvre (`owner` holds the `start`), then the trim condition from it.
void CheckManoeuvreStart(const io::JsonObject& owner, TrialSpec& spec);
/// A `pilot` object. @pre spec.has_manoeuvre and spec.time_step_s set.
void ParsePilot(const io::JsonObject& pilot, TrialSpec& spec);

/// With a manoeuvre: the trim condition (start speed, sideways speed, climb, heading) is the
/// reference's at t = 0. @pre the start suits the manoeuvre (LoadTrialSpec checks a file's).
void SetTrimConditionFromManoeuvre(TrialSpec& spec);

}  // namespace deckwake::trial
