#include "studies/study/study_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/core/choice.h"
#include "engine/core/demand.h"
#include "engine/core/input_error.h"
#include "engine/io/atomic_file.h"

namespace deckwake::study {
namespace {

void Flatten(const nlohmann::ordered_json& j, const std::string& prefix, std::vector<std::pair<std::string, std::optional<double>>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "_" + it.key();
    if (it.value().is_object()) Flatten(it.value(), key, out);
    else if (it.value().is_number()) out.emplace_back(key, it.value().get<double>());
    else if (it.value().is_null()) out.emplace_back(key, std::nullopt);
  }
}

std::string Number(double v) {
  std::string s;
  io::AppendNumber(s, "%.17g", v);
  return s;
}

// Appends ",value" (separate appends: GCC 12 warns falsely on "," + std::string).
void Field(std::string& text, const std::string& value) {
  text += ',';
  text += value;
}

bool IsApproach(const StudyContext& c, std::size_t cell) {
  return c.study.manoeuvres[c.cells[cell].manoeuvre].manoeuvre.type == pilot::ManoeuvreType::kApproach;
}

}  // namespace

std::vector<std::string> MetricNames(const StudyContext& c) {
  bool approach = false;
  for (const ManoeuvreCase& m : c.study.manoeuvres) approach = approach || m.manoeuvre.type == pilot::ManoeuvreType::kApproach;
  TrialRecord probe;
  probe.metrics = trial::TrialMetrics{};
  probe.hold_metrics = trial::TrialMetrics{};
  std::vector<std::string> names;
  for (const auto& [name, value] : FlattenMetrics(probe, approach)) names.push_back(name);
  return names;
}

std::vector<std::pair<std::string, std::optional<double>>> FlattenMetrics(const TrialRecord& r, bool is_approach) {
  const nlohmann::ordered_json j = trial::MetricsJson(r.status, r.reason, r.metrics, r.hold_metrics, is_approach);
  std::vector<std::pair<std::string, std::optional<double>>> out;
  Flatten(j, "", out);
  return out;
}

TrialRow RowOf(const StudyContext& c, std::uint64_t id, const TrialRecord& r) {
  const std::vector<std::string> names = MetricNames(c);
  TrialRow row;
  row.id = id;
  row.draw = r.draw;
  row.status = r.status;
  row.domain = r.domain;
  row.reason = r.reason;
  const auto flat = FlattenMetrics(r, IsApproach(c, id / c.study.trials_per_cell));
  std::size_t i = 0;
  for (const std::string& n : names) {
    std::optional<double> v;
    if (i < flat.size() && flat[i].first == n) v = flat[i++].second;
    row.metrics.push_back(v);
  }
  return row;
}

std::vector<TrialRow> RowsOf(const StudyContext& c, const std::vector<TrialRecord>& records) {
  std::vector<TrialRow> rows;
  for (std::size_t id = 0; id < records.size(); ++id) rows.push_back(RowOf(c, id, records[id]));
  return rows;
}

namespace {
constexpr const char* kFixedColumns[] = {"trial_id", "cell", "wod_kt", "wod_deg", "ship_speed_kt", "wind_kt", "beta_deg", "manoeuvre",
                                         "roll_amplitude_deg", "roll_period_s", "start_dx_S_m", "start_dy_S_m", "start_dz_S_m",
                                         "start_speed_offset_kt", "pilot_delay_s", "ship_motion_phase_deg", "status", "domain", "ship_motion"};
constexpr std::size_t kFixedColumnCount = sizeof(kFixedColumns) / sizeof(kFixedColumns[0]);
}  // namespace

