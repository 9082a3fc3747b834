#include "engine/airwake/database_io.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <utility>

#include "engine/airwake/correlation_table_io.h"
#include "engine/airwake/filter_table_io.h"
#include "engine/airwake/grid_mapping.h"
#include "engine/airwake/validity_domain.h"
#include "engine/core/demand.h"
#include "engine/core/format.h"
#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "engine/ship/ship_pose.h"
#include "engine/io/atomic_file.h"
#include "engine/io/new_folder.h"
#include "engine/io/csv_table.h"
#include "engine/io/json_file.h"

namespace deckwake::airwake {
namespace {

namespace fs = std::filesystem;

void RequireIncreasing(const std::vector<double>& axis, const std::string& where) {
  if (axis.size() < 2) throw InputError(where, std::to_string(axis.size()) + " nodes", "needs at least 2 nodes");
  for (std::size_t i = 0; i < axis.size(); ++i) {
    if (!std::isfinite(axis[i])) throw InputError(where + "/" + std::to_string(i), FormatNumber(axis[i]), "must be finite");
    if (i > 0 && !(axis[i] > axis[i - 1])) {
      throw InputError(where + "/" + std::to_string(i), FormatNumber(axis[i]),
                       "axis must be strictly increasing (previous node " + FormatNumber(axis[i - 1]) + ")");
    }
  }
}

// The only units a database is written in (ship.json "units"), read and written from this one table.
constexpr std::array<std::pair<const char*, const char*>, 4> kDatabaseUnits = {
    {{"length", "m"}, {"velocity", "ratio_to_reference_wind"}, {"frequency", "Hz_full_scale"}, {"psd", "per_Hz_normalised"}}};

void RequireAllNodes(const std::vector<long>& row_of_node, const std::string& path, const RectilinearGrid& grid,
                     const frames::DataAxes& axes) {
  std::size_t missing = 0, first = 0;
  for (std::size_t n = 0; n < row_of_node.size(); ++n)
    if (row_of_node[n] < 0 && missing++ == 0) first = n;
  if (missing > 0) {
    throw InputError(path, "", std::to_string(missing) + " grid node(s) missing, first at x_m,y_m,z_m = " +
                                   DescribeNode(grid, axes, first) + "; every node of the grid needs a row");
  }
}

void LoadMean(Configuration& config, const std::string& path, const GridMapping& map) {
  const io::CsvTable t = io::ReadCsvTable(path, {"x_m", "y_m", "z_m", "Um", "Vm", "Wm"});
  const std::size_t n = map.grid_S.node_count();
  std::vector<long> row_of_node(n, -1);
  config.mean_ratio_S.assign(n, Vec3d{});
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const std::size_t node = map.SNode(map.Locate(t, r));
    if (row_of_node[node] >= 0) {
      throw InputError(t.Where(r), DescribeNode(map.grid_S, *map.axes, node),
                       "duplicate node (also at line " + std::to_string(t.lines[row_of_node[node]]) + ")");
    }
    row_of_node[node] = static_cast<long>(r);
    // The range of docs/valid_ranges.md: no air-wake triples its reference wind.
    for (std::size_t c = 3; c < 6; ++c)
      if (!(std::abs(t.At(r, c)) <= 3))
        throw InputError(t.Where(r, c), FormatNumber(t.At(r, c)), "a mean velocity ratio must lie in [-3, 3] (of the reference wind)");
    config.mean_ratio_S[node] = map.axes->VectorToS({t.At(r, 3), t.At(r, 4), t.At(r, 5)});
  }
  RequireAllNodes(row_of_node, path, map.grid_S, *map.axes);
}

void LoadPsd(Configuration& config, const std::string& path, const GridMapping& map) {
  const io::CsvTable t = io::ReadCsvTable(path, {"x_m", "y_m", "z_m", "f_hz", "pu_per_hz", "pv_per_hz", "pw_per_hz"});
  const std::size_t n = map.grid_S.node_count();
  // Rows per node in file order.
  std::vector<std::vector<std::size_t>> rows(n);
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    for (std::size_t c = 4; c < 7; ++c)
      if (t.At(r, c) < 0) throw InputError(t.Where(r, c), FormatNumber(t.At(r, c)), "a power spectral density must be >= 0");
    if (t.At(r, 3) < 0) throw InputError(t.Where(r, 3), FormatNumber(t.At(r, 3)), "frequency must be >= 0");
    rows[map.SNode(map.Locate(t, r))].push_back(r);
  }
  std::vector<long> first_row(n, -1);
  for (std::size_t node = 0; node < n; ++node)
    if (!rows[node].empty()) first_row[node] = static_cast<long>(rows[node].front());
  RequireAllNodes(first_row, path, map.grid_S, *map.axes);
  // The node with the most rows defines the frequency axis (so that a node short of a row is the
  // one named); every node must repeat it.
  std::size_t ref = 0;
  for (std::size_t node = 1; node < n; ++node)
    if (rows[node].size() > rows[ref].size()) ref = node;
  auto& f = config.psd.frequency_hz;
  for (std::size_t r : rows[ref]) {
    if (!f.empty() && !(t.At(r, 3) > f.back())) {
      throw InputError(t.Where(r, 3), FormatNumber(t.At(r, 3)),
                       "frequencies of a node must be strictly increasing (previous " + FormatNumber(f.back()) + ")");
    }
    f.push_back(t.At(r, 3));
  }
  if (f.size() < 2) throw InputError(path, std::to_string(f.size()) + " frequencies", "each node needs at least 2 frequencies");
  const std::size_t nf = f.size();
  config.psd.density.assign(n * 3 * nf, 0.0);
  for (std::size_t node = 0; node < n; ++node) {
    const auto& rs = rows[node];
    if (rs.size() != nf) {
      throw InputError(t.Where(rs.front()), DescribeNode(map.grid_S, *map.axes, node),
                       "node has " + std::to_string(rs.size()) + " frequency rows; every node needs the same " +
                           std::to_string(nf) + " frequencies");
    }
    for (std::size_t k = 0; k < nf; ++k) {
      const std::size_t r = rs[k];
      if (std::abs(t.At(r, 3) - f[k]) > 1e-9 * std::max(1.0, f[k])) {
        throw InputError(t.Where(r, 3), FormatNumber(t.At(r, 3)),
                         "frequency differs from the table's axis (expected " + FormatNumber(f[k]) + " as row " +
                             std::to_string(k + 1) + " of every node)");
      }
      for (int i = 0; i < 3; ++i) {
        const int j = map.axes->SAxisOf(i);
        config.psd.density[(node * 3 + j) * nf + k] = t.At(r, 4 + i);
      }
    }
    // The range of docs/valid_ranges.md: the variance ratio (sigma / V)^2 = integral of the PSD
    // over the table's frequencies (trapezoids) is at most 1, a turbulence intensity of 100 %.
    for (int i = 0; i < 3; ++i) {
      const double* s = &config.psd.density[(node * 3 + map.axes->SAxisOf(i)) * nf];
      double variance = 0;
      for (std::size_t k = 1; k < nf; ++k) variance += 0.5 * (s[k] + s[k - 1]) * (f[k] - f[k - 1]);
      if (!(variance <= 1))
        throw InputError(t.Where(rs.front(), 4 + i), DescribeNode(map.grid_S, *map.axes, node),
                         "the node's PSD integrates to (sigma/V)^2 = " + FormatNumber(variance) +
                             ": it must be at most 1 (a turbulence intensity of at most 100 % of the reference wind)");
    }
  }
}

