// `deckwake trim`: trim the rotorcraft model in free air, one condition or a speed sweep.
#include <cmath>
#include <complex>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "engine/airwake/database_io.h"
#include "engine/core/format.h"
#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "engine/io/output_path.h"
#include "engine/rotorcraft/aircraft_io.h"
#include "fits/linearization.h"
#include "fits/trim.h"
#include "reports/csv_writer.h"
#include "studies/cli/commands.h"
#include "studies/cli/point_argument.h"
#include "studies/trial/flight_trial.h"
#include "studies/wake/wind_condition_input.h"

namespace deckwake::cli {
namespace {

struct TrimOptions {
  std::string aircraft, sweep, out;
  double speed_kt = 0, sideways_kt = 0, climb_deg = 0, heading_deg = 0;
  bool json = false;
  // In a ship's air-wake (frozen mean), speeds relative to the ship:
  std::string db, at, coupling = "mass-point";
  double wind_kt = 0, beta_deg = 0, phi_deg = 0, ship_speed_kt = 0;
};

void AddFlightConditionOptions(CLI::App* c, TrimOptions& o) {
  c->add_option("--aircraft", o.aircraft, "Aircraft file (studies/aircraft/*.json)")->required();
  c->add_option("--speed-kt", o.speed_kt, "Forward speed [kt]: airspeed in free air, relative to the ship with --db")->capture_default_str();
  c->add_option("--sideways-kt", o.sideways_kt, "Sideways speed, to the right [kt]")->capture_default_str();
  c->add_option("--climb-deg", o.climb_deg, "Flight-path angle, climb positive [deg]")->capture_default_str();
  c->add_option("--heading-deg", o.heading_deg, "Heading [deg]")->capture_default_str();
  CLI::Option* db = c->add_option("--db", o.db, "Ship database: trim in its frozen mean air-wake at --at");
  // Each of these applies only in a ship's air-wake: without --db it is an error, not ignored.
  c->add_option("--wind-kt", o.wind_kt, "With --db: true wind speed [kt]")->capture_default_str()->needs(db);
  c->add_option("--beta-deg", o.beta_deg, "With --db: true wind direction off the bow, positive from port [deg]")->capture_default_str()->needs(db);
  c->add_option("--phi-deg", o.phi_deg, "With --db: ship bank, positive starboard down [deg]")->capture_default_str()->needs(db);
  c->add_option("--ship-speed-kt", o.ship_speed_kt, "With --db: ship speed [kt]")->capture_default_str()->needs(db);
  c->add_option("--at", o.at, "With --db: CG position X,Y,Z in S [m]")->needs(db);
  c->add_option("--coupling", o.coupling, "With --db: mass-point or multi-element")->capture_default_str()->needs(db);
}

nlohmann::ordered_json ToJson(const rotorcraft::Aircraft& a, const fits::TrimResult& t) {
  using namespace rotorcraft;
  using units::RadToDeg;
  nlohmann::ordered_json j;
  j["converged"] = t.converged;
  j["failure"] = t.failure;
  j["residual"] = t.residual;
  j["iterations"] = t.iterations;
  j["collective_deg"] = RadToDeg(t.controls[control::kCollective]);
  j["collective_075_deg"] = RadToDeg(t.controls[control::kCollective] + 0.75 * a.main_rotor.twist_rad);
  j["long_cyclic_deg"] = RadToDeg(t.controls[control::kLongitudinalCyclic]);
  j["lat_cyclic_deg"] = RadToDeg(t.controls[control::kLateralCyclic]);
  j["pedal_deg"] = RadToDeg(t.controls[control::kPedal]);
  j["pitch_deg"] = RadToDeg(t.pitch_rad);
  j["roll_deg"] = RadToDeg(t.roll_rad);
  j["control_margins_pct"] = {{"collective", t.control_margins_pct[0]},
                              {"longitudinal_cyclic", t.control_margins_pct[1]},
                              {"lateral_cyclic", t.control_margins_pct[2]},
                              {"pedal", t.control_margins_pct[3]}};
  if (t.has_sticks) {
    nlohmann::ordered_json sticks;
    for (int i = 0; i < rotorcraft::kStickCount; ++i) sticks[rotorcraft::kStickNames[i]] = t.sticks_pct[i];
    j["stick_pct"] = sticks;
  }
  j["main_rotor_power_kw"] = t.main_rotor_power_w / 1000.0;
  j["tail_rotor_power_kw"] = t.tail_rotor_power_w / 1000.0;
  j["engine_power_kw"] = t.engine_power_w / 1000.0;
  j["thrust_coefficient"] = t.thrust_coefficient;
  j["flapping_deg"] = {{"beta0", RadToDeg(t.state[state::kFlap])},
                       {"beta1c", RadToDeg(t.state[state::kFlap + 1])},
                       {"beta1s", RadToDeg(t.state[state::kFlap + 2])}};
  j["inflow"] = {{"lambda0", t.state[state::kInflow]}, {"lambda_s", t.state[state::kInflow + 1]},
                 {"lambda_c", t.state[state::kInflow + 2]}};
  j["rotor_speed_rad_s"] = t.state[state::kRotorSpeed];
  return j;
}

fits::FlightCondition Condition(const TrimOptions& o, double speed_kt) {
  fits::FlightCondition c;
  c.forward_speed_mps = units::KnotsToMps(speed_kt);
  c.sideways_speed_mps = units::KnotsToMps(o.sideways_kt);
  c.climb_angle_rad = units::DegToRad(o.climb_deg);
  c.heading_rad = units::DegToRad(o.heading_deg);
  return c;
}

// The checks `trim` and `linearize` run on their flight-condition options before any work.
// The trim speeds' range (docs/valid_ranges.md), for --speed-kt and --sweep-kt alike.
constexpr double kMinTrimSpeedKt = -60, kMaxTrimSpeedKt = 200;

void CheckFlightConditionOptions(const TrimOptions& o) {
  for (auto [name, v] : {std::pair{"--speed-kt", o.speed_kt}, {"--sideways-kt", o.sideways_kt}, {"--climb-deg", o.climb_deg},
                         {"--heading-deg", o.heading_deg}})
    if (!std::isfinite(v)) throw InputError(name, std::to_string(v), "must be finite");
  if (std::abs(o.climb_deg) >= 60) throw InputError("--climb-deg", std::to_string(o.climb_deg), "must lie in (-60, 60)");
  // The ranges of docs/valid_ranges.md.
  if (o.speed_kt < kMinTrimSpeedKt || o.speed_kt > kMaxTrimSpeedKt)
    throw InputError("--speed-kt", FormatNumber(o.speed_kt), "must lie in [-60, 200] kt");
  if (std::abs(o.sideways_kt) > 60) throw InputError("--sideways-kt", FormatNumber(o.sideways_kt), "must lie in [-60, 60] kt");
  if (std::abs(o.heading_deg) > 360) throw InputError("--heading-deg", FormatNumber(o.heading_deg), "must lie in [-360, 360] deg");
  if (o.db.empty()) {
    if (!o.at.empty()) throw InputError("--at", o.at, "needs --db (a point of the ship frame)");
    return;
  }
  if (o.at.empty()) throw InputError("--at", "", "is required with --db: where the helicopter is trimmed, X,Y,Z in S");
  trial::CheckPointInFlightArea("--at", ParsePoint("--at", o.at), /*helicopter=*/true);  // as a trial's start
  trial::ParseCoupling("--coupling", o.coupling);
  wake::CheckWindConditionInput({o.wind_kt, o.beta_deg, o.phi_deg, o.ship_speed_kt}, wake::CommandLineOption);
}

// Trim in free air, or with --db in the ship's frozen mean air-wake (options checked first).
fits::TrimResult TrimFor(const TrimOptions& o, const rotorcraft::Aircraft& aircraft, double speed_kt, fits::FlightCondition* used) {
  if (o.db.empty()) {
    *used = Condition(o, speed_kt);
    return fits::Trim(aircraft, *used);
  }
  trial::TrialSpec spec;
  spec.wind_kt = o.wind_kt;
  spec.beta_deg = o.beta_deg;
  spec.phi_deg = o.phi_deg;
  spec.ship_speed_kt = o.ship_speed_kt;
  spec.coupling = trial::ParseCoupling("--coupling", o.coupling);
  spec.turbulence = false;
  spec.start_S_m = ParsePoint("--at", o.at);
  spec.speed_kt = speed_kt;
  spec.sideways_kt = o.sideways_kt;
  spec.climb_deg = o.climb_deg;
  spec.heading_deg = o.heading_deg;
  // Loaded once per path (a sweep trims many speeds in the same wake).
  static std::optional<airwake::ShipDatabase> db;
  if (!db || db->directory != o.db) db.emplace(airwake::LoadShipDatabase(o.db));
  const airwake::AirwakeModel wake(*db);
  return trial::TrimInAirwake(spec, wake, aircraft, used);
}

void PrintTable(const rotorcraft::Aircraft& a, double speed_kt, const fits::TrimResult& t) {
  const nlohmann::ordered_json j = ToJson(a, t);
  std::printf("deckwake trim: %s at %.1f kt\n", a.name.c_str(), speed_kt);
  std::printf("  %s (residual %.2e, %d iterations)%s%s\n", t.converged ? "trimmed" : "NOT TRIMMED", t.residual, t.iterations,
              t.failure.empty() ? "" : ": ", t.failure.c_str());
  for (const char* key : {"collective_deg", "collective_075_deg", "long_cyclic_deg", "lat_cyclic_deg", "pedal_deg", "pitch_deg",
                          "roll_deg", "main_rotor_power_kw", "tail_rotor_power_kw", "engine_power_kw", "thrust_coefficient"})
    std::printf("  %-22s %10.4f\n", key, j[key].get<double>());
  std::printf("  control margins [%%]    collective %.1f, longitudinal %.1f, lateral %.1f, pedal %.1f\n", t.control_margins_pct[0],
              t.control_margins_pct[1], t.control_margins_pct[2], t.control_margins_pct[3]);
  if (t.has_sticks)
    std::printf("  sticks [%%]             lateral %.1f, longitudinal %.1f, collective %.1f, pedal %.1f\n", t.sticks_pct[0],
                t.sticks_pct[1], t.sticks_pct[2], t.sticks_pct[3]);
}

std::vector<double> ParseSweep(const std::string& text) {
  const InputError bad("--sweep-kt", text, "must be FROM:TO:STEP in knots with STEP > 0 and FROM <= TO (e.g. 0:140:10)");
  double from = 0, to = 0, step = 0;
  char c1 = 0, c2 = 0;
  std::istringstream ss(text);
  if (!(ss >> from >> c1 >> to >> c2 >> step) || c1 != ':' || c2 != ':' || !ss.eof() || !(step > 0) || to < from ||
      !std::isfinite(from) || !std::isfinite(to) || (to - from) / step > 1000)
    throw bad;
  if (from < kMinTrimSpeedKt || to > kMaxTrimSpeedKt) throw InputError("--sweep-kt", text, "must lie in [-60, 200] kt (docs/valid_ranges.md)");
  std::vector<double> speeds;
  for (int k = 0; from + k * step <= to + 1e-9; ++k) speeds.push_back(from + k * step);
  return speeds;
}

int RunTrim(const TrimOptions& o) {
  CheckFlightConditionOptions(o);
  if (!o.sweep.empty() && o.out.empty()) throw InputError("--out", "", "is required with --sweep-kt (the sweep is written as CSV)");
  const std::vector<double> speeds = o.sweep.empty() ? std::vector<double>{} : ParseSweep(o.sweep);
  if (!o.sweep.empty()) {
    std::vector<io::InputPath> inputs = {{o.db, true}};
    for (const std::string& f : rotorcraft::AircraftFiles(o.aircraft)) inputs.push_back({f, false});  // a mirror's base too
    io::RequireOutputNotAnInput("--out", o.out, inputs);
  }
  const rotorcraft::Aircraft aircraft = rotorcraft::LoadAircraft(o.aircraft);
  if (speeds.empty()) {
    fits::FlightCondition used;
    const fits::TrimResult t = TrimFor(o, aircraft, o.speed_kt, &used);
    if (o.json) std::printf("%s\n", ToJson(aircraft, t).dump(2).c_str());
    else PrintTable(aircraft, o.speed_kt, t);
    return t.converged ? 0 : 4;
  }
  const std::vector<std::string> columns = {"speed_kt", "converged", "collective_deg", "collective_075_deg", "long_cyclic_deg",
                                            "lat_cyclic_deg", "pedal_deg", "pitch_deg", "roll_deg", "main_rotor_power_kw",
                                            "tail_rotor_power_kw", "engine_power_kw", "residual"};
  reports::CsvWriter csv(o.out, columns);
  int trimmed = 0;
  for (double v : speeds) {
    fits::FlightCondition used;
    const fits::TrimResult t = TrimFor(o, aircraft, v, &used);
    const nlohmann::ordered_json j = ToJson(aircraft, t);
    csv.Number(v, "%.4g").Number(t.converged ? 1 : 0, "%.0f");
    for (std::size_t c = 2; c + 1 < columns.size(); ++c) csv.Number(j[columns[c]].get<double>(), "%.6f");
    csv.Number(t.residual, "%.3e");
    csv.EndRow();
    trimmed += t.converged ? 1 : 0;
  }
  csv.Commit();
  std::printf("deckwake trim: %s, %zu speeds, %d trimmed; wrote %s\n", aircraft.name.c_str(), speeds.size(), trimmed, o.out.c_str());
  return trimmed == static_cast<int>(speeds.size()) ? 0 : 4;
}

int RunLinearize(const TrimOptions& o) {
  CheckFlightConditionOptions(o);
  if (!o.sweep.empty()) throw InputError("--sweep-kt", o.sweep, "is not available for linearize: give one --speed-kt");
  if (!o.db.empty() && o.coupling == "multi-element")
    throw InputError("--coupling", o.coupling, "linearize supports the mass-point coupling in a wake (a multi-element linearisation is not yet verified)");
  const rotorcraft::Aircraft aircraft = rotorcraft::LoadAircraft(o.aircraft);
  fits::FlightCondition condition;
  const fits::TrimResult t = TrimFor(o, aircraft, o.speed_kt, &condition);
  if (!t.converged) throw InputError("--speed-kt", std::to_string(o.speed_kt), "cannot be linearised: no trim (" + t.failure + ")");
  const fits::Linearization L = fits::Linearize(aircraft, condition, t);
  auto pairs = [](const std::vector<std::complex<double>>& e) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const auto& v : e) a.push_back({v.real(), v.imag()});
    return a;
  };
  nlohmann::ordered_json j;
  j["aircraft"] = aircraft.name;
  j["speed_kt"] = o.speed_kt;
  j["trim"] = ToJson(aircraft, t);
  j["state_names"] = L.state_names;
  j["control_names"] = L.control_names;
  j["A"] = L.A;
  j["B"] = L.B;
  j["rigid_state_names"] = L.rigid_state_names;
  j["A_rigid"] = L.A_rigid;
  j["B_rigid"] = L.B_rigid;
  j["eigenvalues"] = pairs(L.eigenvalues_rigid);
  j["eigenvalues_full"] = pairs(L.eigenvalues_full);
  // Modes: each eigenvalue with its eigenvector (largest component 1) and the states that dominate it.
  auto modes = [&](const std::vector<std::complex<double>>& values, const std::vector<std::vector<std::complex<double>>>& vectors,
                   const std::vector<std::string>& names) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < values.size(); ++k) {
      nlohmann::ordered_json m;
      m["eigenvalue"] = {values[k].real(), values[k].imag()};
      nlohmann::ordered_json shape;
      std::vector<std::string> dominant;
      for (std::size_t i = 0; i < names.size(); ++i) {
        shape[names[i]] = {vectors[k][i].real(), vectors[k][i].imag()};
        if (std::abs(vectors[k][i]) > 0.5) dominant.push_back(names[i]);
      }
      m["dominant_states"] = dominant;
      m["shape"] = shape;
      list.push_back(m);
    }
    return list;
  };
  j["modes"] = modes(L.eigenvalues_rigid, L.modes_rigid, L.rigid_state_names);
  j["modes_full"] = modes(L.eigenvalues_full, L.modes_full, L.state_names);
  auto named = [](const std::map<std::string, double>& derivatives) {
    nlohmann::ordered_json d;
    for (const auto& [name, value] : derivatives) d[name] = value;
    return d;
  };
  // Two bases (fits/linearization.h), each named, so that a published set is compared on its own;
  // both residualised from the model's low-frequency limit, the blades riding with the airframe.
  j["derivative_bases"] = {
      {"derivatives", "the model's own: every rotor state residualised (flapping, lambda0, lambda_s, lambda_c, rotor speed, "
                      "governor) in its low-frequency limit, the blades' flap inertia riding with the airframe (the hub's "
                      "angular accelerations out of the flapping); A_rigid, B_rigid, eigenvalues and modes are on this basis, "
                      "A, B, eigenvalues_full and modes_full are of the full model"},
      {"derivatives_harmonics_held", "the inflow harmonics lambda_s, lambda_c held at trim, the other rotor states residualised: "
                                     "the basis of Helisim and GenHel derivative sets"}};
  j["derivatives"] = named(L.derivatives);
  j["derivatives_harmonics_held"] = named(L.derivatives_harmonics_held);
  std::printf("%s\n", j.dump(2).c_str());
  return 0;
}

}  // namespace

void AddTrimCommand(CLI::App& app, RunStep& run) {
  static TrimOptions o;
  CLI::App* trim = app.add_subcommand("trim", "Trim the rotorcraft model (free air): one condition or a speed sweep");
  AddFlightConditionOptions(trim, o);
  CLI::Option* sweep = trim->add_option("--sweep-kt", o.sweep, "Speed sweep FROM:TO:STEP [kt], written as CSV to --out");
  trim->add_option("--out", o.out, "CSV file for --sweep-kt")->needs(sweep);
  trim->add_flag("--json", o.json, "Print one JSON object");
  trim->callback([&run] { run = [] { return RunTrim(o); }; });

  static TrimOptions l;
  CLI::App* lin = app.add_subcommand("linearize", "Linearise the rotorcraft model about a free-air trim point (JSON)");
  AddFlightConditionOptions(lin, l);
  lin->callback([&run] { run = [] { return RunLinearize(l); }; });
}

}  // namespace deckwake::cli
