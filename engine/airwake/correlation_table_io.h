#pragma once
// A configuration's spatial correlation on disk (docs/ship_database_format.md sec. 4.6): the
// `correlation` block of its ship.json entry (the model's lengths) and the CSV of the neighbour pairs'
// coefficients. Both are in S, as the importers compute them.
#include <nlohmann/json.hpp>
#include <string>

#include "engine/airwake/ship_database.h"
#include "engine/io/json_file.h"

namespace deckwake::airwake {

/// @throws InputError naming the field, or the file, line and column, and the rule.
CorrelationTable LoadCorrelationTable(const io::JsonObject& block, const std::string& directory, const RectilinearGrid& grid);

nlohmann::ordered_json CorrelationJson(const CorrelationTable& table);
std::string CorrelationCsv(const RectilinearGrid& grid, const CorrelationTable& table);

}  // namespace deckwake::airwake