BoundaryLayerProfile LoadBoundaryLayer(const std::string& path, double reference_height_m) {
  const io::CsvTable t = io::ReadCsvTable(path, {"h_m", "f", "Iu", "Iv", "Iw", "Lu_m", "Lv_m", "Lw_m"});
  std::vector<BoundaryLayerRow> rows;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    BoundaryLayerRow row;
    row.height_m = t.At(r, 0);
    row.speed_ratio = t.At(r, 1);
    if (!rows.empty() && !(row.height_m > rows.back().height_m)) {
      throw InputError(t.Where(r, 0), FormatNumber(row.height_m), "heights must be strictly increasing");
    }
    // Ranges (docs/valid_ranges.md): the marine surface layer a deck operation flies in.
    if (row.height_m < 0 || row.height_m > 1000)
      throw InputError(t.Where(r, 0), FormatNumber(row.height_m), "height above the sea must lie in [0, 1000] m");
    if (row.speed_ratio < 0 || row.speed_ratio > 3)
      throw InputError(t.Where(r, 1), FormatNumber(row.speed_ratio), "must lie in [0, 3] (ratio to the reference wind)");
    for (int i = 0; i < 3; ++i) {
      row.intensity[i] = t.At(r, 2 + i);
      row.length_m[i] = t.At(r, 5 + i);
      if (row.intensity[i] < 0 || row.intensity[i] > 1)
        throw InputError(t.Where(r, 2 + i), FormatNumber(row.intensity[i]), "must lie in [0, 1] (sigma / local mean wind)");
      if (!(row.length_m[i] > 0) || row.length_m[i] > 10000)
        throw InputError(t.Where(r, 5 + i), FormatNumber(row.length_m[i]), "must lie in (0, 10000] m");
    }
    rows.push_back(row);
  }
  BoundaryLayerProfile profile(std::move(rows));
  const double f_ref = profile.SpeedRatio(reference_height_m);
  if (std::abs(f_ref - 1.0) > 0.01) {
    throw InputError(path, "f(" + FormatNumber(reference_height_m) + " m) = " + FormatNumber(f_ref),
                     "must be 1 within 0.01 at ship.json's reference_height_m (the wind speed is quoted there)");
  }
  return profile;
}

