#pragma once
// A configuration's filter table on disk (docs/ship_database_format.md sec. 4.5): `fits_<config>.json`,
// format "deckwake-database-fits". Nodes are named by their data-axes coordinates and components by the
// PSD table's columns (data axes), like every table of the database; the loader maps both to S.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/airwake/grid_mapping.h"
#include "engine/airwake/ship_database.h"

namespace deckwake::airwake {

inline constexpr const char* kFilterTableFormatName = "deckwake-database-fits";
inline constexpr int kFilterTableFormatVersion = 1;

/// Loads and validates `path` for `config` (every node once, filters stable and finite, indices in
/// range). @throws InputError naming the file, the JSON field and the rule.
FilterTable LoadFilterTable(const std::string& path, const GridMapping& map, const ShipDatabase& db, const Configuration& config);

/// What `deckwake db fit` adds to one configuration: the table, each node and component's own fit as
/// JSON (node_count x 3, S components; written beside the table's entries for the user), and a summary.
struct FittedConfiguration {
  FilterTable table;
  std::vector<nlohmann::json> node_fit;
  nlohmann::json summary;
};

/// The fits file's text (byte-deterministic).
std::string FilterTableJson(const ShipDatabase& db, const Configuration& config, const FittedConfiguration& fitted);

}  // namespace deckwake::airwake
