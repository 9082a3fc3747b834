#pragma once
// A study's run directory (DESIGN.md, Reproducibility): manifest.json (program version and git
// revision, build type, the study as read, the inputs' hashes, seed, trial counts by status, thread
// count, wall time and rates), trials.csv, envelope.csv and envelope.json. The tables depend only on
// the study and the build, never on the thread count or the clock (those live in the manifest). The
// files are staged and then put in place together; an existing run is never overwritten without
// --force, and a run directory may not be, or lie inside, an input.
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/study/study_outputs.h"
#include "studies/study/study_runner.h"

namespace deckwake::study {

/// The files a study reads: the study file, the aircraft file, its ship-motion files, every file of
/// the database folder.
std::vector<std::string> StudyInputFiles(const StudySpec& study);

/// Before any trial runs. @throws InputError when `dir` holds files and neither force nor resume
/// (resume needs its journal), or when it is an input or lies inside the database folder.
void CheckRunDirectory(const std::string& dir, bool force, const StudySpec& study, bool resume = false);

struct RunInfo {
  int threads = 0;
  double wall_s = 0;
  std::size_t shard = 1, shard_count = 1;  ///< this run's part: the trials with id mod shard_count = shard - 1
  std::vector<std::string> merged_from;    ///< the shard runs a merged run was made of
  int ranks = 1;                           ///< MPI ranks that flew the run (threads each)
};

/// A run's journal files: RUN/journal, and RUN/journal.rank-R of each rank of an MPI run.
std::vector<std::string> JournalFiles(const std::string& dir);
/// Removes them (a fresh run; with MPI, rank 0 before the ranks open theirs).
void RemoveJournals(const std::string& dir);
/// What a fresh run that failed before any trial reached its journal leaves: nothing. Removes RUN's
/// lock file and RUN itself when this run created RUN (`created`) and nothing else is in it; a
/// directory that was there before is left as it was, with at most the lock file (which does not
/// make it hold a run, CheckRunDirectory).
void RemoveFailedRunDirectory(const std::string& dir, bool created);
/// One journal record as Journal::Append writes it: the row's FNV-1a checksum (16 hex digits), a
/// space, the row's CSV text, a newline.
std::string JournalRecord(const std::string& row_text);
/// The whole, valid records of one journal file after its header, appended to `rows` (trials already
/// in `seen`, sized trials_per_cell x cells, skipped); returns the bytes those records and the header
/// span (a torn or corrupt record ends them). ReadJournals' reader of each file; also the fuzzer's.
/// @throws InputError for a header that is not `header`.
std::size_t RecoverJournalFile(const std::string& path, const std::string& header, const StudyContext& context,
                               std::vector<bool>& seen, std::vector<TrialRow>& rows);
/// Every trial row in the run's journal files (first record of an id kept, torn tails ignored).
/// @throws InputError for a journal of another study, other inputs, another build or shard.
std::vector<TrialRow> ReadJournals(const std::string& dir, const StudyContext& context, const RunInfo& info);

/// RUN/journal (or RUN/journal.rank-R of an MPI rank): one line per finished trial, "HASH ROW" (the trials.csv row and its FNV-1a 64-bit
/// hash), appended as trials finish and flushed to disk (fsync) every 32 trials and at the end. Its
/// first line names the inputs' hashes, the build and the shard, so that a resume of another study,
/// other inputs or another build is refused. Reopened for a resume, it yields the trials already
/// flown, from every journal file of the run (so a run flown over MPI ranks resumes on threads, and
/// the other way round); a torn or corrupt record (a crash mid-write) ends what is kept of a file,
/// and this journal's own file is cut there.
class Journal {
 public:
  /// `after_reading` (optional) runs between reading the run's journals and opening this one's file
  /// (an MPI job waits there for every rank: no rank may create or cut its file while another reads).
  Journal(const std::string& dir, const StudyContext& context, const RunInfo& info, bool resume,
          const std::string& file_name = "journal", const std::function<void()>& after_reading = {});
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  const std::vector<TrialRow>& recovered() const { return recovered_; }
  /// Thread-safe. @throws InputError naming the file when it cannot be written (a full disk): the
  /// records before stay whole, and a resume cuts a torn last one.
  void Append(const TrialRow& row);
  void Flush();
  /// Whether nothing was asked of it: no record appended by this process, and no append failed (a
  /// journal that could not be written is kept for the resume its error message proposes).
  bool Untouched() const;
  /// Closes and removes this journal's file: for a fresh run that ends on an error before any trial
  /// reached it, so that the run leaves no partial output.
  void Discard();