void RequireUnits(const io::JsonObject& units) {
  std::vector<std::string> keys;
  for (const auto& [key, value] : kDatabaseUnits) {
    keys.push_back(key);
    const std::string got = units.String(key);
    if (got != value)
      throw InputError(units.FieldWhere(key), got, std::string("unknown unit; the only one supported is '") + value + "'");
  }
  units.RejectUnknownKeys(keys);
}

// In a mirror-symmetric database the configurations at beta = 0 and 180 with no bank are their own
// mirror images, but measured tables never are exactly (noise, spectral scatter). Used as they
// are, the wake would jump where the relative wind crosses 0 or 180 deg, because the mirrored copy
// answers on one side. Their ship effect and PSDs are therefore replaced, at load, by the mean of
// the table and its mirror image (x, -y, z; v -> -v), interpolated where the grid is not symmetric.
// The ship's own fields, shared by ship.json and a ship description file (LoadShipDescription).
void ParseGeometry(const io::JsonObject& g, ShipGeometry& geometry) {
  g.RejectUnknownKeys({"length_m", "beam_m", "hangar_height_m", "hangar_width_m", "deck_length_m", "deck_height_m",
                       "hangar_face_x_m", "reference_point"});
  geometry.length_m = g.PositiveNumber("length_m");
  geometry.beam_m = g.PositiveNumber("beam_m");
  geometry.hangar_height_m = g.PositiveNumber("hangar_height_m");
  geometry.hangar_width_m = g.PositiveNumber("hangar_width_m");
  geometry.deck_length_m = g.PositiveNumber("deck_length_m");
  geometry.deck_height_m = g.PositiveNumber("deck_height_m");
  geometry.hangar_face_x_m = g.Number("hangar_face_x_m");
  geometry.reference_point = g.String("reference_point");
}

void ParseFacesAndValidity(const io::JsonObject& root, ShipDatabase& db) {
  const io::JsonObject faces = root.Object("faces");
  std::vector<std::string> face_keys(std::begin(kFaceNames), std::end(kFaceNames));
  faces.RejectUnknownKeys(face_keys);
  for (int f = 0; f < 6; ++f) {
    const nlohmann::json& v = faces.Raw(kFaceNames[f]);
    if (v.is_string() && v.get<std::string>() == "held") {
      db.faces[f] = {true, 0.0};
    } else if (v.is_number() && v.get<double>() > 0 && std::isfinite(v.get<double>())) {
      db.faces[f] = {false, v.get<double>()};
    } else {
      throw InputError(faces.FieldWhere(kFaceNames[f]), v.dump(),
                       "must be a transition width in metres (> 0) for an open face, or \"held\" for a face on the ship's "
                       "structure");
    }
  }

  if (root.Has("validity")) {
    const io::JsonObject v = root.Object("validity");
    v.RejectUnknownKeys({"mirror_symmetric", "max_interpolation_gap_deg", "speed_similarity"});
    db.validity.mirror_symmetric = v.BoolOr("mirror_symmetric", true);
    db.validity.speed_similarity = v.BoolOr("speed_similarity", false);
    db.validity.max_interpolation_gap_deg = v.NumberOr("max_interpolation_gap_deg", 15.0);
    if (!(db.validity.max_interpolation_gap_deg > 0)) {
      throw InputError(v.FieldWhere("max_interpolation_gap_deg"), FormatNumber(db.validity.max_interpolation_gap_deg), "must be > 0");
    }
  }

}

}  // namespace