std::string TrialsCsv(const StudyContext& c, const std::vector<TrialRow>& rows) {
  std::string text;
  for (const char* f : kFixedColumns) {
    if (!text.empty()) text += ',';
    text += f;
  }
  for (const std::string& n : MetricNames(c)) Field(text, n);
  text += ",reason\n";
  for (const TrialRow& r : rows) {
    const std::size_t cell = r.id / c.study.trials_per_cell;
    const Cell& k = c.cells[cell];
    text += std::to_string(r.id);
    Field(text, std::to_string(cell));
    for (double v : {k.wod_kt, k.wod_deg, k.ship_speed_kt, k.wind_kt, k.beta_deg}) Field(text, Number(v));
    Field(text, c.study.manoeuvres[k.manoeuvre].name);
    for (double v : {k.roll_amplitude_deg, k.roll_period_s, r.draw.start_offset_m.x, r.draw.start_offset_m.y, r.draw.start_offset_m.z,
                     r.draw.start_speed_offset_kt, r.draw.pilot_delay_s, r.draw.ship_motion_phase_deg})
      Field(text, Number(v));
    Field(text, trial::kTrialStatusNames[static_cast<int>(r.status)]);
    Field(text, airwake::DomainName(r.domain));
    Field(text, k.ship_motion_file >= 0 ? c.study.ship_motion_files[static_cast<std::size_t>(k.ship_motion_file)] : "roll");
    for (const std::optional<double>& v : r.metrics) {
      text += ',';
      if (v) text += Number(*v);
    }
    // The reason last, quoted (it may hold commas); quotes inside doubled.
    std::string reason;
    for (char ch : r.reason) reason += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    text += ",\"";
    text += reason;
    text += "\"\n";
  }
  return text;
}

std::string TrialsCsv(const StudyContext& c, const std::vector<TrialRecord>& records) { return TrialsCsv(c, RowsOf(c, records)); }

std::string TrialsCsvRow(const StudyContext& c, const TrialRow& row) {
  std::string text = TrialsCsv(c, std::vector<TrialRow>{row});
  return text.substr(text.find('\n') + 1);
}

TrialRow ParseTrialRow(const std::string& line, const std::string& where, const StudyContext& c) {
  const std::size_t metric_count = MetricNames(c).size();
  // The reason: from the first quote to the end, unquoted.
  const std::size_t quote = line.find('"');
  if (quote == std::string::npos || line.size() < quote + 2 || line.back() != '"') throw InputError(where, "", "has no quoted reason at its end");
  std::string reason;
  for (std::size_t i = quote + 1; i + 1 < line.size(); ++i) {
    reason += line[i];
    if (line[i] == '"') ++i;  // a doubled quote
  }
  std::vector<std::string> cells;
  std::stringstream fields(line.substr(0, quote));
  std::string cell;
  while (std::getline(fields, cell, ',')) cells.push_back(cell);
  // getline drops a trailing empty field: pad to the expected count (the metrics may end empty).
  while (cells.size() < kFixedColumnCount + metric_count) cells.push_back("");
  if (cells.size() != kFixedColumnCount + metric_count) throw InputError(where, "", "has the wrong number of cells");
  auto number_of = [&](std::size_t i) {
    char* end = nullptr;
    const double v = std::strtod(cells[i].c_str(), &end);
    if (cells[i].empty() || *end != '\0' || !std::isfinite(v)) throw InputError(where, cells[i], "must be a finite number (column " + std::to_string(i + 1) + ")");
    return v;
  };
  TrialRow r;
  // A whole number in range before the cast (found by the fuzzer: a negative or huge id made the
  // conversion undefined behaviour).
  const double id = number_of(0);
  if (!(id >= 0 && id < static_cast<double>(c.cells.size() * c.study.trials_per_cell)) || id != std::floor(id))
    throw InputError(where, cells[0], "is not a trial id of this study");
  r.id = static_cast<std::uint64_t>(id);
  r.draw.start_offset_m = {number_of(10), number_of(11), number_of(12)};
  r.draw.start_speed_offset_kt = number_of(13);
  r.draw.pilot_delay_s = number_of(14);
  r.draw.ship_motion_phase_deg = number_of(15);
  const std::size_t status = ChoiceIndex(where + " status", cells[16], trial::kTrialStatusNames);
  r.status = static_cast<trial::TrialStatus>(status);
  r.domain = static_cast<airwake::Domain>(ChoiceIndex(where + " domain", cells[17], {"measured", "interpolated", "extrapolated", "boundary_layer_only"}));
  r.reason = reason;
  for (std::size_t i = 0; i < metric_count; ++i) {
    const std::size_t col = kFixedColumnCount + i;
    r.metrics.push_back(cells[col].empty() ? std::nullopt : std::optional<double>(number_of(col)));
  }
  return r;
}

