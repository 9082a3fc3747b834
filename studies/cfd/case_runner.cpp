#include "studies/cfd/case_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "engine/core/format.h"
#include "engine/core/input_error.h"
#include "engine/io/json_file.h"
#include "engine/io/new_folder.h"
#include "studies/cfd/case_record.h"
#include "studies/cfd/openfoam_case.h"

namespace deckwake::cfd {
namespace {

namespace fs = std::filesystem;

// Single-quoted for the shell.
std::string Quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct StageResult {
  int exit_code = 0;  // the tool's, or 128 + signal
};

// The tool running now, in a process group of its own: a SIGINT (the terminal's Ctrl-C reaches
// deckwake alone, the tool not being in the terminal's foreground group) or a SIGTERM (a batch
// system's) is forwarded to its whole group, mpirun and its ranks included, and the run ends
// resumable once the tool has stopped.
volatile std::sig_atomic_t g_tool_group = 0;
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void ForwardStopSignal(int signal_number) {
  if (g_stop_signal == 0) g_stop_signal = signal_number;
  if (g_tool_group > 0) ::kill(-static_cast<pid_t>(g_tool_group), signal_number);
}

// Runs `command` in `folder` with OpenFOAM's environment, its output to `log`; prints progress from
// the "Time = t" lines when `end_time` > 0.
StageResult RunTool(const RunOptions& o, const std::string& stage, const fs::path& folder, const std::string& command, const fs::path& log,
                    double end_time) {
  const std::string script = "source " + Quoted(o.openfoam_bashrc) + " >/dev/null 2>&1 || { echo 'cannot source " + o.openfoam_bashrc +
                             "'; exit 97; }; cd " + Quoted(folder.string()) + " && exec " + command + " 2>&1";
  int fds[2];
  if (::pipe(fds) != 0) throw InputError(stage, command, "could not be started (no pipe)");
  struct sigaction forward {}, old_int {}, old_term {};
  forward.sa_handler = ForwardStopSignal;
  sigemptyset(&forward.sa_mask);
  ::sigaction(SIGINT, &forward, &old_int);
  ::sigaction(SIGTERM, &forward, &old_term);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execl("/bin/bash", "bash", "-c", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    throw InputError(stage, command, "could not be started (fork failed)");
  }
  ::setpgid(pid, pid);
  g_tool_group = pid;
  if (g_stop_signal != 0) ::kill(-pid, g_stop_signal);  // a signal that came before the group existed
  std::FILE* pipe = ::fdopen(fds[0], "r");
  std::ofstream out(log, std::ios::app);
  out << "### deckwake cfd run: " << command << " (in " << folder.string() << ")\n";
  char line[4096];
  int last_percent = -1;
  auto last_print = std::chrono::steady_clock::now();
  while (std::fgets(line, sizeof line, pipe)) {
    out << line;
    if (end_time > 0 && std::strncmp(line, "Time = ", 7) == 0) {
      const double t = std::atof(line + 7);
      const int percent = static_cast<int>(std::floor(100.0 * t / end_time));
      const auto now = std::chrono::steady_clock::now();
      if (percent >= last_percent + 5 || now - last_print > std::chrono::seconds(60)) {
        std::printf("  %s: time %s of %s (%d %%)\n", stage.c_str(), FormatNumber(t).c_str(), FormatNumber(end_time).c_str(), percent);
        std::fflush(stdout);
        last_percent = percent;
        last_print = now;
      }
    }
  }
  std::fclose(pipe);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  g_tool_group = 0;
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  StageResult r;
  if (g_stop_signal != 0) r.exit_code = 128 + g_stop_signal;  // mpirun may exit 1 after forwarding it
  else if (WIFSIGNALED(status)) r.exit_code = 128 + WTERMSIG(status);
  else r.exit_code = WEXITSTATUS(status);
  return r;
}

std::string LastLines(const fs::path& log, std::size_t n) {
  std::ifstream in(log);
  std::deque<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    lines.push_back(l);
    if (lines.size() > n) lines.pop_front();
  }
  std::string t;
  for (const std::string& l : lines) t += "    " + l + "\n";
  return t;
}

void WriteState(const fs::path& file, const RunState& s) {
  nlohmann::ordered_json j;
  j["format"] = "deckwake-cfd-run-state";
  j["completed"] = s.completed;
  j["end_time_s"] = s.end_time_s;
  io::WriteTextFile(file, j.dump(2) + "\n");
}

// Replaces the value of `endTime` in a controlDict (the only entry the runner ever changes, recorded
// in the run state).
void SetEndTime(const fs::path& control_dict, double end_time) {
  std::ifstream in(control_dict);
  std::string text, line;
  while (std::getline(in, line)) {
    if (line.rfind("endTime", 0) == 0) line = "endTime         " + FormatNumber(end_time) + ";";
    text += line + "\n";
  }
  io::WriteTextFile(control_dict, text);
}

}  // namespace

