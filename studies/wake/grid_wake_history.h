#pragma once
// The air-wake time history at every grid node of a database (or of a box of them), one seed: the
// records a user feeds back to `deckwake import timeseries` to check the identification round trip
// (`deckwake export timeseries`). Node n's turbulence uses trial id n, so the nodes' records are
// independent draws of the same synthesis `deckwake wake` makes at one point.
#include <array>
#include <limits>

#include "studies/fit/probe_records.h"
#include "studies/wake/point_wake_history.h"

namespace deckwake::wake {

/// A box in S [m]: the nodes with lo <= p <= hi on every axis.
struct GridRegion {
  std::array<double, 3> lo{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  std::array<double, 3> hi{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};
};

/// Probe ids are S node indices; positions full scale, in S; velocities the total air velocity (mean and
/// turbulence) in S. `request.p_SQ_S` and `trial_id` are set per node. Nodes run in parallel (TBB); the
/// result does not depend on the thread count. @throws InputError as ComputePointWakeHistory, or for a
/// region holding no node.
fit::ProbeRecords ComputeGridWakeRecords(const airwake::AirwakeModel& model, const PointWakeRequest& request, const GridRegion& region);

}  // namespace deckwake::wake