std::vector<TrialRow> ReadTrialsCsv(const std::string& path, const StudyContext& c) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot be read");
  std::string expected = TrialsCsv(c, std::vector<TrialRow>{});
  expected.pop_back();  // the header line without its newline
  std::string line;
  std::getline(in, line);
  if (line != expected) throw InputError(path + ":1", "", "is not a trials.csv of this study (its header differs)");
  std::vector<TrialRow> rows;
  for (std::size_t number = 2; std::getline(in, line); ++number) rows.push_back(ParseTrialRow(line, path + ":" + std::to_string(number), c));
  return rows;
}

std::vector<CellEnvelope> ComputeEnvelope(const StudyContext& c, const std::vector<TrialRow>& rows) {
  const std::vector<std::string> names = MetricNames(c);
  std::vector<std::size_t> limit_column;
  for (const Limit& l : c.study.limits) {
    const auto it = std::find(names.begin(), names.end(), l.metric);
    if (it == names.end()) throw InputError(c.study.path + ": limits", l.metric, "is not a metric of the trials (see trials.csv's columns)");
    limit_column.push_back(static_cast<std::size_t>(it - names.begin()));
  }
  DECKWAKE_DEMAND(rows.size() == c.cells.size() * c.study.trials_per_cell);
  std::vector<CellEnvelope> cells(c.cells.size());
  for (std::size_t cell = 0; cell < c.cells.size(); ++cell) {
    CellEnvelope& e = cells[cell];
    std::vector<std::vector<double>> values(names.size());
    for (const Limit& l : c.study.limits) e.limits.push_back({l, 0, 0, {}});
    for (std::size_t k = 0; k < c.study.trials_per_cell; ++k) {
      const TrialRow& r = rows[cell * c.study.trials_per_cell + k];
      DECKWAKE_DEMAND(r.id == cell * c.study.trials_per_cell + k);
      ++e.trials;
      ++e.status_counts[static_cast<int>(r.status)];
      const bool completed = trial::IsCompletedOutcome(r.status);
      for (std::size_t i = 0; i < names.size(); ++i)
        if (completed && r.metrics[i]) values[i].push_back(*r.metrics[i]);
      for (std::size_t j = 0; j < e.limits.size(); ++j) {
        LimitResult& l = e.limits[j];
        ++l.trials;
        const std::optional<double>& v = r.metrics[limit_column[j]];
        const bool exceeds = !completed || !v || (l.limit.is_maximum ? *v > l.limit.value : *v < l.limit.value);
        l.exceedances += exceeds ? 1 : 0;
      }
    }
    for (std::size_t i = 0; i < names.size(); ++i)
      if (!values[i].empty()) e.metrics.emplace_back(names[i], reports::Summarize(values[i]));
    std::vector<reports::Interval> intervals;
    for (LimitResult& l : e.limits) {
      l.probability = reports::WilsonInterval(l.exceedances, l.trials, c.study.confidence);
      intervals.push_back(l.probability);
    }
    e.verdict = reports::CellVerdict(intervals, c.study.acceptable_risk);
  }
  return cells;
}

std::vector<CellEnvelope> ComputeEnvelope(const StudyContext& c, const std::vector<TrialRecord>& records) {
  return ComputeEnvelope(c, RowsOf(c, records));
}

