#pragma once
// Reading and writing a ship database folder (docs/ship_database_format.md): ship.json plus CSV
// tables. Loading validates everything before anything is returned, so a caller either gets a
// complete database or an InputError naming the file, line/column or field, the value and the rule.
#include <optional>
#include <string>
#include <vector>

#include "engine/airwake/filter_table_io.h"
#include "engine/airwake/ship_database.h"

namespace deckwake::airwake {

/// Version 2 adds the spectral filters of `deckwake db fit` (a `fits_json` per configuration); version 1
/// files still load. `db synth` writes version 1 (no fits).
inline constexpr int kDatabaseFormatVersion = 2;
inline constexpr int kDatabaseFormatVersionWithoutFits = 1;
inline constexpr const char* kDatabaseFormatName = "deckwake-ship-database";

/// Loads and validates the database in `directory`. @throws InputError.
ShipDatabase LoadShipDatabase(const std::string& directory);

/// Mirror-symmetric databases: the unbanked configurations at beta 0 and 180 (their own mirror images)
/// get the mean of their ship effect and PSDs and their mirror image's (docs/ship_database_format.md
/// sec. 3.7), as the loader applies it. Public so that fits made before a database is written see the
/// tables as they will be loaded.
void SymmetriseSelfMirrorConfigurations(ShipDatabase& db);

inline constexpr const char* kShipDescriptionFormatName = "deckwake-ship-description";

/// A ship description for the importers (docs/psd_identification.md sec. 8): the ship fields of
/// ship.json alone (`name`, `description`, `geometry`, `reference_height_m`, `faces`, `validity`,
/// `boundary_layer_csv` relative to the file), format "deckwake-ship-description". The result has no
/// grid and no configurations, and S axes as its data axes. @throws InputError as the loader does.
ShipDatabase LoadShipDescription(const std::string& path);

inline constexpr const char* kShipDescriptionFile = "ship_description.json";

/// Writes the ship fields of `database` as `directory`/ship_description.json and its
/// boundary_layer.csv, as WriteShipDatabase writes them in ship.json (LoadShipDescription reads them
/// back). Plain writes: a caller staging a folder (io::WriteNewFolder) makes them whole or absent.
void WriteShipDescription(const ShipDatabase& database, const std::string& directory);

/// @throws InputError unless `directory` is absent or an empty directory: deckwake never writes a
/// database over existing data. WriteShipDatabase checks it too; callers check first to fail before work.
void RequireNewDatabaseDirectory(const std::string& directory);

/// Writes `database` (fields in S) into `directory` in the data axes it declares, creating the
/// directory. Files are written under temporary names and renamed into place only when all are
/// complete, so a failure leaves no partial database. Output is byte-deterministic.
void WriteShipDatabase(const ShipDatabase& database, const std::string& directory);


/// Writes a copy of the database loaded from `database.directory` with the fitted filters added:
/// every file ship.json names is copied byte for byte, ship.json gains format_version 2 and a
/// `fits_json` per configuration, and each configuration's fits file is written. Staged and renamed
/// like WriteShipDatabase; the source folder is never written. `fitted` has one entry per configuration.
void WriteFittedDatabase(const ShipDatabase& database, const std::vector<FittedConfiguration>& fitted, const std::string& directory);

/// The general writer behind both: with `copy_from` a database folder, every file its ship.json names
/// is copied byte for byte and its ship.json kept; configurations of `database` from
/// `first_new_configuration` on (those beyond the copied folder's) are appended with their tables
/// written from memory. With `copy_from` empty, `database` is written whole (ship.json, boundary layer,
/// tables) and `first_new_configuration` must be 0. A configuration with an entry in `fits` gets its
/// fits file; ship.json is version 2 when any configuration has one. Staged and renamed as above.
void WriteDatabaseCopy(const ShipDatabase& database, const std::string& copy_from, std::size_t first_new_configuration,
                       const std::vector<std::optional<FittedConfiguration>>& fits, const std::string& directory);

}  // namespace deckwake::airwake
