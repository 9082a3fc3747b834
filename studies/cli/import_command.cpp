// `deckwake import timeseries`: probe records (CSV) into a database configuration (mean grid, Welch
// PSDs, fitted filters), in a new database or a copy of an existing one.
#include <array>
#include <cstdio>
#include <sstream>
#include <string>

#include "engine/airwake/database_io.h"
#include "engine/core/input_error.h"
#include "engine/io/output_path.h"
#include "studies/cli/point_argument.h"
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

void AddImportOptions(CLI::App* cmd, ImportCommandOptions& o) {
  cmd->add_option("--free-stream-mps", o.import.free_stream_mps, "U: the records' free-stream speed [m/s]")->required();
  cmd->add_option("--model-scale", o.import.model_scale, "N: 50 for a 1/50 model, 1 for full-scale CFD")->capture_default_str();
  cmd->add_option("--wind-kt", o.import.wind_kt, "V: the full-scale relative wind the configuration stands for [kt]")->required();
  cmd->add_option("--beta-deg", o.import.beta_deg, "Relative-wind sideslip, positive from port [deg]")->required();
  cmd->add_option("--phi-deg", o.import.phi_deg, "Ship bank, positive starboard down [deg]")->capture_default_str();
  cmd->add_option("--ship", o.import.ship, "Ship description (.json) or a database folder whose ship and frames are reused");
  cmd->add_option("--from", o.import.from, "Add the configuration to a copy of this database (never modified)");
  cmd->add_option("--name", o.import.name, "Configuration name (default v<V>_b<B>[_p<P>])");
  cmd->add_option("--segment", o.import.segment, "Welch segment length [samples] (default: 1/8 of the record, a power of two)");
  cmd->add_option("--group-tolerance-db", o.import.group_tolerance_db, "Nodes within this rms shape difference share a filter")
      ->capture_default_str();
  cmd->add_option("--out", o.out, "New database directory")->required();
}

}  // namespace

void AddImportCommands(CLI::App& app, RunStep& run) {
  static ImportCommandOptions o;
  CLI::App* import = app.add_subcommand("import", "Build a database configuration from measured or computed time histories");
  import->require_subcommand(1);
  CLI::App* ts = import->add_subcommand("timeseries", "Probe records as CSV: PROBES.csv (probe,x_m,y_m,z_m in S) and SERIES.csv");
  ts->add_option("--probes", o.probes, "probe,x_m,y_m,z_m: probe ids and positions in S at the records' scale [m]")->required();
  ts->add_option("--series", o.series, "t_s, then u_<probe>,v_<probe>,w_<probe> along S axes [m/s]")->required();
  AddImportOptions(ts, o);
  ts->callback([&run] {
    run = [] {
      CheckOutput(o, {{o.probes, false}, {o.series, false}});
      return RunImport(o, fit::ReadProbeCsv(o.probes, o.series));
    };
  });

  CLI::App* foam = import->add_subcommand("openfoam", "OpenFOAM probes output: CASE/postProcessing/<function>/<time>/U, restarts stitched");
  foam->add_option("CASE", o.case_directory, "OpenFOAM case folder")->required();
  foam->add_option("--function", o.function, "Name of the probes function object")->capture_default_str();
  foam->add_option("--case-axes", o.case_axes, "The case's x, y, z as S axes, e.g. -x_S,+y_S,-z_S")->capture_default_str();
  foam->add_option("--case-origin-in-s-m", o.case_origin, "The case's origin in S [m] at the records' scale")->capture_default_str();
  AddImportOptions(foam, o);
  foam->callback([&run] {
    run = [] {
      CheckOutput(o, {{o.case_directory, false}});  // a case is a working folder: a database may be written in it
      std::array<std::string, 3> axes;
      std::stringstream in(o.case_axes);
      for (auto& a : axes)
        if (!std::getline(in, a, ',')) throw InputError("--case-axes", o.case_axes, "must be three S axes, e.g. +x_S,+y_S,+z_S");
      const Vec3d origin = ParsePoint("--case-origin-in-s-m", o.case_origin);
      const frames::DataAxes case_axes = frames::DataAxes::FromSpec(axes, origin, "--case-axes");
      return RunImport(o, fit::ReadOpenFoamProbes(o.case_directory, o.function, case_axes));
    };
  });
}

}  // namespace deckwake::cli
