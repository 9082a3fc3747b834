// Tests `deckwake check` and `deckwake run` (studies/cli/study_commands.cpp) on the shipped smoke
// study, through the real executable: byte-identical tables for 1 and 2 threads, the documented
// files and statuses, an existing run never overwritten without --force, a run directory inside an
// input refused, and a message naming the field for each malformed study field.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/deckwake_process.h"
#include "tests/support/temporary_directory.h"

namespace deckwake {
namespace {

using testing::ProcessResult;
using testing::RunDeckwake;
using testing::SpawnDeckwake;

const std::string kRoot = DECKWAKE_SOURCE_DIR;
const std::string kSmoke = kRoot + "/studies/examples/smoke.json";

TEST(DeckwakeStudyCli, RunWritesTheSameTablesForOneAndTwoThreads) {
  testing::TemporaryDirectory dir;
  ProcessResult r = RunDeckwake("run " + kSmoke + " --out " + dir.Sub("one") + " --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunDeckwake("run " + kSmoke + " --out " + dir.Sub("two") + " --threads 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"trials.csv", "envelope.csv", "envelope.json"})
    EXPECT_EQ(testing::ReadFile(dir.Sub(std::string("one/") + f)), testing::ReadFile(dir.Sub(std::string("two/") + f))) << f;
  const std::string trials = testing::ReadFile(dir.Sub("one/trials.csv"));
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 65);  // header + 32 cells x 2 trials
  for (const char* status : {",completed,", ",not_trimmed,", ",deck_contact,", ",left_area,"})
    EXPECT_NE(trials.find(status), std::string::npos) << status;
  const nlohmann::json m = nlohmann::json::parse(testing::ReadFile(dir.Sub("one/manifest.json")));
  EXPECT_EQ(m["trials"], 64);
  EXPECT_EQ(m["threads"], 1);
  EXPECT_EQ(m["seed"], 42);
  EXPECT_EQ(m["trials_by_status"]["completed"].get<int>() + m["trials_by_status"]["not_trimmed"].get<int>() +
                m["trials_by_status"]["deck_contact"].get<int>() + m["trials_by_status"]["left_area"].get<int>(),
            64);
  EXPECT_TRUE(m["input_hashes_fnv1a64"].contains(kSmoke));
  const nlohmann::json e = nlohmann::json::parse(testing::ReadFile(dir.Sub("one/envelope.json")));
  ASSERT_EQ(e["cells"].size(), 32u);
  // Two trials per cell can never pass at 5 % risk (a warning says so).
  for (const auto& cell : e["cells"]) EXPECT_NE(cell["verdict"], "pass");
  EXPECT_NE(r.output.find("cannot give any cell a pass"), std::string::npos) << r.output;
}