 private:
  const StudyContext& context_;
  std::string path_;
  int fd_ = -1;
  std::size_t unflushed_ = 0, appended_ = 0;
  bool append_failed_ = false;
  mutable std::mutex mutex_;
  std::vector<TrialRow> recovered_;
};

/// Blocks of work handed out over the processes of a job (an MPI run: studies/study/mpi_job.h):
/// `next()` returns the next unclaimed block index of the whole job, counting up from 0.
struct BlockClaim {
  std::size_t block_size = 0;
  std::function<std::size_t()> next;
  explicit operator bool() const { return static_cast<bool>(next); }
};

/// One run at a time in a run directory (issue 11): an exclusive flock(2) on RUN/lock, held for the
/// process's life and released by the kernel however it ends (a SIGKILL leaves no stale lock). The
/// file holds the holder's host and PID, which a refused second run names.
class RunDirectoryLock {
 public:
  /// Creates `dir` if needed. @throws InputError("--out", dir, ...) naming the holder when another
  /// process holds the lock.
  explicit RunDirectoryLock(const std::string& dir);
  ~RunDirectoryLock();
  /// Whether the lock created `dir` (it did not exist before).
  bool created_directory() const { return created_directory_; }
  RunDirectoryLock(const RunDirectoryLock&) = delete;
  RunDirectoryLock& operator=(const RunDirectoryLock&) = delete;

 private:
  int fd_ = -1;
  bool created_directory_ = false;
};

/// The trials of `info`'s shard (every trial when shard_count is 1) not yet in `journal` (optional),
/// flown on `threads` threads and appended to it; `done` (optional) counts them as they finish.
/// A SIGINT or SIGTERM (run_interruption.h) stops it after the batches in flight, the journal
/// flushed: @throws RunInterrupted.
/// With `claim`, only the blocks of those trials this process claims. Returns the rows it holds
/// (the journal's recovered rows and those it flew), in id order.
std::vector<TrialRow> RunStudyRows(const StudyContext& context, const RunInfo& info, int threads, std::atomic<std::size_t>* done,
                                   Journal* journal = nullptr, const BlockClaim& claim = {});

/// Writes the run: a whole run gets manifest.json, trials.csv, envelope.csv and envelope.json; a
/// shard (shard_count > 1) its manifest and its trials.csv rows, for `deckwake merge`.
void WriteRunDirectory(const std::string& dir, const StudyContext& context, const std::vector<TrialRow>& rows, const RunInfo& info);
void WriteRunDirectory(const std::string& dir, const StudyContext& context, const std::vector<TrialRecord>& records, const RunInfo& info);

/// The shard runs of one study (the same study file and inputs, by their hashes, and the same build)
/// joined into one run, byte-identical in its tables to an unsharded run. @throws InputError for
/// shards of different studies or builds, a duplicate or a missing shard.
void MergeRuns(const std::vector<std::string>& shard_dirs, const std::string& out, bool force);

/// 64-bit FNV-1a of a file's bytes, as 16 hex digits (input identity in the manifest).
std::string FileHash(const std::string& path);

/// @throws InputError naming the first of the study's input files whose hash is not the one in
/// `hashes` (a manifest's input_hashes_fnv1a64); `since` ends the message ("since the run ...").
void CheckInputsUnchanged(const StudySpec& study, const nlohmann::json& hashes, const std::string& since);

}  // namespace deckwake::study