ShipDatabase LoadShipDatabase(const std::string& directory) {
  const fs::path dir(directory);
  std::error_code unreadable;  // a path the OS refuses (too long, a loop) is not a database either
  if (!fs::is_directory(dir, unreadable)) throw InputError(directory, "", "is not a directory holding a ship database (ship.json)");
  const std::string ship_path = (dir / "ship.json").string();
  const nlohmann::json root_json = io::ReadJsonFile(ship_path);
  const io::JsonObject root(root_json, ship_path);
  root.RequireFormat(kDatabaseFormatName);
  root.RejectUnknownKeys({"format", "format_version", "name", "description", "synthetic", "units", "geometry",
                          "data_axes", "model_scale", "frequency_scaling", "reference_height_m", "grid", "faces",
                          "validity", "boundary_layer_csv", "configurations"});
  const double version = root.Number("format_version");
  if (version != kDatabaseFormatVersion && version != kDatabaseFormatVersionWithoutFits) {
    throw InputError(root.FieldWhere("format_version"), FormatNumber(version),
                     "unsupported; this deckwake reads versions " + std::to_string(kDatabaseFormatVersionWithoutFits) + " and " +
                         std::to_string(kDatabaseFormatVersion));
  }
  const bool version_2 = version == kDatabaseFormatVersion;

  ShipDatabase db;
  db.directory = directory;
  db.name = root.String("name");
  db.description = root.StringOr("description", "");
  db.synthetic = root.Bool("synthetic");
  RequireUnits(root.Object("units"));

  ParseGeometry(root.Object("geometry"), db.geometry);

  const io::JsonObject a = root.Object("data_axes");
  a.RejectUnknownKeys({"x", "y", "z", "origin_in_S_m", "description"});
  (void)a.StringOr("description", "");  // optional words; must be a string if present
  const std::vector<double> origin = a.NumberArray("origin_in_S_m");
  if (origin.size() != 3) throw InputError(a.FieldWhere("origin_in_S_m"), std::to_string(origin.size()) + " numbers", "needs 3 numbers");
  db.data_axes = frames::DataAxes::FromSpec({a.String("x"), a.String("y"), a.String("z")}, {origin[0], origin[1], origin[2]},
                                            a.where());

  db.model_scale = root.PositiveNumber("model_scale");
  db.frequency_scaling = root.String("frequency_scaling");
  db.reference_height_m = root.PositiveNumber("reference_height_m");

  // Grid: axes in data axes, converted to S (a negative axis reverses its order).
  GridMapping map;
  map.axes = &db.data_axes;
  const io::JsonObject grid = root.Object("grid");
  grid.RejectUnknownKeys({"x_m", "y_m", "z_m"});
  const char* grid_keys[3] = {"x_m", "y_m", "z_m"};
  std::array<std::vector<double>, 3> s_axes;
  for (int i = 0; i < 3; ++i) {
    map.data_axes[i] = grid.NumberArray(grid_keys[i]);
    RequireIncreasing(map.data_axes[i], grid.FieldWhere(grid_keys[i]));
    const int j = db.data_axes.SAxisOf(i);
    for (double v : map.data_axes[i]) s_axes[j].push_back(db.data_axes.origin_S_m()[j] + db.data_axes.SignOf(i) * v);
    std::sort(s_axes[j].begin(), s_axes[j].end());
  }
  map.grid_S = RectilinearGrid(s_axes[0], s_axes[1], s_axes[2]);
  db.grid = map.grid_S;

  ParseFacesAndValidity(root, db);

  db.boundary_layer = LoadBoundaryLayer((dir / root.String("boundary_layer_csv")).string(), db.reference_height_m);

  const nlohmann::json& configs = root.Array("configurations");
  if (configs.empty()) throw InputError(root.FieldWhere("configurations"), "[]", "needs at least one configuration");
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const io::JsonObject cj = root.Element("configurations", c);
    if (version_2)
      cj.RejectUnknownKeys({"name", "wind_kt", "beta_deg", "phi_deg", "sideslip_reach_deg", "mean_csv", "psd_csv", "fits_json", "correlation",
                           "provenance"});
    else
      cj.RejectUnknownKeys({"name", "wind_kt", "beta_deg", "phi_deg", "sideslip_reach_deg", "mean_csv", "psd_csv"});
    Configuration config;
    config.name = cj.String("name");
    config.wind_kt = cj.PositiveNumber("wind_kt");
    config.beta_deg = cj.Number("beta_deg");
    config.phi_deg = cj.Number("phi_deg");
    config.sideslip_reach_deg = cj.NumberOr("sideslip_reach_deg", db.validity.max_interpolation_gap_deg);
    config.mean_csv = cj.String("mean_csv");
    config.psd_csv = cj.String("psd_csv");
    if (version_2) config.fits_json = cj.StringOr("fits_json", "");
    if (config.beta_deg <= -180 || config.beta_deg > 180) {
      throw InputError(cj.FieldWhere("beta_deg"), FormatNumber(config.beta_deg), "must lie in (-180, 180]");
    }
    if (std::abs(config.phi_deg) > 45) throw InputError(cj.FieldWhere("phi_deg"), FormatNumber(config.phi_deg), "must lie in [-45, 45]");
    if (!(config.sideslip_reach_deg > 0)) {
      throw InputError(cj.FieldWhere("sideslip_reach_deg"), FormatNumber(config.sideslip_reach_deg), "must be > 0");
    }
    for (std::size_t k = 0; k < db.configurations.size(); ++k) {
      const Configuration& o = db.configurations[k];
      if (o.name == config.name) throw InputError(cj.FieldWhere("name"), config.name, "duplicate configuration name (also /configurations/" + std::to_string(k) + ")");
      if (std::abs(o.wind_kt - config.wind_kt) <= db.validity.speed_tolerance_kt &&
          std::abs(WrapDegrees180(o.beta_deg - config.beta_deg)) <= db.validity.angle_tolerance_deg &&
          std::abs(o.phi_deg - config.phi_deg) <= db.validity.angle_tolerance_deg) {
        throw InputError(cj.where(), "wind_kt " + FormatNumber(config.wind_kt) + ", beta_deg " + FormatNumber(config.beta_deg) + ", phi_deg " + FormatNumber(config.phi_deg),
                         "duplicate configuration: same wind, sideslip and bank as /configurations/" + std::to_string(k) + " '" + o.name + "'");
      }
    }
    LoadMean(config, (dir / config.mean_csv).string(), map);
    LoadPsd(config, (dir / config.psd_csv).string(), map);
    if (!config.fits_json.empty()) config.filters = LoadFilterTable((dir / config.fits_json).string(), map, db, config);
    if (version_2 && cj.Has("provenance")) {
      const io::JsonObject p = cj.Object("provenance");
      for (const auto& [key, value] : cj.Raw("provenance").items())
        if (!(value.is_string() || value.is_number() || value.is_boolean()))
          throw InputError(p.FieldWhere(key), value.dump(), "must be a string, a number or a boolean: provenance is a flat record");
      config.provenance_json = cj.Raw("provenance").dump();
    }
    if (version_2 && cj.Has("correlation")) config.correlation = LoadCorrelationTable(cj.Object("correlation"), directory, db.grid);
    // The ship's own effect (seed 000 sec. 3.2): Delta = Um - f(h) e_rel, with the free stream
    // horizontal in W and expressed in the configuration's banked ship frame.
    const ship::ShipPose banked = ship::ShipPose::AtRest(db.geometry.deck_height_m, units::DegToRad(config.phi_deg));
    const Vec3d e_rel_S = banked.R_WS.Transpose() * AirDirectionFromSideslip(units::DegToRad(config.beta_deg));
    config.ship_effect_S.resize(config.mean_ratio_S.size());
    for (std::size_t node = 0; node < config.mean_ratio_S.size(); ++node) {
      const double f = db.boundary_layer.SpeedRatio(banked.HeightAboveSea(db.grid.NodePosition(node)));
      config.ship_effect_S[node] = config.mean_ratio_S[node] - f * e_rel_S;
    }
    db.configurations.push_back(std::move(config));
  }
  if (db.validity.mirror_symmetric) SymmetriseSelfMirrorConfigurations(db);
  // The validity rules must be able to serve this set of configurations.
  ValidityDomain check(db, root.FieldWhere("configurations"));
  (void)check;
  return db;
}

}  // namespace deckwake::airwake

