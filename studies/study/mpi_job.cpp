#include "studies/study/mpi_job.h"

#if DECKWAKE_WITH_MPI
#include <mpi.h>
#endif

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <stdexcept>

namespace deckwake::study {
namespace {

bool LaunchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

#if !DECKWAKE_WITH_MPI
// The ranks a launcher says it started (1 when it does not say).
int LaunchedRanks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(name)) return std::max(1, std::atoi(value));
  return 1;
}
#endif

#if DECKWAKE_WITH_MPI
bool g_initialised = false;
int g_rank = 0, g_size = 1;
#endif

}  // namespace

bool MpiJob::Built() { return DECKWAKE_WITH_MPI != 0; }

#if DECKWAKE_WITH_MPI
void MpiJob::Start(int* argc, char*** argv) {
  if (!LaunchedByMpi()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_initialised = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  if (provided < MPI_THREAD_FUNNELED)
    throw std::runtime_error("the MPI library gives no MPI_THREAD_FUNNELED support (TBB threads run beside the MPI calls)");
}

void MpiJob::Finish() {
  if (g_initialised) MPI_Finalize();
  g_initialised = false;
}

void MpiJob::Abort(int code) {
  if (g_initialised) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

int MpiJob::Rank() { return g_rank; }
int MpiJob::Size() { return g_size; }

void MpiJob::Barrier() {
  if (g_initialised) MPI_Barrier(MPI_COMM_WORLD);
}

std::size_t MpiJob::MaxOverRanks(std::size_t value) {
  if (!g_initialised) return value;
  unsigned long long in = value, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
  return static_cast<std::size_t>(out);
}

struct MpiJob::SharedCounter::State {
  MPI_Win window = MPI_WIN_NULL;
  std::uint64_t* value = nullptr;  // rank 0's counter (other ranks expose nothing)
  std::uint64_t local = 0;         // the counter of a job without MPI
};

MpiJob::SharedCounter::SharedCounter() : state_(new State) {
  if (!g_initialised) return;
  const MPI_Aint bytes = g_rank == 0 ? sizeof(std::uint64_t) : 0;
  MPI_Win_allocate(bytes, sizeof(std::uint64_t), MPI_INFO_NULL, MPI_COMM_WORLD, &state_->value, &state_->window);
  if (g_rank == 0) *state_->value = 0;
  MPI_Win_lock_all(0, state_->window);
  MPI_Win_sync(state_->window);  // rank 0's zero is in the window's public copy ...
  MPI_Barrier(MPI_COMM_WORLD);   // ... before anyone counts
}

MpiJob::SharedCounter::~SharedCounter() {
  // Freeing the window is collective: a rank unwinding an error skips it (the error ends the whole
  // job through MpiJob::Abort in main) rather than wait for ranks that will never join.
  if (state_->window != MPI_WIN_NULL && std::uncaught_exceptions() == 0) {
    MPI_Win_unlock_all(state_->window);
    MPI_Win_free(&state_->window);
  }
  delete state_;
}

std::size_t MpiJob::SharedCounter::Next() {
  if (state_->window == MPI_WIN_NULL) return static_cast<std::size_t>(state_->local++);
  const std::uint64_t one = 1;
  std::uint64_t previous = 0;
  MPI_Fetch_and_op(&one, &previous, MPI_UINT64_T, 0, 0, MPI_SUM, state_->window);
  MPI_Win_flush(0, state_->window);
  return static_cast<std::size_t>(previous);
}

#else
// Built without MPI: every start is a job of one rank.
void MpiJob::Start(int*, char***) {
  if (LaunchedByMpi() && LaunchedRanks() > 1)
    throw std::runtime_error("started by an MPI launcher with several ranks, but built without MPI (-DDECKWAKE_WITH_MPI=ON): "
                             "each rank would fly the whole study");
}
void MpiJob::Finish() {}
void MpiJob::Abort(int code) { std::exit(code); }
int MpiJob::Rank() { return 0; }
int MpiJob::Size() { return 1; }
void MpiJob::Barrier() {}
std::size_t MpiJob::MaxOverRanks(std::size_t value) { return value; }
struct MpiJob::SharedCounter::State {
  std::uint64_t local = 0;
};
MpiJob::SharedCounter::SharedCounter() : state_(new State) {}
MpiJob::SharedCounter::~SharedCounter() { delete state_; }
std::size_t MpiJob::SharedCounter::Next() { return static_cast<std::size_t>(state_->local++); }
#endif

}  // namespace deckwake::study