std::string EnvelopeCsv(const StudyContext& c, const std::vector<CellEnvelope>& envelope) {
  std::string text = "cell,wod_kt,wod_deg,ship_speed_kt,manoeuvre,roll_amplitude_deg,roll_period_s,ship_motion,verdict,metric,count,mean,std,p50,p90,p95,p99,max,"
                     "limit_direction,limit_value,exceedances,trials,p_exceed_lower,p_exceed_upper\n";
  for (std::size_t cell = 0; cell < envelope.size(); ++cell) {
    const Cell& k = c.cells[cell];
    const CellEnvelope& e = envelope[cell];
    std::string head = std::to_string(cell);
    for (double v : {k.wod_kt, k.wod_deg, k.ship_speed_kt}) Field(head, Number(v));
    Field(head, c.study.manoeuvres[k.manoeuvre].name);
    Field(head, Number(k.roll_amplitude_deg));
    Field(head, Number(k.roll_period_s));
    Field(head, k.ship_motion_file >= 0 ? c.study.ship_motion_files[static_cast<std::size_t>(k.ship_motion_file)] : "roll");
    Field(head, reports::kVerdictNames[static_cast<int>(e.verdict)]);
    for (const auto& [name, s] : e.metrics) {
      text += head;
      Field(text, name);
      Field(text, std::to_string(s.count));
      for (double v : {s.mean, s.standard_deviation, s.p50, s.p90, s.p95, s.p99, s.max}) Field(text, Number(v));
      bool limited = false;
      for (const LimitResult& l : e.limits)
        if (l.limit.metric == name) {
          Field(text, l.limit.is_maximum ? "max" : "min");
          Field(text, Number(l.limit.value));
          Field(text, std::to_string(l.exceedances));
          Field(text, std::to_string(l.trials));
          Field(text, Number(l.probability.lower));
          Field(text, Number(l.probability.upper));
          limited = true;
          break;
        }
      text += limited ? "\n" : ",,,,,,\n";
    }
  }
  return text;
}

nlohmann::ordered_json EnvelopeJson(const StudyContext& c, const std::vector<CellEnvelope>& envelope) {
  nlohmann::ordered_json j;
  j["verdict_rule"] = "per limit, the Wilson interval of the probability of exceeding it at the study's confidence (a trial that did "
                      "not complete exceeds every limit): fail when any lower bound is above the acceptable risk, pass when every "
                      "upper bound is below it, marginal otherwise";
  j["acceptable_risk"] = c.study.acceptable_risk;
  j["confidence"] = c.study.confidence;
  j["percentiles"] = "linear interpolation between order statistics (Hyndman & Fan type 7)";
  for (std::size_t cell = 0; cell < envelope.size(); ++cell) {
    const Cell& k = c.cells[cell];
    const CellEnvelope& e = envelope[cell];
    nlohmann::ordered_json q;
    q["cell"] = cell;
    q["wod_kt"] = k.wod_kt;
    q["wod_deg"] = k.wod_deg;
    q["ship_speed_kt"] = k.ship_speed_kt;
    q["wind_kt"] = k.wind_kt;
    q["beta_deg"] = k.beta_deg;
    q["manoeuvre"] = c.study.manoeuvres[k.manoeuvre].name;
    q["roll_amplitude_deg"] = k.roll_amplitude_deg;
    q["roll_period_s"] = k.roll_period_s;
    q["ship_motion"] = k.ship_motion_file >= 0 ? c.study.ship_motion_files[static_cast<std::size_t>(k.ship_motion_file)] : "roll";
    q["verdict"] = reports::kVerdictNames[static_cast<int>(e.verdict)];
    q["trials"] = e.trials;
    for (int s = 0; s < trial::kTrialStatusCount; ++s) q["statuses"][trial::kTrialStatusNames[s]] = e.status_counts[s];
    for (const LimitResult& l : e.limits)
      q["limits"].push_back({{"metric", l.limit.metric}, {"direction", l.limit.is_maximum ? "max" : "min"}, {"value", l.limit.value},
                             {"exceedances", l.exceedances}, {"trials", l.trials}, {"p_exceed_lower", l.probability.lower},
                             {"p_exceed_upper", l.probability.upper}});
    for (const auto& [name, s] : e.metrics)
      q["metrics"][name] = {{"count", s.count}, {"mean", s.mean}, {"std", s.standard_deviation}, {"p50", s.p50}, {"p90", s.p90},
                            {"p95", s.p95}, {"p99", s.p99}, {"max", s.max}};
    j["cells"].push_back(q);
  }
  return j;
}

}  // namespace deckwake::study