RunState ReadRunState(const std::string& case_directory) {
  const fs::path file = fs::path(case_directory) / kRunStateFile;
  RunState s;
  if (!fs::exists(file)) return s;
  const nlohmann::json j = io::ReadJsonFile(file.string());
  const io::JsonObject root(j, file.string());
  root.RequireFormat("deckwake-cfd-run-state");
  const nlohmann::json& completed = root.Array("completed");
  for (std::size_t i = 0; i < completed.size(); ++i) {
    if (!completed[i].is_string()) throw InputError(root.ElementWhere("completed", i), completed[i].dump(), "must be a stage name (a string)");
    s.completed.push_back(completed[i].get<std::string>());
  }
  s.end_time_s = root.NumberOr("end_time_s", 0.0);
  return s;
}

double CaseEndTime(const std::string& case_directory, const CaseRecord& record) {
  const double end = ReadRunState(case_directory).end_time_s;
  return end > 0 ? end : record.end_time_s;
}

int RunCase(const RunOptions& o) {
  const CaseRecord record = ReadCaseRecord(o.case_directory);
  const fs::path root = fs::absolute(o.case_directory);
  const fs::path state_file = root / kRunStateFile;
  RunState state = ReadRunState(o.case_directory);
  if (!state.completed.empty() && !o.resume)
    throw InputError(o.case_directory, "", "has been run already (" + std::to_string(state.completed.size()) +
                                               " stages done, run_state.json): --resume continues it, or write a new case");
  if (o.end_time_s != 0) {
    if (!std::isfinite(o.end_time_s) || o.end_time_s <= 0)
      throw InputError("--end-time-s", FormatNumber(o.end_time_s), "must be a finite time > 0 [s]");
    if (o.end_time_s <= record.washout_s)
      std::printf("deckwake cfd run: warning: --end-time-s %s ends before the wash-out (%s s): no probe will be written\n",
                  FormatNumber(o.end_time_s).c_str(), FormatNumber(record.washout_s).c_str());
  }
  if (!fs::exists(o.openfoam_bashrc))
    throw InputError("--openfoam-bashrc", o.openfoam_bashrc, "does not exist: install Debian's openfoam package (.ci/install-packages)");
  if (::geteuid() == 0) {  // Open MPI refuses root unless told
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  }
  const fs::path logs = root / "logs";
  fs::create_directories(logs);
  const fs::path rans = root / "rans", ddes = root / "ddes";
  const int n = record.processes;
  const std::string parallel = n > 1 ? "mpirun --oversubscribe -np " + std::to_string(n) + " " : "";
  const std::string parallel_flag = n > 1 ? " -parallel" : "";
  // The DDES ends on a restart write, so its last state is on disk: a requested end is rounded up.
  const double requested_end = o.end_time_s > 0 ? RoundUpToMultiple(o.end_time_s, record.restart_interval_s) : 0.0;
  if (o.end_time_s > 0 && requested_end != o.end_time_s)
    std::printf("deckwake cfd run: --end-time-s %s rounded up to %s s, a multiple of the case's restart interval (%s s)\n",
                FormatNumber(o.end_time_s).c_str(), FormatNumber(requested_end).c_str(), FormatNumber(record.restart_interval_s).c_str());
  const double ddes_end = requested_end > 0 ? requested_end : state.end_time_s > 0 ? state.end_time_s : record.end_time_s;

  struct Stage {
    std::string name;
    fs::path folder;
    std::string command;     // an OpenFOAM tool, or empty for a step of our own
    double progress_end = 0; // the solver's end time, for progress
    std::function<void()> own;
  };
  std::vector<Stage> stages;
  stages.push_back({"mesh", rans, "blockMesh", 0, {}});
  stages.push_back({"check", rans, "checkMesh", 0, {}});
  if (n > 1) stages.push_back({"rans-decompose", rans, "decomposePar -force", 0, {}});
  stages.push_back({"rans", rans, parallel + "simpleFoam" + parallel_flag, static_cast<double>(record.rans_iterations), {}});
  if (n > 1) stages.push_back({"rans-reconstruct", rans, "reconstructPar -latestTime", 0, {}});
  stages.push_back({"map-mesh", ddes, "", 0, [&] {
                      fs::remove_all(ddes / "constant" / "polyMesh");
                      fs::copy(rans / "constant" / "polyMesh", ddes / "constant" / "polyMesh", fs::copy_options::recursive);
                    }});
  stages.push_back({"map", ddes, "mapFields ../rans -consistent -sourceTime latestTime", 0, {}});
  if (n > 1) stages.push_back({"ddes-decompose", ddes, "decomposePar -force", 0, {}});
  stages.push_back({"ddes-end-time", ddes, "", 0, [&] { SetEndTime(ddes / "system" / "controlDict", ddes_end); }});
  stages.push_back({"ddes", ddes, parallel + "pimpleFoam" + parallel_flag, ddes_end, {}});
  if (n > 1) stages.push_back({"ddes-reconstruct", ddes, "reconstructPar -latestTime", 0, {}});

  // A new end time reopens the DDES (a longer average); the stages before it stay done. A computed
  // DDES cannot be shortened (its fields and probes already reach further).
  if (state.Done("ddes") && ddes_end < state.end_time_s)
    throw InputError("--end-time-s", FormatNumber(o.end_time_s),
                     "is before the end already computed (" + FormatNumber(state.end_time_s) + " s): a run is extended, never shortened");
  if (state.end_time_s != 0 && state.end_time_s != ddes_end)
    std::erase_if(state.completed, [](const std::string& s) { return s == "ddes-end-time" || s == "ddes" || s == "ddes-reconstruct"; });
  state.end_time_s = ddes_end;

  std::printf("deckwake cfd run: %s (%g kt from %g deg, %d process%s)\n", o.case_directory.c_str(), record.wind_kt, record.beta_deg, n,
              n > 1 ? "es" : "");
  for (const Stage& s : stages) {
    if (state.Done(s.name)) {
      std::printf("  %s: done before\n", s.name.c_str());
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    const fs::path log = logs / (s.name + ".log");
    if (s.own) {
      s.own();
    } else {
      std::printf("  %s: %s (log %s)\n", s.name.c_str(), s.command.c_str(), log.string().c_str());
      std::fflush(stdout);
      const StageResult r = RunTool(o, s.name, s.folder, s.command, log, s.progress_end);
      if (r.exit_code == 128 + SIGINT || r.exit_code == 128 + SIGTERM) {
        std::fprintf(stderr, "deckwake cfd run: stopped in stage %s; continue with: deckwake cfd run %s --resume\n", s.name.c_str(),
                     o.case_directory.c_str());
        return r.exit_code;
      }
      bool failed = r.exit_code != 0;
      if (!failed && s.name == "check") {  // checkMesh exits 0 even when a check fails
        std::ifstream in(log);
        for (std::string l; std::getline(in, l);)
          if (l.find("Failed ") != std::string::npos && l.find("mesh checks") != std::string::npos) failed = true;
      }
      if (failed) {
        std::fprintf(stderr, "deckwake cfd run: error: stage %s failed (%s, exit %d); the end of %s:\n%s", s.name.c_str(), s.command.c_str(),
                     r.exit_code, log.string().c_str(), LastLines(log, 15).c_str());
        return 5;
      }
    }
    state.completed.push_back(s.name);
    WriteState(state_file, state);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("  %s: done in %.1f s\n", s.name.c_str(), seconds);
    std::fflush(stdout);
  }
  std::printf("deckwake cfd run: complete; import with: deckwake import openfoam %s --out DB\n", o.case_directory.c_str());
  return 0;
}

}  // namespace deckwake::cfd
