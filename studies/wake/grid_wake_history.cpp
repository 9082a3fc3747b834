#include "studies/wake/grid_wake_history.h"

#include <tbb/parallel_for.h>

#include <exception>
#include <mutex>

#include "engine/core/fork_join_edges.h"
#include "engine/core/input_error.h"

namespace deckwake::wake {

fit::ProbeRecords ComputeGridWakeRecords(const airwake::AirwakeModel& model, const PointWakeRequest& request, const GridRegion& region) {
  const airwake::RectilinearGrid& grid = model.database().grid;
  fit::ProbeRecords r;
  r.source = model.database().directory;
  r.time_step_s = 1.0 / request.rate_hz;
  for (std::size_t n = 0; n < grid.node_count(); ++n) {
    const Vec3d p = grid.NodePosition(n);
    bool inside = true;
    for (int i = 0; i < 3; ++i) inside = inside && p[i] >= region.lo[i] && p[i] <= region.hi[i];
    if (!inside) continue;
    r.probe.push_back(static_cast<long>(n));
    r.position_S_m.push_back(p);
  }
  if (r.probe.empty()) throw InputError("--region", "", "holds no node of the database's grid");
  r.velocity_mps.resize(r.probe.size());
  // Each node alone; the first failure (the same for every node: a bad request) is rethrown.
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const ForkJoinEdges edges;
  const auto sample_node = [&](std::size_t k) {
    try {
      PointWakeRequest q = request;
      q.p_SQ_S = r.position_S_m[k];
      q.trial_id = static_cast<std::uint64_t>(r.probe[k]);
      const PointWakeHistory h = ComputePointWakeHistory(model, q);
      for (int i = 0; i < 3; ++i) {
        r.velocity_mps[k][i].resize(h.samples.size());
        for (std::size_t s = 0; s < h.samples.size(); ++s) r.velocity_mps[k][i][s] = h.samples[s].va_S[i];
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  tbb::parallel_for(std::size_t{0}, r.probe.size(), edges.Task(sample_node));
  edges.Joined();
  if (failure) std::rethrow_exception(failure);
  return r;
}

}  // namespace deckwake::wake
