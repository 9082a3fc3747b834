#include "studies/cfd/probe_decimation.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "engine/airwake/database_io.h"
#include "engine/core/format.h"
#include "engine/core/input_error.h"
#include "engine/io/atomic_file.h"
#include "engine/io/new_folder.h"
#include "studies/cfd/case_record.h"
#include "studies/cfd/case_runner.h"
#include "studies/fit/openfoam_probes.h"

namespace deckwake::cfd {
namespace {

namespace fs = std::filesystem;

// The DDES log's set-up, up to the solver's "Starting time loop": its banner (the "Build" line names
// the solver) and the models and coefficients as the solver read them (the LES delta among them), the
// evidence of how the records were computed. Bounded, should a log lack that line.
constexpr int kMaxSetUpLines = 400;
constexpr const char* kSetUpEnd = "Starting time loop";

// One probes file (studies/fit/openfoam_probes.h reads and checks it) with only the rows at
// multiples of `interval_s`: its header as written, times to 10 digits, velocities to 7.
std::string DecimatedProbes(const fs::path& file, double interval_s) {
  const fit::OpenFoamProbeFile f = fit::ReadOpenFoamProbeFile(file.string());
  std::string out;
  for (const std::string& line : f.header) out += line + "\n";
  for (std::size_t k = 0; k < f.times.size(); ++k) {
    const double m = f.times[k] / interval_s;
    if (std::abs(m - std::round(m)) > 1e-6) continue;
    io::AppendNumber(out, "%.10g", f.times[k]);
    for (std::size_t i = 0; i < f.rows[k].size(); ++i) {
      out += i % 3 == 0 ? " (" : " ";
      io::AppendNumber(out, "%.7g", f.rows[k][i]);
      if (i % 3 == 2) out += ')';
    }
    out += '\n';
  }
  return out;
}

}  // namespace

void DecimateCaseProbes(const std::string& case_directory, double rate_hz, const std::string& out) {
  CaseRecord record = ReadCaseRecord(case_directory);
  if (!std::isfinite(rate_hz) || rate_hz <= 0) throw InputError("--rate-hz", FormatNumber(rate_hz), "must be a rate > 0 [Hz]");
  const double interval = 1.0 / rate_hz, ratio = interval / record.probe_interval_s;
  if (ratio < 1 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9)
    throw InputError("--rate-hz", FormatNumber(rate_hz),
                     "must divide the case's probe rate (" + FormatNumber(1.0 / record.probe_interval_s) + " Hz) a whole number of times");
  const fs::path root(case_directory);
  const std::vector<fs::path> folders = fit::OpenFoamProbeFolders((root / "ddes").string(), "probes");
  io::RequireNewFolder(out);
  // Decimating decimated records keeps the solver's own interval. The end is the run's (run_state.json
  // holds it when --end-time-s moved it).
  if (!record.details.contains("probes_decimated"))
    record.details["probes_decimated"] = {{"from_probe_interval_s", record.probe_interval_s}, {"velocity_digits", 7}};
  record.end_time_s = CaseEndTime(case_directory, record);
  record.probe_interval_s = interval;
  io::WriteNewFolder(out, [&](const fs::path& staging) {
    io::WriteTextFile(staging / kCaseRecordFile, CaseRecordJson(record).dump(2) + "\n");
    for (const char* file : {airwake::kShipDescriptionFile, "boundary_layer.csv"}) fs::copy_file(root / file, staging / file);
    fs::create_directories(staging / "logs");
    std::ifstream log(root / "logs" / "ddes.log");
    std::string set_up, line;
    for (int i = 0; i < kMaxSetUpLines && std::getline(log, line); ++i) {
      set_up += line + "\n";
      if (line == kSetUpEnd) break;
    }
    io::WriteTextFile(staging / "logs" / "ddes.log", set_up);
    for (const fs::path& folder : folders) {
      const fs::path to = staging / "ddes" / "postProcessing" / "probes" / folder.filename();
      fs::create_directories(to);
      io::WriteTextFile(to / "U", DecimatedProbes(folder / "U", interval));
    }
  });
}

}  // namespace deckwake::cfd
