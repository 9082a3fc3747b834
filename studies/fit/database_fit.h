#pragma once
// `deckwake db fit`: a rational PSD model (fits/psd_fit.h) fitted to every node and component of every
// configuration, realised as a spectral filter, and filters shared between nodes whose spectra are
// alike (seed 001, Figure 9: spectra "do not vary significantly over a range of spatial locations").
//
// Grouping rule, per configuration and component, nodes in S order: a node's shape is its fitted
// model divided by its variance over the table's band. A passed node joins the first group whose
// representative shape is within `group_tolerance_db` rms (over the table's frequencies) of its own;
// otherwise it starts a group and its own filter represents it. The node keeps its level through the
// gain sqrt(variance / representative's variance). A failed node is never grouped: it keeps its own
// rational filter (so every node has one) and is flagged, and `--turbulence filters` refuses it.
// Tolerance 0 gives every node its own filter.
#include <vector>

#include "engine/airwake/filter_table_io.h"
#include "engine/airwake/ship_database.h"

namespace deckwake::fit {

struct DatabaseFitOptions {
  double degrees_of_freedom = 0;   ///< [-] of the tables' PSD estimates (28.5 for the shipped tables)
  double group_tolerance_db = 1.0; ///< [dB] rms shape difference within which nodes share a filter
};

/// One entry per configuration, in order. Nodes are fitted in parallel (TBB); the result does not
/// depend on the thread count. @throws InputError for a node whose table cannot be fitted at all
/// (fewer than 4 positive densities), naming it.
std::vector<airwake::FittedConfiguration> FitDatabase(const airwake::ShipDatabase& db, const DatabaseFitOptions& options);

}  // namespace deckwake::fit
