// `deckwake import timeseries`: probe records (CSV) into a database configuration (mean grid, Welch
// PSDs, fitted filters), in a new database or a copy of an existing one.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/airwake/database_io.h"
#include "engine/core/format.h"
#include "engine/core/input_error.h"
#include "engine/io/output_path.h"
#include "studies/cli/point_argument.h"
#include "studies/cfd/case_record.h"
#include "studies/cfd/case_runner.h"
#include "studies/cli/commands.h"
#include "studies/fit/database_import.h"
#include "studies/fit/openfoam_probes.h"
#include "studies/fit/probe_records.h"

namespace deckwake::cli {
namespace {

struct ImportCommandOptions {
  std::string probes, series, out, case_directory, function = "probes", case_axes = "+x_S,+y_S,+z_S", case_origin = "0,0,0";
  fit::ImportOptions import;
};

int RunImport(const ImportCommandOptions& o, const fit::ProbeRecords& records) {
  const fit::ImportedDatabase imported = fit::ImportProbeRecords(records, o.import);
  airwake::WriteDatabaseCopy(imported.db, imported.copy_from, imported.first_new_configuration, imported.fits, o.out);
  const airwake::Configuration& c = imported.db.configurations.back();
  const nlohmann::json& s = imported.fits.back()->summary;
  std::printf("deckwake import: %zu probes x %zu samples (%s) -> configuration %s of %s\n", records.probe.size(), records.sample_count(),
              records.source.c_str(), c.name.c_str(), o.out.c_str());
  std::printf("  %g kt from %g deg, bank %g deg; records at %g m/s, scale 1/%g; %zu PSD frequencies %.4g..%.4g Hz full scale, %.1f dof\n",
              c.wind_kt, c.beta_deg, c.phi_deg, o.import.free_stream_mps, o.import.model_scale, c.psd.frequency_count(),
              c.psd.frequency_hz.front(), c.psd.frequency_hz.back(), imported.degrees_of_freedom);
  std::printf("  fits: %zu passed, %zu failed; %zu filters; within 2 dB median %.1f %% (floor %.1f %%)\n", s["passed"].get<std::size_t>(),
              s["failed"].get<std::size_t>(), s["filters"].get<std::size_t>(), 100 * s["within_2db_fraction_median"].get<double>(),
              100 * s["within_2db_floor"].get<double>());
  return 0;
}

void CheckOutput(const ImportCommandOptions& o, const std::vector<io::InputPath>& inputs) {
  std::vector<io::InputPath> all = inputs;
  all.push_back({o.import.ship, true});
  all.push_back({o.import.from, true});
  io::RequireOutputNotAnInput("--out", o.out, all);
  airwake::RequireNewDatabaseDirectory(o.out);
}

// The options a case record (deckwake cfd case) supplies: given explicitly, they must agree with it.
struct RecordedOptions {
  CLI::Option *free_stream = nullptr, *scale = nullptr, *wind = nullptr, *beta = nullptr, *axes = nullptr, *origin = nullptr, *ship = nullptr;
};

// `from_case`: the OpenFOAM importer, whose case record may supply U, N, V and beta.
RecordedOptions AddImportOptions(CLI::App* cmd, ImportCommandOptions& o, bool from_case) {
  RecordedOptions r;
  const char* recorded = from_case ? " (default: the case record's)" : "";
  r.free_stream = cmd->add_option("--free-stream-mps", o.import.free_stream_mps, std::string("U: the records' free-stream speed [m/s]") + recorded);
  r.scale = cmd->add_option("--model-scale", o.import.model_scale, "N: 50 for a 1/50 model, 1 for full-scale CFD")->capture_default_str();
  r.wind = cmd->add_option("--wind-kt", o.import.wind_kt, std::string("V: the full-scale relative wind the configuration stands for [kt]") + recorded);
  r.beta = cmd->add_option("--beta-deg", o.import.beta_deg, std::string("Relative-wind sideslip, positive from port [deg]") + recorded);
  if (!from_case) {
    r.free_stream->required();
    r.wind->required();
    r.beta->required();
  }
  cmd->add_option("--phi-deg", o.import.phi_deg, "Ship bank, positive starboard down [deg]")->capture_default_str();
  r.ship = cmd->add_option("--ship", o.import.ship, "Ship description (.json) or a database folder whose ship and frames are reused");
  cmd->add_option("--from", o.import.from, "Add the configuration to a copy of this database (never modified)");
  cmd->add_option("--name", o.import.name, "Configuration name (default v<V>_b<B>[_p<P>])");
  cmd->add_option("--segment", o.import.segment, "Welch segment length [samples] (default: 1/8 of the record, a power of two)");
  cmd->add_option("--group-tolerance-db", o.import.group_tolerance_db, "Nodes within this rms shape difference share a filter")
      ->capture_default_str();
  cmd->add_option("--out", o.out, "New database directory")->required();
  return r;
}

// A value the case record supplies: taken from it when the option is left out, refused when it differs.
void TakeRecorded(const CLI::Option* option, double& value, double recorded, const std::string& record_path) {
  if (option->count() == 0) {
    value = recorded;
    return;
  }
  if (std::abs(value - recorded) > 1e-9 * std::max(1.0, std::abs(recorded)))
    throw InputError(option->get_name(), FormatNumber(value),
                     "differs from the case record's " + FormatNumber(recorded) + " (" + record_path + "): leave the option out");
}

// The provenance of a configuration computed by a case of `deckwake cfd case`.
std::string CaseProvenance(const cfd::CaseRecord& r, const std::string& case_directory) {
  nlohmann::ordered_json p;
  p["source"] = "OpenFOAM CFD, deckwake cfd case / cfd run";
  std::string build = "unknown (no logs/ddes.log)";
  std::ifstream log(std::filesystem::path(case_directory) / "logs" / "ddes.log");
  for (std::string line; std::getline(log, line);)
    if (line.rfind("Build", 0) == 0) {
      build = line.substr(line.find(':') + 1);
      build.erase(0, build.find_first_not_of(' '));
      break;
    }
  p["solver_build"] = build;
  const nlohmann::ordered_json& d = r.details;
  p["solver_rans"] = d["solver"]["rans"];
  p["solver_ddes"] = d["solver"]["ddes"];
  p["mesh_cells"] = d["mesh"]["cells"];
  p["mesh_fine_spacing_m"] = d["mesh"]["fine_spacing_m"];
  p["rans_iterations"] = r.rans_iterations;
  p["time_step_s"] = r.time_step_s;
  p["washout_s"] = r.washout_s;
  p["washout_flow_throughs"] = d["time"]["washout_flow_throughs"];
  p["end_time_s"] = cfd::CaseEndTime(case_directory, r);
  p["probe_interval_s"] = r.probe_interval_s;
  if (d.contains("probes_decimated")) p["probes_decimated_from_interval_s"] = d["probes_decimated"]["from_probe_interval_s"];
  p["inflow"] = d["inflow"]["profile"];
  p["case_command"] = d["command"];
  return p.dump();
}

}  // namespace

void AddImportCommands(CLI::App& app, RunStep& run) {
  static ImportCommandOptions o;
  CLI::App* import = app.add_subcommand("import", "Build a database configuration from measured or computed time histories");
  import->require_subcommand(1);
  CLI::App* ts = import->add_subcommand("timeseries", "Probe records as CSV: PROBES.csv (probe,x_m,y_m,z_m in S) and SERIES.csv");
  ts->add_option("--probes", o.probes, "probe,x_m,y_m,z_m: probe ids and positions in S at the records' scale [m]")->required();
  ts->add_option("--series", o.series, "t_s, then u_<probe>,v_<probe>,w_<probe> along S axes [m/s]")->required();
  AddImportOptions(ts, o, false);
  ts->callback([&run] {
    run = [] {
      CheckOutput(o, {{o.probes, false}, {o.series, false}});
      return RunImport(o, fit::ReadProbeCsv(o.probes, o.series));
    };
  });

  CLI::App* foam = import->add_subcommand(
      "openfoam", "OpenFOAM probes output: CASE/postProcessing/<function>/<time>/U, restarts stitched; a case of `deckwake cfd case` "
                  "supplies U, V, beta, axes and ship");
  foam->add_option("CASE", o.case_directory, "OpenFOAM case folder (of `deckwake cfd case`: its ddes/ probes are read)")->required();
  foam->add_option("--function", o.function, "Name of the probes function object")->capture_default_str();
  static RecordedOptions recorded;
  recorded.axes = foam->add_option("--case-axes", o.case_axes, "The case's x, y, z as S axes, e.g. -x_S,+y_S,-z_S")->capture_default_str();
  recorded.origin = foam->add_option("--case-origin-in-s-m", o.case_origin, "The case's origin in S [m] at the records' scale")->capture_default_str();
  const RecordedOptions given = AddImportOptions(foam, o, true);
  recorded.free_stream = given.free_stream, recorded.scale = given.scale, recorded.wind = given.wind, recorded.beta = given.beta,
  recorded.ship = given.ship;
  foam->callback([&run] {
    run = [] {
      CheckOutput(o, {{o.case_directory, false}});  // a case is a working folder: a database may be written in it
      std::string probes_case = o.case_directory;
      const std::filesystem::path record_path = std::filesystem::path(o.case_directory) / cfd::kCaseRecordFile;
      if (std::filesystem::exists(record_path)) {
        const cfd::CaseRecord record = cfd::ReadCaseRecord(o.case_directory);
        TakeRecorded(recorded.free_stream, o.import.free_stream_mps, record.free_stream_mps, record_path.string());
        TakeRecorded(recorded.scale, o.import.model_scale, record.model_scale, record_path.string());
        TakeRecorded(recorded.wind, o.import.wind_kt, record.wind_kt, record_path.string());
        TakeRecorded(recorded.beta, o.import.beta_deg, record.beta_deg, record_path.string());
        if (recorded.axes->count() || recorded.origin->count())
          throw InputError(recorded.axes->count() ? "--case-axes" : "--case-origin-in-s-m", "",
                           "is given by the case record (" + record_path.string() + "): leave it out");
        o.case_axes = record.case_axes[0] + "," + record.case_axes[1] + "," + record.case_axes[2];
        o.case_origin = FormatNumber(record.case_origin_in_S_m[0]) + "," + FormatNumber(record.case_origin_in_S_m[1]) + "," +
                        FormatNumber(record.case_origin_in_S_m[2]);
        if (recorded.ship->count() == 0 && o.import.from.empty())
          o.import.ship = (std::filesystem::path(o.case_directory) / airwake::kShipDescriptionFile).string();
        o.import.provenance_json = CaseProvenance(record, o.case_directory);
        probes_case = (std::filesystem::path(o.case_directory) / "ddes").string();
      } else {
        for (const CLI::Option* required : {recorded.free_stream, recorded.wind, recorded.beta})
          if (required->count() == 0)
            throw InputError(required->get_name(), "", "is required: " + o.case_directory + " has no case record (" + cfd::kCaseRecordFile + ")");
      }
      std::array<std::string, 3> axes;
      std::stringstream in(o.case_axes);
      for (auto& a : axes)
        if (!std::getline(in, a, ',')) throw InputError("--case-axes", o.case_axes, "must be three S axes, e.g. +x_S,+y_S,+z_S");
      const Vec3d origin = ParsePoint("--case-origin-in-s-m", o.case_origin);
      const frames::DataAxes case_axes = frames::DataAxes::FromSpec(axes, origin, "--case-axes");
      return RunImport(o, fit::ReadOpenFoamProbes(probes_case, o.function, case_axes));
    };
  });
}

}  // namespace deckwake::cli
