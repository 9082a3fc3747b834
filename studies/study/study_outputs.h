#pragma once
// A study's tables (DESIGN.md, Reproducibility): trials.csv, one row per trial with its cell, its
// draw, its status and every metric (the metrics object flattened, the axis in the name); and the
// per-cell envelope (envelope.csv, envelope.json): statistics of every metric over the cell's
// completed trials, each limit's exceedance probability with its Wilson interval (a trial that did
// not complete exceeds every limit), and the cell's verdict. Numbers are printed with round-trip
// precision (%.17g): a value read back is the value computed.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/statistics.h"
#include "studies/study/study_runner.h"

namespace deckwake::study {

/// The metrics object (trial::MetricsJson) flattened: nested keys joined by '_', nulls kept as
/// absent values; status and reason left out.
std::vector<std::pair<std::string, std::optional<double>>> FlattenMetrics(const TrialRecord& record, bool is_approach);

/// The flattened metric names of a study (one column set for every row: the hover's, and the
/// approach's hold_ ones when any manoeuvre is an approach).
std::vector<std::string> MetricNames(const StudyContext& context);

/// One trial as trials.csv holds it: its id, draw, status, reason, and its metrics in MetricNames
/// order (absent where the trial has none). Read back from the file, a row is the row written.
struct TrialRow {
  std::uint64_t id = 0;
  TrialDraw draw;
  trial::TrialStatus status = trial::TrialStatus::kCompleted;
  airwake::Domain domain = airwake::Domain::kMeasured;
  std::string reason;
  std::vector<std::optional<double>> metrics;
};
TrialRow RowOf(const StudyContext& context, std::uint64_t id, const TrialRecord& record);
std::vector<TrialRow> RowsOf(const StudyContext& context, const std::vector<TrialRecord>& records);

/// trials.csv's text: the header, then the rows in the order given.
std::string TrialsCsv(const StudyContext& context, const std::vector<TrialRow>& rows);
std::string TrialsCsv(const StudyContext& context, const std::vector<TrialRecord>& records);
/// One row's line of trials.csv (its newline included), and the row read back from such a line.
std::string TrialsCsvRow(const StudyContext& context, const TrialRow& row);
TrialRow ParseTrialRow(const std::string& line, const std::string& where, const StudyContext& context);
/// Reads a trials.csv written for this study. @throws InputError naming the line for anything else.
std::vector<TrialRow> ReadTrialsCsv(const std::string& path, const StudyContext& context);

struct LimitResult {
  Limit limit;
  std::size_t exceedances = 0, trials = 0;
  reports::Interval probability;  ///< Wilson interval of the exceedance probability
};
struct CellEnvelope {
  std::size_t trials = 0;
  std::size_t status_counts[trial::kTrialStatusCount] = {};  ///< by trial::TrialStatus
  std::vector<std::pair<std::string, reports::Summary>> metrics;  ///< over the completed trials that have the metric
  std::vector<LimitResult> limits;
  reports::Verdict verdict = reports::Verdict::kPass;
};

/// @param rows every trial of the study, in id order.
/// @throws InputError naming a limit whose metric no trial reports.
std::vector<CellEnvelope> ComputeEnvelope(const StudyContext& context, const std::vector<TrialRow>& rows);
std::vector<CellEnvelope> ComputeEnvelope(const StudyContext& context, const std::vector<TrialRecord>& records);

std::string EnvelopeCsv(const StudyContext& context, const std::vector<CellEnvelope>& envelope);
nlohmann::ordered_json EnvelopeJson(const StudyContext& context, const std::vector<CellEnvelope>& envelope);

}  // namespace deckwake::study
