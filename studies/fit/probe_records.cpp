#include "studies/fit/probe_records.h"

#include <cmath>
#include <map>

#include "engine/core/format.h"
#include "engine/core/input_error.h"
#include "engine/io/csv_table.h"
#include "reports/csv_writer.h"
#include "studies/fit/measured_records.h"

namespace deckwake::fit {

ProbeRecords ReadProbeCsv(const std::string& probes_path, const std::string& series_path) {
  const io::CsvTable probes = io::ReadCsvTable(probes_path, {"probe", "x_m", "y_m", "z_m"});
  ProbeRecords r;
  r.source = series_path;
  std::map<long, std::size_t> index_of;
  for (std::size_t i = 0; i < probes.row_count(); ++i) {
    const double id = probes.At(i, 0);
    if (!(id >= 0) || id != std::floor(id) || id > 1e9)
      throw InputError(probes.Where(i, 0), FormatNumber(id), "must be a non-negative integer id");
    const long probe = static_cast<long>(id);
    if (index_of.count(probe))
      throw InputError(probes.Where(i, 0), FormatNumber(id), "repeats probe " + std::to_string(probe) + " (also at line " +
                                                                             std::to_string(probes.lines[index_of[probe]]) + ")");
    index_of[probe] = i;
    r.probe.push_back(probe);
    r.position_S_m.push_back({probes.At(i, 1), probes.At(i, 2), probes.At(i, 3)});
  }
  const SeriesRecord series = ReadSeriesCsv(series_path);
  r.time_step_s = series.time_step_s;
  r.velocity_mps.resize(r.probe.size());
  std::vector<std::array<bool, 3>> seen(r.probe.size(), {false, false, false});
  for (std::size_t c = 0; c < series.components.size(); ++c) {
    // Column `u_12`: component u of probe 12.
    const std::string& name = series.components[c];
    const std::string column = name;
    const int component = name.size() > 2 && name[1] == '_' ? std::string("uvw").find(name[0]) : -1;
    long probe = -1;
    if (component >= 0) {
      const std::string id = name.substr(2);
      if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos && id.size() < 10) probe = std::stol(id);
    }
    if (component < 0 || probe < 0)
      throw InputError(series_path + ":1 (column " + std::to_string(c + 2) + ")", column, "must be u_<probe>, v_<probe> or w_<probe>");
    const auto it = index_of.find(probe);
    if (it == index_of.end()) throw InputError(series_path + ":1", column, "names probe " + std::to_string(probe) + ", which " + probes_path + " does not list");
    if (seen[it->second][component]) throw InputError(series_path + ":1", column, "appears twice");
    seen[it->second][component] = true;
    r.velocity_mps[it->second][component] = series.values[c];
  }
  for (std::size_t p = 0; p < r.probe.size(); ++p)
    for (int i = 0; i < 3; ++i)
      if (!seen[p][i])
        throw InputError(series_path + ":1", std::string(1, "uvw"[i]) + "_" + std::to_string(r.probe[p]),
                         "is missing: every probe of " + probes_path + " needs its u, v and w columns");
  return r;
}

void WriteProbeCsv(const ProbeRecords& r, const std::string& probes_path, const std::string& series_path) {
  reports::CsvWriter probes(probes_path, {"probe", "x_m", "y_m", "z_m"});
  std::vector<std::string> columns{"t_s"};
  for (std::size_t p = 0; p < r.probe.size(); ++p) {
    probes.Number(static_cast<double>(r.probe[p]), "%.0f");
    for (int i = 0; i < 3; ++i) probes.Number(r.position_S_m[p][i], "%.9g");
    probes.EndRow();
    for (char c : {'u', 'v', 'w'}) columns.push_back(std::string(1, c) + "_" + std::to_string(r.probe[p]));
  }
  reports::CsvWriter series(series_path, columns);
  for (std::size_t s = 0; s < r.sample_count(); ++s) {
    series.Number(static_cast<double>(s) * r.time_step_s, "%.9g");
    for (std::size_t p = 0; p < r.probe.size(); ++p)
      for (int i = 0; i < 3; ++i) series.Number(r.velocity_mps[p][i][s], "%.9g");
    series.EndRow();
  }
  probes.Stage();
  series.Stage();
  probes.Commit();
  series.Commit();
}

}  // namespace deckwake::fit