namespace deckwake::airwake {

void SymmetriseSelfMirrorConfigurations(ShipDatabase& db) {
  const double tol = db.validity.angle_tolerance_deg;
  const Vec3d lo = db.grid.lower_corner(), hi = db.grid.upper_corner();
  for (Configuration& c : db.configurations) {
    const double beta = std::abs(WrapDegrees180(c.beta_deg));
    if (std::abs(c.phi_deg) > tol || (beta > tol && std::abs(beta - 180.0) > tol)) continue;
    const std::vector<Vec3d> effect = c.ship_effect_S;
    const std::vector<double> density = c.psd.density;
    const std::size_t nf = c.psd.frequency_count();
    for (std::size_t node = 0; node < effect.size(); ++node) {
      Vec3d q = db.grid.NodePosition(node);
      q.y = std::clamp(-q.y, lo.y, hi.y);
      const CellWeights cw = db.grid.Weights(q);
      Vec3d mirrored = cw.Interpolate([&](std::size_t n) { return effect[n]; });
      mirrored.y = -mirrored.y;
      c.ship_effect_S[node] = 0.5 * (effect[node] + mirrored);
      for (std::size_t row = 0; row < 3; ++row)
        for (std::size_t f = 0; f < nf; ++f) {
          const double m = cw.Interpolate([&](std::size_t n) { return density[(n * 3 + row) * nf + f]; });
          c.psd.density[(node * 3 + row) * nf + f] = 0.5 * (density[(node * 3 + row) * nf + f] + m);
        }
    }
  }
}

ShipDatabase LoadShipDescription(const std::string& path) {
  const nlohmann::json root_json = io::ReadJsonFile(path);
  const io::JsonObject root(root_json, path);
  root.RequireFormat(kShipDescriptionFormatName);
  root.RejectUnknownKeys({"format", "name", "description", "geometry", "reference_height_m", "faces", "validity", "boundary_layer_csv"});
  ShipDatabase db;
  db.name = root.String("name");
  db.description = root.StringOr("description", "");
  ParseGeometry(root.Object("geometry"), db.geometry);
  db.reference_height_m = root.PositiveNumber("reference_height_m");
  ParseFacesAndValidity(root, db);
  db.boundary_layer =
      LoadBoundaryLayer((fs::path(path).parent_path() / root.String("boundary_layer_csv")).string(), db.reference_height_m);
  db.data_axes = frames::DataAxes::FromSpec({"+x_S", "+y_S", "+z_S"}, {0.0, 0.0, 0.0}, path);
  return db;
}

namespace {

using io::AppendNumber;

void WriteFile(const fs::path& path, const std::string& text) { io::WriteTextFile(path, text); }

// Data-axes index triple -> S node, for walking the grid in the files' own order.
struct DataGridWalk {
  std::array<std::vector<double>, 3> axes;  // data axes, increasing
  std::vector<std::size_t> s_node;          // S node of each data node in file order
};

DataGridWalk WalkInDataAxes(const ShipDatabase& db) {
  DataGridWalk walk;
  for (int i = 0; i < 3; ++i) {
    const int j = db.data_axes.SAxisOf(i);
    for (double s : db.grid.axis(j)) {
      const double v = db.data_axes.SignOf(i) * (s - db.data_axes.origin_S_m()[j]);
      walk.axes[i].push_back(v == 0.0 ? 0.0 : v);  // no "-0.0" in ship.json
    }
    std::sort(walk.axes[i].begin(), walk.axes[i].end());
  }
  const std::array<std::size_t, 3> sizes{walk.axes[0].size(), walk.axes[1].size(), walk.axes[2].size()};
  for (std::size_t a = 0; a < sizes[0]; ++a)
    for (std::size_t b = 0; b < sizes[1]; ++b)
      for (std::size_t c = 0; c < sizes[2]; ++c) {
        const std::array<std::size_t, 3> s = SIndexOfDataNode(db.data_axes, {a, b, c}, sizes);
        walk.s_node.push_back(db.grid.NodeIndex(s[0], s[1], s[2]));
      }
  return walk;
}

// Node coordinates with 10 significant digits: well inside the loader's 1e-6 m match for any grid
// (imported ones included), and the same text as fewer digits for short values.
void AppendCoordinates(std::string& out, const ShipDatabase& db, std::size_t s_node) {
  const Vec3d p = db.data_axes.PositionFromS(db.grid.NodePosition(s_node));
  AppendNumber(out, "%.10g", p.x);
  out += ',';
  AppendNumber(out, "%.10g", p.y);
  out += ',';
  AppendNumber(out, "%.10g", p.z);
}

}  // namespace

void RequireNewDatabaseDirectory(const std::string& directory) { io::RequireNewFolder(directory); }

namespace {

template <typename WriteInto>
void WriteDatabaseFolder(const std::string& directory, WriteInto write_into) {
  io::WriteNewFolder(directory, write_into);
}

}  // namespace

namespace {

nlohmann::ordered_json ConfigurationJson(const Configuration& c) {
  return {{"name", c.name}, {"wind_kt", c.wind_kt}, {"beta_deg", c.beta_deg}, {"phi_deg", c.phi_deg},
          {"sideslip_reach_deg", c.sideslip_reach_deg}, {"mean_csv", c.mean_csv}, {"psd_csv", c.psd_csv}};
}

// The ship's own fields, shared by ship.json and a ship description file (the inverse of ParseGeometry
// and ParseFacesAndValidity).
nlohmann::ordered_json GeometryJson(const ShipGeometry& g) {
  return {{"length_m", g.length_m},         {"beam_m", g.beam_m},
          {"hangar_height_m", g.hangar_height_m}, {"hangar_width_m", g.hangar_width_m},
          {"deck_length_m", g.deck_length_m}, {"deck_height_m", g.deck_height_m},
          {"hangar_face_x_m", g.hangar_face_x_m}, {"reference_point", g.reference_point}};
}

void AppendFacesAndValidity(nlohmann::ordered_json& j, const ShipDatabase& db) {
  nlohmann::ordered_json faces;
  for (int f = 0; f < 6; ++f) {
    if (db.faces[f].held) faces[kFaceNames[f]] = "held";
    else faces[kFaceNames[f]] = db.faces[f].transition_m;
  }
  j["faces"] = faces;
  j["validity"] = {{"mirror_symmetric", db.validity.mirror_symmetric},
                   {"max_interpolation_gap_deg", db.validity.max_interpolation_gap_deg},
                   {"speed_similarity", db.validity.speed_similarity}};
  j["boundary_layer_csv"] = "boundary_layer.csv";
}

// ship.json of `db` as WriteShipDatabase writes it (format version 1, no fits).
nlohmann::ordered_json ShipJson(const ShipDatabase& db) {
  using ordered = nlohmann::ordered_json;
  ordered j;
  j["format"] = kDatabaseFormatName;
  j["format_version"] = kDatabaseFormatVersionWithoutFits;
  j["name"] = db.name;
  j["description"] = db.description;
  j["synthetic"] = db.synthetic;
  for (const auto& [key, value] : kDatabaseUnits) j["units"][key] = value;
  j["geometry"] = GeometryJson(db.geometry);
  const auto spec = db.data_axes.Spec();
  const Vec3d o = db.data_axes.origin_S_m();
  j["data_axes"] = {{"x", spec[0]}, {"y", spec[1]}, {"z", spec[2]}, {"origin_in_S_m", {o.x, o.y, o.z}}};
  j["model_scale"] = db.model_scale;
  j["frequency_scaling"] = db.frequency_scaling;
  j["reference_height_m"] = db.reference_height_m;
  const DataGridWalk walk = WalkInDataAxes(db);
  j["grid"] = {{"x_m", walk.axes[0]}, {"y_m", walk.axes[1]}, {"z_m", walk.axes[2]}};
  AppendFacesAndValidity(j, db);
  ordered configs = ordered::array();
  for (const Configuration& c : db.configurations) configs.push_back(ConfigurationJson(c));
  j["configurations"] = configs;
  return j;
}

// The ship description of `db` (LoadShipDescription's fields, in ship.json's order).
nlohmann::ordered_json ShipDescriptionJson(const ShipDatabase& db) {
  nlohmann::ordered_json j;
  j["format"] = kShipDescriptionFormatName;
  j["name"] = db.name;
  j["description"] = db.description;
  j["geometry"] = GeometryJson(db.geometry);
  j["reference_height_m"] = db.reference_height_m;
  AppendFacesAndValidity(j, db);
  return j;
}

std::string BoundaryLayerCsv(const ShipDatabase& db) {
  std::string bl = "# Atmospheric boundary layer: h above the sea, f = U(h)/V_reference, turbulence intensities and integral scales\n"
                   "h_m,f,Iu,Iv,Iw,Lu_m,Lv_m,Lw_m\n";
  for (const BoundaryLayerRow& r : db.boundary_layer.rows()) {
    AppendNumber(bl, "%.6g", r.height_m);
    for (double v : {r.speed_ratio, r.intensity[0], r.intensity[1], r.intensity[2], r.length_m[0], r.length_m[1], r.length_m[2]}) {
      bl += ',';
      AppendNumber(bl, "%.6g", v);
    }
    bl += '\n';
  }
  return bl;
}

// Component order of the files: data axes; component i of the data is S component SAxisOf(i).
std::string MeanTableCsv(const ShipDatabase& db, const Configuration& c) {
  const DataGridWalk walk = WalkInDataAxes(db);
  std::string mean = "x_m,y_m,z_m,Um,Vm,Wm\n";
  mean.reserve(walk.s_node.size() * 48);
  for (std::size_t s_node : walk.s_node) {
    AppendCoordinates(mean, db, s_node);
    const Vec3d& v = c.mean_ratio_S[s_node];
    for (int i = 0; i < 3; ++i) {
      mean += ',';
      AppendNumber(mean, "%.5g", db.data_axes.SignOf(i) * v[db.data_axes.SAxisOf(i)]);
    }
    mean += '\n';
  }
  return mean;
}

std::string PsdTableCsv(const ShipDatabase& db, const Configuration& c) {
  const DataGridWalk walk = WalkInDataAxes(db);
  std::string psd = "x_m,y_m,z_m,f_hz,pu_per_hz,pv_per_hz,pw_per_hz\n";
  const std::size_t nf = c.psd.frequency_count();
  psd.reserve(walk.s_node.size() * nf * 56);
  for (std::size_t s_node : walk.s_node) {
    for (std::size_t k = 0; k < nf; ++k) {
      AppendCoordinates(psd, db, s_node);
      psd += ',';
      AppendNumber(psd, "%.6g", c.psd.frequency_hz[k]);
      for (int i = 0; i < 3; ++i) {
        psd += ',';
        AppendNumber(psd, "%.4e", c.psd.Row(s_node, db.data_axes.SAxisOf(i))[k]);
      }
      psd += '\n';
    }
  }
  return psd;
}

void WriteConfigurationTables(const fs::path& staging, const ShipDatabase& db, const Configuration& c) {
  fs::create_directories((staging / c.mean_csv).parent_path());
  fs::create_directories((staging / c.psd_csv).parent_path());
  WriteFile(staging / c.mean_csv, MeanTableCsv(db, c));
  WriteFile(staging / c.psd_csv, PsdTableCsv(db, c));
}

}  // namespace

void WriteShipDatabase(const ShipDatabase& db, const std::string& directory) {
  WriteDatabaseFolder(directory, [&](const fs::path& staging) {
    WriteFile(staging / "ship.json", ShipJson(db).dump(2) + "\n");
    WriteFile(staging / "boundary_layer.csv", BoundaryLayerCsv(db));
    for (const Configuration& c : db.configurations) WriteConfigurationTables(staging, db, c);
  });
}

void WriteShipDescription(const ShipDatabase& db, const std::string& directory) {
  WriteFile(fs::path(directory) / kShipDescriptionFile, ShipDescriptionJson(db).dump(2) + "\n");
  WriteFile(fs::path(directory) / "boundary_layer.csv", BoundaryLayerCsv(db));
}

void WriteFittedDatabase(const ShipDatabase& db, const std::vector<FittedConfiguration>& fitted, const std::string& directory) {
  std::vector<std::optional<FittedConfiguration>> fits(fitted.begin(), fitted.end());
  WriteDatabaseCopy(db, db.directory, db.configurations.size(), fits, directory);
}

namespace {
// A file a database names must lie inside its folder: relative, and no ".." once normalised.
void RequireInsideFolder(const std::string& file, const std::string& where) {
  const fs::path p = fs::path(file).lexically_normal();
  if (file.empty() || p.is_absolute() || (!p.empty() && *p.begin() == ".."))
    throw InputError(where, file, "must be a path inside the database folder (relative, without ..)");
}
}  // namespace

void WriteDatabaseCopy(const ShipDatabase& db, const std::string& copy_from, std::size_t first_new_configuration,
                       const std::vector<std::optional<FittedConfiguration>>& fits, const std::string& directory) {
  DECKWAKE_DEMAND(fits.size() == db.configurations.size() && first_new_configuration <= db.configurations.size());
  const fs::path source(copy_from);
  nlohmann::ordered_json j;
  // Every file the source's ship.json names, copied as it is.
  std::vector<std::string> named;
  if (!copy_from.empty()) {
    j = io::ReadOrderedJsonFile((source / "ship.json").string());
    DECKWAKE_DEMAND(j["configurations"].size() == first_new_configuration);
    named.push_back(j["boundary_layer_csv"].get<std::string>());
    for (const auto& c : j["configurations"]) {
      for (const char* key : {"mean_csv", "psd_csv", "fits_json"})
        if (c.contains(key)) named.push_back(c[key].get<std::string>());
      if (c.contains("correlation")) named.push_back(c["correlation"]["coefficients_csv"].get<std::string>());
    }
  } else {
    DECKWAKE_DEMAND(first_new_configuration == 0);
    j = ShipJson(db);
    j["configurations"] = nlohmann::ordered_json::array();
  }
  for (const std::string& file : named) RequireInsideFolder(file, (source / "ship.json").string());
  for (std::size_t c = first_new_configuration; c < db.configurations.size(); ++c) {
    const Configuration& config = db.configurations[c];
    RequireInsideFolder(config.mean_csv, "configuration " + config.name);
    RequireInsideFolder(config.psd_csv, "configuration " + config.name);
    if (config.correlation) RequireInsideFolder(config.correlation->csv, "configuration " + config.name);
  }
  for (std::size_t c = 0; c < db.configurations.size(); ++c)
    if (fits[c]) RequireInsideFolder("fits_" + db.configurations[c].name + ".json", "configuration " + db.configurations[c].name);
  WriteDatabaseFolder(directory, [&](const fs::path& staging) {
    for (const std::string& file : named) {
      const fs::path to = staging / file;
      if (fs::exists(to)) continue;  // two configurations may share a table
      fs::create_directories(to.parent_path());
      std::error_code ec;
      fs::copy_file(source / file, to, ec);
      if (ec) throw InputError((source / file).string(), "", "could not be copied: " + ec.message());
    }
    if (copy_from.empty()) WriteFile(staging / "boundary_layer.csv", BoundaryLayerCsv(db));
    for (std::size_t c = first_new_configuration; c < db.configurations.size(); ++c) {
      const Configuration& config = db.configurations[c];
      for (const std::string& file : {config.mean_csv, config.psd_csv})
        if (std::find(named.begin(), named.end(), file) != named.end())
          throw InputError(directory, file, "is already a file of the database; choose another configuration name");
      WriteConfigurationTables(staging, db, config);
      named.push_back(config.mean_csv);
      named.push_back(config.psd_csv);
      j["configurations"].push_back(ConfigurationJson(config));
      if (!config.provenance_json.empty())
        j["configurations"].back()["provenance"] = nlohmann::ordered_json::parse(config.provenance_json);
      if (config.correlation) {
        if (std::find(named.begin(), named.end(), config.correlation->csv) != named.end())
          throw InputError(directory, config.correlation->csv, "is already a file of the database");
        named.push_back(config.correlation->csv);
        WriteFile(staging / config.correlation->csv, CorrelationCsv(db.grid, *config.correlation));
        j["configurations"].back()["correlation"] = CorrelationJson(*config.correlation);
      }
    }
    bool version_2 = false;
    for (const auto& c : j["configurations"]) version_2 = version_2 || c.contains("fits_json") || c.contains("correlation") || c.contains("provenance");
    for (std::size_t c = 0; c < db.configurations.size(); ++c) {
      if (!fits[c]) continue;
      // A fits file name that another file already uses gets a prefix.
      std::string name = "fits_" + db.configurations[c].name + ".json";
      while (std::find(named.begin(), named.end(), name) != named.end()) name = "fitted_" + name;
      named.push_back(name);
      j["configurations"][c]["fits_json"] = name;
      WriteFile(staging / name, FilterTableJson(db, db.configurations[c], *fits[c]));
      version_2 = true;
    }
    j["format_version"] = version_2 ? kDatabaseFormatVersion : kDatabaseFormatVersionWithoutFits;
    WriteFile(staging / "ship.json", j.dump(2) + "\n");
    // The result must load as every run loads it, before it is put in place.
    (void)LoadShipDatabase(staging.string());
  });
}
}  // namespace deckwake::airwake
