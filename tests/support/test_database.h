#pragma once
// A small database whose tables are linear in position (so trilinear interpolation is exact
// everywhere in a cell) with the seed-000 campaign layout of configurations, in frigate-like data
// axes (X aft, Y starboard, Z up, origin off the deck reference point) so that every test also
// exercises the axis conversion. Values are documented functions, so tests know the answers.
#include <string>

#include "engine/airwake/ship_database.h"

namespace deckwake::testing {

/// The configurations: 0 v50_b0, 1 v50_b15, 2 v50_b180, 3 v25_b0, 4 v50_b15_p10.
inline constexpr int kTestConfigurationCount = 5;

/// Um / V in S of configuration c at p_S: (-1 + 0.01 c + 0.002 x, 0.01 c + 0.003 y, 0.004 z + 0.02).
Vec3d TestMeanRatio(int configuration, const Vec3d& p_S);
/// Normalised PSD [1/Hz] of component i of configuration c at p_S (flat in frequency):
/// 1e-3 (1 + c) (i + 1) (1 + 0.01 x).
double TestPsd(int configuration, int component, const Vec3d& p_S);

/// The database in memory (fields in S; ship_effect_S is filled by loading).
airwake::ShipDatabase MakeTestDatabase();
/// Writes MakeTestDatabase() to `directory` (which must not exist or be empty); returns it.
std::string WriteTestDatabase(const std::string& directory);

/// The test database with PSD tables that are exactly the spectra of known spectral filters (an order-3
/// rational model with a shedding peak at 0.5 Hz, times FilteredTestLevel per configuration, component
/// and node; 63 frequencies k / 16 Hz), written to `directory`, loaded, and given those filters as its
/// fits (one per component per configuration, node gains sqrt(level)): the blending of filters can be
/// checked against the target PSD without any fitting.
airwake::ShipDatabase LoadFilteredTestDatabase(const std::string& directory);
/// Level of the filtered test database's PSD: (1 + 0.3 c)(1 + 0.2 i)(1 + 0.02 z)(1 - 0.02 x).
double FilteredTestLevel(int configuration, int component, const Vec3d& p_S);

}  // namespace deckwake::testing
