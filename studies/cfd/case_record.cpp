#include "studies/cfd/case_record.h"

#include <cmath>
#include <filesystem>

#include "engine/core/format.h"
#include "engine/core/input_error.h"
#include "engine/io/json_file.h"

namespace deckwake::cfd {
namespace {
constexpr int kCaseRecordFormatVersion = 1;
}  // namespace

nlohmann::ordered_json CaseRecordJson(const CaseRecord& r) {
  nlohmann::ordered_json j;
  j["format"] = "deckwake-openfoam-case";
  j["format_version"] = kCaseRecordFormatVersion;
  j["wind_kt"] = r.wind_kt;
  j["beta_deg"] = r.beta_deg;
  j["free_stream_mps"] = r.free_stream_mps;
  j["model_scale"] = r.model_scale;
  j["reference_height_m"] = r.reference_height_m;
  j["case_axes"] = r.case_axes;
  j["case_origin_in_S_m"] = r.case_origin_in_S_m;
  j["processes"] = r.processes;
  j["rans_iterations"] = r.rans_iterations;
  j["time_step_s"] = r.time_step_s;
  j["washout_s"] = r.washout_s;
  j["end_time_s"] = r.end_time_s;
  j["probe_interval_s"] = r.probe_interval_s;
  j["restart_interval_s"] = r.restart_interval_s;
  // The rest; a record read back holds the fields above in its details too: the struct's values win.
  for (const auto& [key, value] : r.details.items())
    if (!j.contains(key)) j[key] = value;
  return j;
}

CaseRecord ReadCaseRecord(const std::string& case_directory) {
  const std::string path = (std::filesystem::path(case_directory) / kCaseRecordFile).string();
  if (!std::filesystem::exists(path))
    throw InputError(path, "", "is missing: this is not a case written by `deckwake cfd case`");
  const nlohmann::json j = io::ReadJsonFile(path);
  const io::JsonObject root(j, path);
  root.RequireFormat("deckwake-openfoam-case");
  root.RequireFormatVersion(kCaseRecordFormatVersion);
  CaseRecord r;
  r.wind_kt = root.PositiveNumber("wind_kt");
  r.beta_deg = root.Number("beta_deg");
  r.free_stream_mps = root.PositiveNumber("free_stream_mps");
  r.model_scale = root.PositiveNumber("model_scale");
  r.reference_height_m = root.PositiveNumber("reference_height_m");
  const nlohmann::json& axes = root.Array("case_axes");
  if (axes.size() != 3) throw InputError(root.FieldWhere("case_axes"), axes.dump(), "must hold three S axes");
  for (std::size_t i = 0; i < 3; ++i) {
    if (!axes[i].is_string()) throw InputError(root.ElementWhere("case_axes", i), axes[i].dump(), "must be a string such as -x_S");
    r.case_axes[i] = axes[i].get<std::string>();
  }
  const std::vector<double> origin = root.NumberArray("case_origin_in_S_m");
  if (origin.size() != 3) throw InputError(root.FieldWhere("case_origin_in_S_m"), "", "must hold three coordinates [m]");
  r.case_origin_in_S_m = {origin[0], origin[1], origin[2]};
  const auto whole = [&](const char* key, double lo, double hi) {
    const double v = root.Number(key);
    if (!(v >= lo && v <= hi) || v != std::floor(v))
      throw InputError(root.FieldWhere(key), FormatNumber(v), "must be a whole number in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]");
    return static_cast<int>(v);
  };
  r.processes = whole("processes", 1, 256);
  r.rans_iterations = whole("rans_iterations", 1, 100000);
  r.time_step_s = root.PositiveNumber("time_step_s");
  r.washout_s = root.Number("washout_s");
  r.end_time_s = root.PositiveNumber("end_time_s");
  r.probe_interval_s = root.PositiveNumber("probe_interval_s");
  r.restart_interval_s = root.PositiveNumber("restart_interval_s");
  // The nested fields the runner and the importer read, checked here so that a hand-edited record is
  // named, not an internal error later.
  const io::JsonObject solver = root.Object("solver"), mesh = root.Object("mesh"), time = root.Object("time"), inflow = root.Object("inflow");
  (void)solver.String("rans"), (void)solver.String("ddes"), (void)mesh.PositiveNumber("cells"), (void)mesh.PositiveNumber("fine_spacing_m");
  (void)time.Number("washout_flow_throughs"), (void)inflow.String("profile"), (void)root.String("command");
  if (root.Has("probes_decimated")) (void)root.Object("probes_decimated").PositiveNumber("from_probe_interval_s");
  r.details = io::ReadOrderedJsonFile(path);  // the fields in the record's order, as it is rewritten
  return r;
}

}  // namespace deckwake::cfd