TEST(DeckwakeStudyCli, AnExistingRunIsNeverOverwrittenWithoutForce) {
  testing::TemporaryDirectory dir;
  std::filesystem::create_directories(dir.Sub("run"));
  testing::WriteFile(dir.Sub("run/trials.csv"), "keep me\n");
  ProcessResult r = RunDeckwake("run " + kSmoke + " --out " + dir.Sub("run") + " --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_EQ(testing::ReadFile(dir.Sub("run/trials.csv")), "keep me\n");
  r = RunDeckwake("run " + kSmoke + " --out " + dir.Sub("run") + " --quiet --force");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(testing::ReadFile(dir.Sub("run/trials.csv")), "keep me\n");
  // Inside the database folder: refused, nothing written there.
  r = RunDeckwake("run " + kSmoke + " --out " + kRoot + "/studies/ships/la_fayette_synthetic/run --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("inside the ship database"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(kRoot + "/studies/ships/la_fayette_synthetic/run"));
}

TEST(DeckwakeStudyCli, AnInputFoundBadWhileFlyingLeavesNoPartialRun) {
  // Filter turbulence on the shipped computed database at 50 kt from 15 deg: the hover's rotor
  // reaches node (0, 0, -4.4), whose u fit failed (docs/cfd_cases.md, "Fits"), which only the first
  // step of a trial finds. The run is refused naming the node, and when no trial had reached the
  // journal it leaves nothing behind: no run directory it created, nothing but the lock file in one
  // that was there, so the same --out then takes a run without --force.
  testing::TemporaryDirectory dir;
  nlohmann::json study = nlohmann::json::parse(testing::ReadFile(kRoot + "/studies/examples/cfd_hover.json"));
  study["ship_database"] = kRoot + "/studies/ships/la_fayette_cfd";
  study["aircraft"] = kRoot + "/studies/aircraft/lynx.json";
  study["turbulence"] = {{"enabled", true}, {"method", "filters"}};
  study["sweep"]["wod_deg"] = {15};
  study["trials_per_cell"] = 4;
  testing::WriteFile(dir.Sub("filters.json"), study.dump(2));
  study["turbulence"] = {{"enabled", true}, {"method", "cosines"}};
  testing::WriteFile(dir.Sub("cosines.json"), study.dump(2));
  ProcessResult r = RunDeckwake("run " + dir.Sub("filters.json") + " --out " + dir.Sub("run") + " --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("fits_v50_b15.json: node (0, 0, -4.4) component u (S axes)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("its fit failed"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.Sub("run")));
  std::filesystem::create_directories(dir.Sub("there"));
  r = RunDeckwake("run " + dir.Sub("filters.json") + " --out " + dir.Sub("there") + " --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  for (const auto& e : std::filesystem::directory_iterator(dir.Sub("there"))) EXPECT_EQ(e.path().filename(), "lock");
  r = RunDeckwake("run " + dir.Sub("cosines.json") + " --out " + dir.Sub("there") + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.Sub("there/trials.csv")));
  // Trials flown before the error stay in the journal: 0 deg first (its nodes fitted), on one
  // thread, then 15 deg stops the run. A resume that meets the same error leaves the journal as it was.
  study["turbulence"] = {{"enabled", true}, {"method", "filters"}};
  study["sweep"]["wod_deg"] = {0, 15};
  study["trials_per_cell"] = 16;
  testing::WriteFile(dir.Sub("both.json"), study.dump(2));
  r = RunDeckwake("run " + dir.Sub("both.json") + " --out " + dir.Sub("kept") + " --quiet --threads 1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("its fit failed"), std::string::npos) << r.output;
  const std::string journal = testing::ReadFile(dir.Sub("kept/journal"));
  const auto records = std::count(journal.begin(), journal.end(), '\n') - 1;  // less the header
  EXPECT_GE(records, 1) << journal;
  EXPECT_LE(records, 16) << journal;
  r = RunDeckwake("run " + dir.Sub("both.json") + " --out " + dir.Sub("kept") + " --quiet --threads 1 --resume");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(testing::ReadFile(dir.Sub("kept/journal")), journal);
}

TEST(DeckwakeStudyCli, CheckNamesTheFieldOfEachDefect) {
  testing::TemporaryDirectory dir;
  nlohmann::json good = nlohmann::json::parse(testing::ReadFile(kSmoke));
  good["ship_database"] = kRoot + "/studies/ships/la_fayette_synthetic";
  good["aircraft"] = kRoot + "/studies/aircraft/lynx.json";
  testing::WriteFile(dir.Sub("good.json"), good.dump());
  ProcessResult r = RunDeckwake("check " + dir.Sub("good.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  struct Case {
    std::function<void(nlohmann::json&)> edit;
    std::vector<std::string> needles;
  };
  const std::vector<Case> cases = {
      {[](nlohmann::json& j) { j["sweep"]["wod_deg"] = {0, 30, 190}; }, {"/sweep/wod_deg/2", "190", "(-180, 180]"}},
      {[](nlohmann::json& j) { j["sweep"]["wod_kt"] = {{"from", 40}, {"to", 20}, {"step", 5}}; }, {"/sweep/wod_kt/to", "must be >= from"}},
      {[](nlohmann::json& j) { j["sweep"]["wod_kt"] = {30, 30}; }, {"/sweep/wod_kt/1", "listed twice"}},
      {[](nlohmann::json& j) { j["trials_per_cell"] = 0; }, {"trials_per_cell", "integer"}},
      {[](nlohmann::json& j) { j["limits"][0]["metric"] = "max_position_errors_m"; }, {"/limits/0/metric", "not a trial metric"}},
      {[](nlohmann::json& j) { j["limits"][1] = {{"metric", "max_abs_roll_deg"}}; }, {"/limits/1", "exactly one of"}},
      {[](nlohmann::json& j) { j["dispersions"]["pilot_delay_s"] = {{"gaussian", {{"mean", 0.15}, {"sigma", 0.02}}}}; }, {"/dispersions/pilot_delay_s", "uniform"}},
      {[](nlohmann::json& j) { j["dispersions"]["start_dx_S_m"] = {{"uniform", {{"min", 1}, {"max", 0}}}}; }, {"/start_dx_S_m/uniform/max", "must be >= min"}},
      {[](nlohmann::json& j) { j["manoeuvre"] = nlohmann::json::array(); }, {"/manoeuvre", "at least one"}},
      {[](nlohmann::json& j) { j["manoeuvre"][1]["start"]["position_S_m"] = {-10, 0, -8}; }, {"/manoeuvre/1/start/position_S_m", "too close to stop in"}},
      {[](nlohmann::json& j) { j["manoeuvre"][2]["name"] = "hover"; }, {"/manoeuvre/2/name", "another manoeuvre"}},
      {[](nlohmann::json& j) { j["format"] = "deckwake-trial"; }, {"format", "deckwake-study"}},
      {[](nlohmann::json& j) { j["aircraft"] = "/nonexistent/lynx.json"; }, {"/nonexistent/lynx.json"}},
  };
  for (const Case& c : cases) {
    nlohmann::json j = good;
    c.edit(j);
    testing::WriteFile(dir.Sub("bad.json"), j.dump());
    r = RunDeckwake("check " + dir.Sub("bad.json"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    for (const std::string& n : c.needles) EXPECT_NE(r.output.find(n), std::string::npos) << n << "\n" << r.output;
  }
}


// Nested keys joined by '_', numbers only (trials.csv's metric columns).
void Flatten(const nlohmann::json& j, const std::string& prefix, std::map<std::string, double>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "_" + it.key();
    if (it.value().is_object()) Flatten(it.value(), key, out);
    else if (it.value().is_number()) out[key] = it.value().get<double>();
  }
}

// Splits a trials.csv line at its commas (the quoted reason comes last and is not needed).
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

TEST(DeckwakeStudyCli, ReplayGivesATrialsRowExactlyAndRefusesChangedInputs) {
  testing::TemporaryDirectory dir;
  nlohmann::json study = nlohmann::json::parse(testing::ReadFile(kSmoke));
  study["ship_database"] = kRoot + "/studies/ships/la_fayette_synthetic";
  study["aircraft"] = kRoot + "/studies/aircraft/lynx.json";
  testing::WriteFile(dir.Sub("study.json"), study.dump(2));
  ProcessResult r = RunDeckwake("run " + dir.Sub("study.json") + " --out " + dir.Sub("run") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string trials = testing::ReadFile(dir.Sub("run/trials.csv"));
  std::stringstream lines(trials);
  std::string header_line, line;
  std::getline(lines, header_line);
  const std::vector<std::string> header = Cells(header_line);
  int checked = 0;
  while (std::getline(lines, line)) {
    const std::vector<std::string> row = Cells(line);
    const std::string id = row[0], manoeuvre = row[7];
    if (row[16] != "completed" || (manoeuvre != "approach" && checked > 0)) continue;
    r = RunDeckwake("replay " + dir.Sub("run") + " --trial " + id + " --out " + dir.Sub("replay.csv") + " --metrics-out " + dir.Sub("replay.json"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::map<std::string, double> metrics;
    Flatten(nlohmann::json::parse(testing::ReadFile(dir.Sub("replay.json"))), "", metrics);
    int compared = 0;
    for (std::size_t c = 17; c < header.size() && c < row.size(); ++c) {
      if (row[c].empty() || !metrics.count(header[c])) continue;
      EXPECT_EQ(std::strtod(row[c].c_str(), nullptr), metrics[header[c]]) << "trial " << id << " " << header[c];
      ++compared;
    }
    EXPECT_GT(compared, 30) << "trial " << id;
    const std::string history = testing::ReadFile(dir.Sub("replay.csv"));
    EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), 302);  // header + 3 s at 100 Hz + 1
    if (++checked == 2) break;
  }
  EXPECT_EQ(checked, 2);  // a hover and an approach
  // A changed study: refused, with the file named.
  study["description"] = "edited after the run";
  testing::WriteFile(dir.Sub("study.json"), study.dump(2));
  r = RunDeckwake("replay " + dir.Sub("run") + " --trial 0 --out " + dir.Sub("again.csv"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("has changed since the run"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.Sub("again.csv")));
}


TEST(DeckwakeStudyCli, ThreeShardsMergeIntoTheUnshardedRun) {
  testing::TemporaryDirectory dir;
  ProcessResult r = RunDeckwake("run " + kSmoke + " --out " + dir.Sub("whole") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int k = 1; k <= 3; ++k) {
    r = RunDeckwake("run " + kSmoke + " --out " + dir.Sub("shard" + std::to_string(k)) + " --shard " + std::to_string(k) + "/3 --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.Sub("shard" + std::to_string(k) + "/envelope.csv")));  // a shard has its rows only
  }
  r = RunDeckwake("merge " + dir.Sub("shard3") + " " + dir.Sub("shard1") + " " + dir.Sub("shard2") + " --out " + dir.Sub("merged"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"trials.csv", "envelope.csv", "envelope.json", "report.html", "worst_trial.csv"})
    EXPECT_EQ(testing::ReadFile(dir.Sub(std::string("whole/") + f)), testing::ReadFile(dir.Sub(std::string("merged/") + f))) << f;
  // A missing or a repeated shard, and a bad --shard, are refused.
  r = RunDeckwake("merge " + dir.Sub("shard1") + " " + dir.Sub("shard2") + " --out " + dir.Sub("m2"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("3/3"), std::string::npos) << r.output;
  // The merged run is never written into one of its shards (with --force it would drop the shard's journal).
  const std::string shard_journal = testing::ReadFile(dir.Sub("shard1/journal"));
  r = RunDeckwake("merge " + dir.Sub("shard1") + " " + dir.Sub("shard2") + " " + dir.Sub("shard3") + " --out " + dir.Sub("shard1") + " --force");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("is the input"), std::string::npos) << r.output;
  EXPECT_EQ(testing::ReadFile(dir.Sub("shard1/journal")), shard_journal);
  r = RunDeckwake("merge " + dir.Sub("shard1") + " " + dir.Sub("shard1") + " " + dir.Sub("shard2") + " --out " + dir.Sub("m3"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("given twice"), std::string::npos) << r.output;
  // A shard of another study (the smoke study with another seed) is refused.
  nlohmann::json other = nlohmann::json::parse(testing::ReadFile(kSmoke));
  other["seed"] = 43;
  other["ship_database"] = kRoot + "/studies/ships/la_fayette_synthetic";
  other["aircraft"] = kRoot + "/studies/aircraft/lynx.json";
  testing::WriteFile(dir.Sub("other.json"), other.dump(2));
  r = RunDeckwake("run " + dir.Sub("other.json") + " --out " + dir.Sub("other2") + " --shard 2/3 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunDeckwake("merge " + dir.Sub("shard1") + " " + dir.Sub("other2") + " " + dir.Sub("shard3") + " --out " + dir.Sub("m4"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("is a shard of another study"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.Sub("m4")));
  r = RunDeckwake("run " + kSmoke + " --out " + dir.Sub("bad") + " --shard 4/3 --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
}


std::size_t LineCount(const std::string& path) {
  if (!std::filesystem::exists(path)) return 0;
  const std::string text = testing::ReadFile(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The smoke study made longer (128 trials of 6 s) for the tests that stop a run mid-way, written to
// DIR/study.json and flown once uninterrupted into DIR/whole, the tables every stopped run must
// resume to. Returns the study as written (a test may edit it).
nlohmann::json WriteLongerSmokeStudyAndItsWholeRun(const testing::TemporaryDirectory& dir) {
  nlohmann::json study = nlohmann::json::parse(testing::ReadFile(kSmoke));
  study["ship_database"] = kRoot + "/studies/ships/la_fayette_synthetic";
  study["aircraft"] = kRoot + "/studies/aircraft/lynx.json";
  study["duration_s"] = 6;
  study["trials_per_cell"] = 4;
  testing::WriteFile(dir.Sub("study.json"), study.dump(2));
  const ProcessResult r = RunDeckwake("run " + dir.Sub("study.json") + " --out " + dir.Sub("whole") + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return study;
}

TEST(DeckwakeStudyCli, AKilledRunResumesToTheUninterruptedTables) {
  // A longer smoke study (128 trials of 6 s), killed with SIGKILL once its journal holds 10 trials,
  // a torn record added as a crash mid-write would leave, then resumed.
  testing::TemporaryDirectory dir;
  nlohmann::json study = WriteLongerSmokeStudyAndItsWholeRun(dir);
  ASSERT_TRUE(std::filesystem::exists(dir.Sub("whole/trials.csv")));
  ProcessResult r;

  const std::string command = std::string(DECKWAKE_BINARY) + " run " + dir.Sub("study.json") + " --out " + dir.Sub("killed") +
                              " --threads 1 --quiet > /dev/null 2>&1 & echo $!";
  FILE* pipe = ::popen(command.c_str(), "r");
  char pid_text[32] = {};
  ASSERT_TRUE(std::fgets(pid_text, sizeof pid_text, pipe));
  ::pclose(pipe);
  const pid_t pid = static_cast<pid_t>(std::atol(pid_text));
  const std::string journal = dir.Sub("killed/journal");
  for (int i = 0; i < 2000 * testing::kBuildSlowdown && LineCount(journal) < 11; ++i) ::usleep(5000);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  ::usleep(static_cast<useconds_t>(100000 * testing::kBuildSlowdown));
  const std::size_t journalled = LineCount(journal);
  ASSERT_GE(journalled, 11u);
  ASSERT_LT(journalled, 129u) << "the run finished before it was killed";
  EXPECT_FALSE(std::filesystem::exists(dir.Sub("killed/trials.csv")));  // nothing final written
  {
    std::FILE* f = std::fopen(journal.c_str(), "a");
    std::fputs("0123456789abcdef 17,8,30,0,0,30", f);  // a torn record: no newline, wrong hash
    std::fclose(f);
  }
  // Without --resume the stopped run is kept, not overwritten.
  r = RunDeckwake("run " + dir.Sub("study.json") + " --out " + dir.Sub("killed") + " --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  r = RunDeckwake("run " + dir.Sub("study.json") + " --out " + dir.Sub("killed") + " --resume --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resuming: " + std::to_string(journalled - 1) + " trials"), std::string::npos) << r.output;
  for (const char* f : {"trials.csv", "envelope.csv", "envelope.json"})
    EXPECT_EQ(testing::ReadFile(dir.Sub(std::string("whole/") + f)), testing::ReadFile(dir.Sub(std::string("killed/") + f))) << f;
  EXPECT_EQ(LineCount(journal), 129u);  // every trial once, the torn record cut
  // A resume of another study is refused.
  study["seed"] = 43;
  testing::WriteFile(dir.Sub("study.json"), study.dump(2));
  r = RunDeckwake("run " + dir.Sub("study.json") + " --out " + dir.Sub("killed") + " --resume --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot be resumed"), std::string::npos) << r.output;
}

TEST(DeckwakeStudyCli, AStopSignalEndsTheRunResumablyAndALockKeepsOthersOut) {
  // Issue 11: SIGINT stops a run within 10 s with exit code 130, the journal flushed and the resume
  // command printed; meanwhile a second run into the same directory is refused naming the holder's
  // PID; two quick SIGTERMs stop it at once (143); each stopped run resumes to the tables of an
  // uninterrupted one. (A SIGKILLed run leaving no stale lock: the resume in the test above.)
  testing::TemporaryDirectory dir;
  WriteLongerSmokeStudyAndItsWholeRun(dir);
  ASSERT_TRUE(std::filesystem::exists(dir.Sub("whole/trials.csv")));
  ProcessResult r;

  for (const int signal : {SIGINT, SIGTERM}) {
    const std::string run = dir.Sub(signal == SIGINT ? "interrupted" : "terminated"), journal = run + "/journal";
    const pid_t pid = SpawnDeckwake({"run", dir.Sub("study.json"), "--out", run, "--threads", "1"}, run + ".log");
    ASSERT_GT(pid, 0);
    for (int i = 0; i < 2000 * testing::kBuildSlowdown && LineCount(journal) < 11; ++i) ::usleep(5000);
    ASSERT_GE(LineCount(journal), 11u);
    if (signal == SIGINT) {
      // The lock: a resume into the directory while the run holds it is refused, naming the holder.
      r = RunDeckwake("run " + dir.Sub("study.json") + " --out " + run + " --resume --quiet");
      EXPECT_EQ(r.exit_code, 1) << r.output;
      EXPECT_NE(r.output.find("is in use by another deckwake run (host "), std::string::npos) << r.output;
      EXPECT_NE(r.output.find("PID " + std::to_string(pid) + ")"), std::string::npos) << r.output;
    }
    const auto sent = std::chrono::steady_clock::now();
    ASSERT_EQ(::kill(pid, signal), 0);
    if (signal == SIGTERM) {
      ::usleep(2000);
      ::kill(pid, signal);  // the second: at once
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal instead of stopping";
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
    EXPECT_LT(stop_s, 10.0 * testing::kBuildSlowdown);
    ASSERT_LT(LineCount(journal), 129u) << "the run finished before the signal";
    EXPECT_FALSE(std::filesystem::exists(run + "/trials.csv"));
    const std::string log = testing::ReadFile(run + ".log");
    if (signal == SIGINT) {
      EXPECT_NE(log.find("--out " + run + " --resume"), std::string::npos) << log;
    }
    r = RunDeckwake("run " + dir.Sub("study.json") + " --out " + run + " --resume --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* f : {"trials.csv", "envelope.csv", "envelope.json"})
      EXPECT_EQ(testing::ReadFile(dir.Sub(std::string("whole/") + f)), testing::ReadFile(run + "/" + f)) << f << " after signal " << signal;
  }
}

TEST(DeckwakeStudyCli, AFullDiskStopsTheRunWithAMessageAndItResumes) {
  // Issue 11: a real full disk, a tmpfs of a few pages mounted in a private mount namespace
  // (unshare -rm: nothing outside sees it), under the journal (40 KiB: full mid-run) and under the
  // final tables (128 KiB: the 80 KiB journal fits, trials.csv does not). Each run stops with exit
  // code 1 and a message naming the file, not an internal error; its directory, copied out, resumes
  // to the tables of an uninterrupted run.
  if (std::system("unshare -rm true > /dev/null 2>&1") != 0) GTEST_SKIP() << "no user and mount namespaces here (unshare -rm)";
  testing::TemporaryDirectory dir;
  WriteLongerSmokeStudyAndItsWholeRun(dir);
  ASSERT_TRUE(std::filesystem::exists(dir.Sub("whole/trials.csv")));
  ProcessResult r;
  std::filesystem::create_directories(dir.Sub("mnt"));
  const std::pair<const char*, const char*> cases[] = {{"40k", "/journal: could not be written"},
                                                       {"128k", "/trials.csv: could not be written completely (disk full?)"}};
  for (const auto& [size, message] : cases) {
    const std::string copy = dir.Sub(std::string("full_") + size);
    const std::string script = "mount -t tmpfs -o size=" + std::string(size) + " tmpfs " + dir.Sub("mnt") + " && " + DECKWAKE_BINARY +
                               " run " + dir.Sub("study.json") + " --out " + dir.Sub("mnt/run") + " --quiet --threads 2 > " +
                               dir.Sub("log") + " 2>&1; echo $? > " + dir.Sub("rc") + "; cp -r " + dir.Sub("mnt/run") + " " + copy;
    ASSERT_EQ(std::system(("unshare -rm sh -c '" + script + "'").c_str()), 0) << script;
    EXPECT_EQ(testing::ReadFile(dir.Sub("rc")), "1\n") << size;
    const std::string log = testing::ReadFile(dir.Sub("log"));
    EXPECT_NE(log.find(message), std::string::npos) << size << ": " << log;
    EXPECT_EQ(log.find("internal error"), std::string::npos) << log;
    EXPECT_FALSE(std::filesystem::exists(copy + "/trials.csv"));
    r = RunDeckwake("run " + dir.Sub("study.json") + " --out " + copy + " --resume --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* f : {"trials.csv", "envelope.csv", "envelope.json"})
      EXPECT_EQ(testing::ReadFile(dir.Sub(std::string("whole/") + f)), testing::ReadFile(copy + "/" + f)) << f << " after " << size;
  }
}

}  // namespace
}  // namespace deckwake
