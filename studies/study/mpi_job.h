#pragma once
// An MPI job (DESIGN.md, "Scale beyond one machine"; built with -DDECKWAKE_WITH_MPI, Debian's
// OpenMPI): `deckwake run` started by an MPI launcher (mpirun, srun) flies one study over the job's
// ranks with TBB threads inside each, as OpenMC does. The trials are handed out dynamically in
// blocks through a counter that rank 0 exposes to all ranks (MPI one-sided fetch-and-add), so a
// slow rank takes fewer blocks; each rank appends its trials to its own journal (RUN/journal.rank-R),
// and rank 0 reads them all at the end to write the one set of outputs, byte-identical in its
// tables to a threaded run (every trial is a function of the study and its id alone).
//
// MPI is initialised only when the process was started by a launcher (OpenMPI's
// OMPI_COMM_WORLD_SIZE, or PMI_SIZE / PMIX_RANK of Slurm's and other process managers in the
// environment); every other start of the binary is a job of one rank that never touches MPI.
#include <cstddef>

namespace deckwake::study {

class MpiJob {
 public:
  /// Whether this binary was built with MPI (without it every start is a job of one rank; a launch
  /// of several ranks is refused at Start rather than fly the study once per rank).
  static bool Built();
  /// The process's job: MPI initialised (MPI_THREAD_FUNNELED: only the main thread calls MPI) when
  /// launched by an MPI launcher. Call once, from main, before anything else.
  static void Start(int* argc, char*** argv);
  /// Finalises MPI (normal end of main).
  static void Finish();
  /// Ends every rank of the job with `code` (an error on one rank must not leave the others waiting).
  [[noreturn]] static void Abort(int code);

  /// This process's rank and the job's size (0 and 1 without a launcher).
  static int Rank();
  static int Size();

  /// Waits for every rank.
  static void Barrier();
  /// The largest of every rank's `value` (collective).
  static std::size_t MaxOverRanks(std::size_t value);

  /// A counter of the whole job, for handing out blocks of work: each call returns the next value
  /// (0, 1, 2, ...) counted over all ranks. Collective to create and to destroy.
  class SharedCounter {
   public:
    SharedCounter();
    ~SharedCounter();
    SharedCounter(const SharedCounter&) = delete;
    SharedCounter& operator=(const SharedCounter&) = delete;
    std::size_t Next();

   private:
    struct State;
    State* state_;
  };
};

}  // namespace deckwake::study
