// Ship database folders (engine/airwake/database_io.h): write -> load round trips through the
// frigate data axes, the ship's own effect computed at load, no overwriting, and one test per
// defect the loader must reject, each made by editing one file of a freshly written test database
// and checking that the message names the file, the line or field, and the offending value.
#include "engine/airwake/database_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "tests/support/temporary_directory.h"
#include "tests/support/test_database.h"

namespace deckwake::airwake {
namespace {

namespace fs = std::filesystem;
using deckwake::testing::kTestConfigurationCount;
using deckwake::testing::MakeTestDatabase;
using deckwake::testing::ReadFile;
using deckwake::testing::TemporaryDirectory;
using deckwake::testing::TestMeanRatio;
using deckwake::testing::TestPsd;
using deckwake::testing::WriteTestDatabase;

constexpr double kTight = 1e-12;  ///< exact arithmetic on small numbers, up to rounding
// Mean ratios are written with %.5g and PSDs with %.4e: five significant digits either way, so a
// printed value is within half a unit of the fifth digit, 0.5e-4 |x|, of the true one; reading it back
// rounds once more (a few eps, covered by kTight).
constexpr double kFiveDigits = 0.5e-4;

double PrintTolerance(double value) { return (kFiveDigits + kTight) * std::abs(value); }

// f(h) of the test database's boundary layer (heights 1, 10, 40 m; f 0.8, 1.0, 1.2), held beyond.
double TestSpeedRatio(double h) {
  if (h <= 1.0) return 0.8;
  if (h <= 10.0) return 0.8 + 0.2 * (h - 1.0) / 9.0;
  if (h <= 40.0) return 1.0 + 0.2 * (h - 10.0) / 30.0;
  return 1.2;
}

std::map<std::string, std::string> Snapshot(const std::string& directory) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(directory))
    files[e.path().filename().string()] = ReadFile(e.path().string());
  return files;
}

class DatabaseIoTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = WriteTestDatabase(tmp_.Sub("db")); }

  std::string File(const std::string& name) const { return (fs::path(dir_) / name).string(); }

  // Lines of a file without their '\n' (the text ends with one, so the last element is empty).
  std::vector<std::string> Lines(const std::string& name) const {
    std::vector<std::string> lines;
    std::stringstream in(ReadFile(File(name)));
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
  void SetLines(const std::string& name, const std::vector<std::string>& lines) const {
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    testing::WriteFile(File(name), text);
  }
  // Removes 1-based line `line`, returning it.
  std::string DeleteLine(const std::string& name, std::size_t line) const {
    std::vector<std::string> lines = Lines(name);
    EXPECT_LE(line, lines.size());
    const std::string removed = lines[line - 1];
    lines.erase(lines.begin() + static_cast<long>(line - 1));
    SetLines(name, lines);
    return removed;
  }
  // Replaces cell `column` (1-based) of 1-based line `line`.
  void SetCell(const std::string& name, std::size_t line, std::size_t column, const std::string& value) const {
    std::vector<std::string> lines = Lines(name);
    std::vector<std::string> cells;
    std::stringstream in(lines.at(line - 1));
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    ASSERT_LE(column, cells.size());
    ASSERT_NE(cells[column - 1], value) << "the edit must change something";
    cells[column - 1] = value;
    std::string joined;
    for (std::size_t i = 0; i < cells.size(); ++i) joined += (i ? "," : "") + cells[i];
    lines[line - 1] = joined;
    SetLines(name, lines);
  }
  void EditJson(const std::function<void(nlohmann::ordered_json&)>& edit) const {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(ReadFile(File("ship.json")));
    edit(j);
    testing::WriteFile(File("ship.json"), j.dump(2) + "\n");
  }

  // Loads the (edited) database; returns the InputError message, failing if nothing is thrown.
  std::string LoadError() const {
    try {
      LoadShipDatabase(dir_);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "LoadShipDatabase(" << dir_ << ") did not throw InputError";
    return "";
  }
  // Expects every one of `parts` in `message`.
  static void ExpectMentions(const std::string& message, const std::vector<std::string>& parts) {
    for (const auto& part : parts) EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  }

  TemporaryDirectory tmp_;
  std::string dir_;
};

// ---------------------------------------------------------------------------------------------
// Round trips

TEST_F(DatabaseIoTest, RoundTripKeepsTheGridInS) {
  const ShipDatabase db = LoadShipDatabase(dir_);
  const ShipDatabase ref = MakeTestDatabase();
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(db.grid.size(i), ref.grid.size(i)) << "axis " << i;
    for (std::size_t k = 0; k < ref.grid.size(i); ++k) EXPECT_NEAR(db.grid.axis(i)[k], ref.grid.axis(i)[k], kTight);
  }
  EXPECT_EQ(db.data_axes.Spec(), ref.data_axes.Spec());
  EXPECT_EQ(db.data_axes.origin_S_m(), ref.data_axes.origin_S_m());
}

TEST_F(DatabaseIoTest, RoundTripKeepsMeanAndPsdAtEveryNode) {
  const ShipDatabase db = LoadShipDatabase(dir_);
  ASSERT_EQ(db.configurations.size(), static_cast<std::size_t>(kTestConfigurationCount));
  for (int c = 0; c < kTestConfigurationCount; ++c) {
    const Configuration& config = db.configurations[c];
    ASSERT_EQ(config.mean_ratio_S.size(), db.grid.node_count());
    EXPECT_EQ(config.psd.frequency_hz, (std::vector<double>{0.1, 0.5, 1.0, 2.0}));
    for (std::size_t n = 0; n < db.grid.node_count(); ++n) {
      const Vec3d p = db.grid.NodePosition(n);
      const Vec3d expected = TestMeanRatio(c, p);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(config.mean_ratio_S[n][i], expected[i], PrintTolerance(expected[i]))
            << "configuration " << c << " node " << n << " component " << i;
        for (std::size_t k = 0; k < config.psd.frequency_count(); ++k) {
          const double psd = TestPsd(c, i, p);
          EXPECT_NEAR(config.psd.Row(n, i)[k], psd, PrintTolerance(psd))
              << "configuration " << c << " node " << n << " component " << i << " frequency " << k;
        }
      }
    }
  }
}

// The ship's own fields, those a ship description holds too.
void ExpectSameShipFields(const ShipDatabase& db, const ShipDatabase& ref) {
  EXPECT_EQ(db.name, ref.name);
  EXPECT_EQ(db.description, ref.description);
  EXPECT_EQ(db.geometry.length_m, ref.geometry.length_m);
  EXPECT_EQ(db.geometry.beam_m, ref.geometry.beam_m);
  EXPECT_EQ(db.geometry.hangar_height_m, ref.geometry.hangar_height_m);
  EXPECT_EQ(db.geometry.hangar_width_m, ref.geometry.hangar_width_m);
  EXPECT_EQ(db.geometry.deck_length_m, ref.geometry.deck_length_m);
  EXPECT_EQ(db.geometry.deck_height_m, ref.geometry.deck_height_m);
  EXPECT_EQ(db.geometry.hangar_face_x_m, ref.geometry.hangar_face_x_m);
  EXPECT_EQ(db.geometry.reference_point, ref.geometry.reference_point);
  EXPECT_EQ(db.reference_height_m, ref.reference_height_m);
  for (int f = 0; f < 6; ++f) {
    EXPECT_EQ(db.faces[f].held, ref.faces[f].held) << kFaceNames[f];
    EXPECT_EQ(db.faces[f].transition_m, ref.faces[f].transition_m) << kFaceNames[f];
  }
  EXPECT_EQ(db.validity.mirror_symmetric, ref.validity.mirror_symmetric);
  EXPECT_EQ(db.validity.max_interpolation_gap_deg, ref.validity.max_interpolation_gap_deg);
  EXPECT_EQ(db.validity.speed_similarity, ref.validity.speed_similarity);
  ASSERT_EQ(db.boundary_layer.rows().size(), ref.boundary_layer.rows().size());
  for (std::size_t r = 0; r < ref.boundary_layer.rows().size(); ++r) {
    const BoundaryLayerRow &a = db.boundary_layer.rows()[r], &b = ref.boundary_layer.rows()[r];
    EXPECT_EQ(a.height_m, b.height_m);
    EXPECT_EQ(a.speed_ratio, b.speed_ratio);
    EXPECT_EQ(a.intensity, b.intensity);
    EXPECT_EQ(a.length_m, b.length_m);
  }
}

TEST_F(DatabaseIoTest, RoundTripKeepsTheOtherFields) {
  const ShipDatabase db = LoadShipDatabase(dir_);
  const ShipDatabase ref = MakeTestDatabase();
  EXPECT_EQ(db.directory, dir_);
  EXPECT_EQ(db.synthetic, ref.synthetic);
  EXPECT_EQ(db.model_scale, ref.model_scale);
  EXPECT_EQ(db.frequency_scaling, ref.frequency_scaling);
  ExpectSameShipFields(db, ref);
  for (int c = 0; c < kTestConfigurationCount; ++c) {
    const Configuration &a = db.configurations[c], &b = ref.configurations[c];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.wind_kt, b.wind_kt);
    EXPECT_EQ(a.beta_deg, b.beta_deg);
    EXPECT_EQ(a.phi_deg, b.phi_deg);
    EXPECT_EQ(a.sideslip_reach_deg, b.sideslip_reach_deg);
    EXPECT_EQ(a.mean_csv, b.mean_csv);
    EXPECT_EQ(a.psd_csv, b.psd_csv);
  }
}

// A ship description written from a database reads back as its ship fields, and its JSON fields and
// boundary-layer file are those of the database's own ship.json and boundary_layer.csv.
TEST_F(DatabaseIoTest, ShipDescriptionRoundTripsAndMatchesShipJson) {
  const std::string dir = tmp_.Sub("description");
  fs::create_directories(dir);
  WriteShipDescription(MakeTestDatabase(), dir);
  const std::string path = (fs::path(dir) / kShipDescriptionFile).string();
  ExpectSameShipFields(LoadShipDescription(path), MakeTestDatabase());
  const nlohmann::ordered_json d = nlohmann::ordered_json::parse(ReadFile(path));
  const nlohmann::ordered_json ship = nlohmann::ordered_json::parse(ReadFile(File("ship.json")));
  EXPECT_EQ(d["format"], kShipDescriptionFormatName);
  for (const char* key : {"name", "description", "geometry", "reference_height_m", "faces", "validity", "boundary_layer_csv"})
    EXPECT_EQ(d[key], ship[key]) << key;
  EXPECT_EQ(ReadFile((fs::path(dir) / "boundary_layer.csv").string()), ReadFile(File("boundary_layer.csv")));
}

TEST_F(DatabaseIoTest, FilesAreInFrigateAxes) {
  // First row of a mean file: data node (X, Y, Z) = (-18, -6, 2) is S node (8, -6, -2) (X aft, Z up,
  // data origin at x_S = -10); Um and Wm change sign, Vm does not.
  const Vec3d m = TestMeanRatio(0, {8.0, -6.0, -2.0});  // (-0.984, -0.018, 0.012)
  EXPECT_NEAR(m.x, -0.984, kTight);
  const std::vector<std::string> mean = Lines("mean_v50_b0.csv");
  ASSERT_GE(mean.size(), 2u);
  EXPECT_EQ(mean[0], "x_m,y_m,z_m,Um,Vm,Wm");
  EXPECT_EQ(mean[1], "-18,-6,2,0.984,-0.018,-0.012");
  const std::vector<std::string> psd = Lines("psd_v50_b0.csv");
  ASSERT_GE(psd.size(), 2u);
  EXPECT_EQ(psd[0], "x_m,y_m,z_m,f_hz,pu_per_hz,pv_per_hz,pw_per_hz");
  EXPECT_EQ(psd[1], "-18,-6,2,0.1,1.0800e-03,2.1600e-03,3.2400e-03");  // 1e-3 (i + 1) (1 + 0.01 * 8)
  // 4 x 3 x 3 nodes, 4 frequencies each.
  EXPECT_EQ(mean.size(), 1u + 36u);
  EXPECT_EQ(psd.size(), 1u + 36u * 4u);
}

TEST_F(DatabaseIoTest, RoundTripThroughPermutedAxes) {
  ShipDatabase ref = MakeTestDatabase();
  ref.data_axes = frames::DataAxes::FromSpec({"+y_S", "-z_S", "-x_S"}, {1.0, -2.0, 0.5}, "test");
  const std::string other = tmp_.Sub("permuted");
  WriteShipDatabase(ref, other);
  const ShipDatabase db = LoadShipDatabase(other);
  EXPECT_EQ(db.data_axes.Spec(), ref.data_axes.Spec());
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(db.grid.size(i), ref.grid.size(i));
    for (std::size_t k = 0; k < ref.grid.size(i); ++k) EXPECT_NEAR(db.grid.axis(i)[k], ref.grid.axis(i)[k], kTight);
  }
  for (int c = 0; c < kTestConfigurationCount; ++c) {
    for (std::size_t n = 0; n < db.grid.node_count(); ++n) {
      const Vec3d p = db.grid.NodePosition(n);
      const Vec3d expected = TestMeanRatio(c, p);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(db.configurations[c].mean_ratio_S[n][i], expected[i], PrintTolerance(expected[i]));
        const double psd = TestPsd(c, i, p);
        EXPECT_NEAR(db.configurations[c].psd.Row(n, i)[2], psd, PrintTolerance(psd));
      }
    }
  }
}

TEST_F(DatabaseIoTest, ShipEffectIsMeanMinusBoundaryLayerFreeStream) {
  // seed 000 sec. 3.2: Delta = Um - f(h) e_rel, e_rel the unit relative wind, horizontal in W,
  // expressed in the banked ship frame; h = deck height - z_W of the node (NED z is down).
  const ShipDatabase db = LoadShipDatabase(dir_);
  const double deck_height_m = MakeTestDatabase().geometry.deck_height_m;
  for (int c : {0, 1, 4}) {  // head wind, 15 deg sideslip, and 15 deg sideslip banked 10 deg
    const Configuration& config = db.configurations[c];
    const double beta = units::DegToRad(config.beta_deg), phi = units::DegToRad(config.phi_deg);
    // e_W = (-cos beta, sin beta, 0); S is W rolled by phi about x: e_S = Rx(phi)^T e_W.
    const Vec3d e_S{-std::cos(beta), std::cos(phi) * std::sin(beta), -std::sin(phi) * std::sin(beta)};
    for (std::size_t n = 0; n < db.grid.node_count(); ++n) {
      const Vec3d p = db.grid.NodePosition(n);
      const double z_W = std::sin(phi) * p.y + std::cos(phi) * p.z;
      const double f = TestSpeedRatio(deck_height_m - z_W);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(config.ship_effect_S[n][i], config.mean_ratio_S[n][i] - f * e_S[i], kTight)
            << "configuration " << c << " node " << n << " component " << i;
      }
    }
  }
  // A hand-checked node: head wind at (0, 0, -8): h = 16 m, f = 1.04, Delta_x = Um_x + 1.04.
  const std::size_t node = db.grid.NodeIndex(2, 1, 1);
  ASSERT_EQ(db.grid.NodePosition(node), (Vec3d{0.0, 0.0, -8.0}));
  EXPECT_NEAR(db.configurations[0].ship_effect_S[node].x, db.configurations[0].mean_ratio_S[node].x + 1.04, kTight);
}

TEST_F(DatabaseIoTest, WritingIntoANonEmptyDirectoryThrowsAndKeepsTheFirst) {
  const auto before = Snapshot(dir_);
  ASSERT_GT(before.size(), 3u);
  ShipDatabase changed = MakeTestDatabase();
  changed.name = "a different ship";
  try {
    WriteShipDatabase(changed, dir_);
    ADD_FAILURE() << "writing into a non-empty directory did not throw";
  } catch (const InputError& e) {
    ExpectMentions(e.what(), {dir_, "not empty"});
  }
  EXPECT_EQ(Snapshot(dir_), before);
  EXPECT_FALSE(fs::exists(dir_ + ".partial"));
  EXPECT_EQ(LoadShipDatabase(dir_).name, "test ship");
}

TEST_F(DatabaseIoTest, WritesIntoAnExistingEmptyDirectoryByteIdentically) {
  const std::string other = tmp_.Sub("empty");
  fs::create_directories(other);
  WriteShipDatabase(MakeTestDatabase(), other);
  EXPECT_EQ(Snapshot(other), Snapshot(dir_));  // deterministic output
  EXPECT_FALSE(fs::exists(other + ".partial"));
}

// Found while writing these tests: with a trailing separator the staging folder
// (parent_path() / (filename() + ".partial")) becomes "<dir>/.partial", inside the target, so the
// final fs::remove(target) fails on a non-empty directory and a std::filesystem_error (not an
// InputError) escapes, leaving an empty directory behind.
TEST_F(DatabaseIoTest, WritesIntoADirectoryGivenWithATrailingSlash) {
  const std::string other = tmp_.Sub("slash");
  EXPECT_NO_THROW(WriteShipDatabase(MakeTestDatabase(), other + "/"));
  EXPECT_NO_THROW(LoadShipDatabase(other));
}

// ---------------------------------------------------------------------------------------------
// Rejected defects: one edit each.

TEST_F(DatabaseIoTest, RejectsMissingNode) {
  const std::string removed = DeleteLine("mean_v50_b0.csv", 3);
  ASSERT_EQ(removed.rfind("-18,-6,8,", 0), 0u) << removed;
  ExpectMentions(LoadError(), {File("mean_v50_b0.csv"), "1 grid node(s) missing", "(-18, -6, 8)"});
}

TEST_F(DatabaseIoTest, RejectsDuplicateNode) {
  std::vector<std::string> lines = Lines("mean_v50_b0.csv");
  lines.insert(lines.begin() + 3, lines[1]);  // line 2 again as line 4
  SetLines("mean_v50_b0.csv", lines);
  ExpectMentions(LoadError(), {File("mean_v50_b0.csv") + ":4", "(-18, -6, 2)", "duplicate node", "also at line 2"});
}

TEST_F(DatabaseIoTest, RejectsNodeOffTheGrid) {
  SetCell("mean_v50_b15.csv", 2, 1, "-17");
  ExpectMentions(LoadError(), {File("mean_v50_b15.csv") + ":2:1 (x_m)", "'-17'", "not a node of grid axis x_m"});
}

TEST_F(DatabaseIoTest, RejectsNonMonotoneGridAxis) {
  EditJson([](nlohmann::ordered_json& j) {
    ASSERT_EQ(j["grid"]["x_m"], nlohmann::ordered_json({-18.0, -10.0, -4.0, 2.0}));
    j["grid"]["x_m"] = {-18.0, -4.0, -10.0, 2.0};
  });
  ExpectMentions(LoadError(), {File("ship.json"), "/grid/x_m/2", "'-10'", "strictly increasing"});
}

TEST_F(DatabaseIoTest, RejectsNanInMeanCsv) {
  SetCell("mean_v50_b0.csv", 5, 4, "nan");
  ExpectMentions(LoadError(), {File("mean_v50_b0.csv") + ":5:4 (Um)", "'nan'", "finite"});
}

TEST_F(DatabaseIoTest, RejectsInfInPsdCsv) {
  SetCell("psd_v50_b15.csv", 7, 6, "inf");
  ExpectMentions(LoadError(), {File("psd_v50_b15.csv") + ":7:6 (pv_per_hz)", "'inf'", "finite"});
}

TEST_F(DatabaseIoTest, RejectsNegativePsd) {
  SetCell("psd_v50_b0.csv", 3, 7, "-1.0000e-03");
  ExpectMentions(LoadError(), {File("psd_v50_b0.csv") + ":3:7 (pw_per_hz)", "'-0.001'", ">= 0"});
}

TEST_F(DatabaseIoTest, RejectsAPsdWhoseVarianceExceedsTheReferenceWind) {
  // docs/valid_ranges.md: a 1e308 value passed db check before and gave NaN wake rows.
  SetCell("psd_v50_b15.csv", 7, 6, "1e308");
  ExpectMentions(LoadError(), {File("psd_v50_b15.csv"), "(sigma/V)^2", "at most 1"});
}

TEST_F(DatabaseIoTest, RejectsAMeanVelocityRatioBeyondItsRange) {
  SetCell("mean_v50_b0.csv", 5, 4, "1e308");
  ExpectMentions(LoadError(), {File("mean_v50_b0.csv") + ":5:4 (Um)", "'1e+308'", "[-3, 3]"});
}

TEST_F(DatabaseIoTest, RejectsPsdNodeWithAMissingFrequencyRow) {
  // Lines 6..9 are the second node's four frequencies; drop its 0.5 Hz row.
  const std::string removed = DeleteLine("psd_v50_b0.csv", 7);
  ASSERT_EQ(removed.rfind("-18,-6,8,0.5,", 0), 0u) << removed;
  ExpectMentions(LoadError(), {File("psd_v50_b0.csv") + ":6", "(-18, -6, 8)", "3 frequency rows", "same 4 frequencies"});
}

TEST_F(DatabaseIoTest, RejectsFrequencyDifferingBetweenNodes) {
  SetCell("psd_v50_b0.csv", 7, 4, "0.6");
  ExpectMentions(LoadError(), {File("psd_v50_b0.csv") + ":7:4 (f_hz)", "'0.6'", "expected 0.5"});
}

TEST_F(DatabaseIoTest, RejectsDuplicateConfiguration) {
  EditJson([](nlohmann::ordered_json& j) { j["configurations"][1]["beta_deg"] = 0.0; });  // now as [0]
  ExpectMentions(LoadError(), {File("ship.json"), "/configurations/1", "wind_kt 50, beta_deg 0, phi_deg 0",
                               "duplicate configuration", "/configurations/0 'v50_b0'"});
}

TEST_F(DatabaseIoTest, RejectsDuplicateConfigurationName) {
  EditJson([](nlohmann::ordered_json& j) { j["configurations"][3]["name"] = "v50_b15"; });
  ExpectMentions(LoadError(), {File("ship.json"), "/configurations/3/name", "'v50_b15'",
                               "duplicate configuration name", "/configurations/1"});
}

TEST_F(DatabaseIoTest, RejectsUnknownUnitInCsvHeader) {
  std::vector<std::string> lines = Lines("mean_v25_b0.csv");
  ASSERT_EQ(lines[0], "x_m,y_m,z_m,Um,Vm,Wm");
  lines[0] = "x_ft,y_m,z_m,Um,Vm,Wm";
  SetLines("mean_v25_b0.csv", lines);
  ExpectMentions(LoadError(), {File("mean_v25_b0.csv"), "header column 1", "'x_ft'", "unknown unit 'ft'"});
}

TEST_F(DatabaseIoTest, RejectsUnknownUnitInShipJson) {
  EditJson([](nlohmann::ordered_json& j) {
    ASSERT_EQ(j["units"]["length"], "m");
    j["units"]["length"] = "ft";
  });
  ExpectMentions(LoadError(), {File("ship.json"), "/units/length", "'ft'", "unknown unit", "'m'"});
}

TEST_F(DatabaseIoTest, RejectsUnknownKeyInShipJson) {
  EditJson([](nlohmann::ordered_json& j) {
    ASSERT_TRUE(j.contains("model_scale"));
    j["model_scal"] = j["model_scale"];
    j.erase("model_scale");
  });
  ExpectMentions(LoadError(), {File("ship.json"), "model_scal", "not a known field"});
}

TEST_F(DatabaseIoTest, RejectsUnknownKeyInAConfiguration) {
  EditJson([](nlohmann::ordered_json& j) {
    auto& c = j["configurations"][2];
    c["wind_kts"] = c["wind_kt"];
    c.erase("wind_kt");
  });
  ExpectMentions(LoadError(), {File("ship.json"), "/configurations/2/wind_kts", "not a known field"});
}

TEST_F(DatabaseIoTest, RejectsMissingRequiredField) {
  EditJson([](nlohmann::ordered_json& j) { ASSERT_EQ(j["geometry"].erase("beam_m"), 1u); });
  ExpectMentions(LoadError(), {File("ship.json"), "/geometry/beam_m", "required but missing"});
}

TEST_F(DatabaseIoTest, RejectsWrongFormatVersion) {
  EditJson([](nlohmann::ordered_json& j) {
    ASSERT_EQ(j["format_version"], kDatabaseFormatVersionWithoutFits);  // what WriteShipDatabase writes
    j["format_version"] = 3;
  });
  ExpectMentions(LoadError(), {File("ship.json"), "format_version", "'3'", "unsupported"});
}

TEST_F(DatabaseIoTest, VersionOneRefusesFitsAndVersionTwoNamesAMissingFitsFile) {
  // fits_json is a version-2 key: in a version-1 file it is an unknown key.
  EditJson([](nlohmann::ordered_json& j) { j["configurations"][0]["fits_json"] = "fits.json"; });
  ExpectMentions(LoadError(), {File("ship.json"), "fits_json"});
  EditJson([](nlohmann::ordered_json& j) { j["format_version"] = 2; });
  ExpectMentions(LoadError(), {"fits.json"});
}

TEST_F(DatabaseIoTest, RejectsWrongFormatName) {
  EditJson([](nlohmann::ordered_json& j) { j["format"] = "some-other-format"; });
  ExpectMentions(LoadError(), {File("ship.json"), "format", "'some-other-format'", kDatabaseFormatName});
}

TEST_F(DatabaseIoTest, RejectsMalformedShipJsonWithItsLine) {
  std::vector<std::string> lines = Lines("ship.json");
  ASSERT_GT(lines.size(), 5u);
  lines[4] += " oops";  // line 5
  SetLines("ship.json", lines);
  ExpectMentions(LoadError(), {File("ship.json") + ":5:", "not valid JSON"});
}

TEST_F(DatabaseIoTest, RejectsBoundaryLayerNotOneAtTheReferenceHeight) {
  // boundary_layer.csv: comment, header, then rows at 1, 10 (the reference height) and 40 m.
  const std::vector<std::string> lines = Lines("boundary_layer.csv");
  ASSERT_EQ(lines.at(3).rfind("10,1,", 0), 0u) << lines.at(3);
  SetCell("boundary_layer.csv", 4, 2, "1.05");
  ExpectMentions(LoadError(), {File("boundary_layer.csv"), "f(10 m) = 1.05", "must be 1 within 0.01", "reference_height_m"});
}

TEST_F(DatabaseIoTest, RejectsBoundaryLayerValuesOutsideTheirRanges) {
  // docs/valid_ranges.md: heights [0, 1000] m, f [0, 3], intensities [0, 1], lengths (0, 10000] m.
  // Row 5 of the file is the 40 m row (comment, header, 1 m, 10 m, 40 m); columns h_m,f,Iu,Iv,Iw,Lu_m,Lv_m,Lw_m.
  const std::string original = testing::ReadFile(File("boundary_layer.csv"));
  const struct {
    int column;
    const char* value;
    const char* rule;
  } cases[] = {{1, "2000", "must lie in [0, 1000] m"},
               {2, "4", "must lie in [0, 3]"},
               {4, "1.5", "must lie in [0, 1]"},
               {8, "1e6", "must lie in (0, 10000] m"}};
  for (const auto& c : cases) {
    testing::WriteFile(File("boundary_layer.csv"), original);
    SetCell("boundary_layer.csv", 5, c.column, c.value);
    ExpectMentions(LoadError(), {File("boundary_layer.csv") + ":5:" + std::to_string(c.column), c.rule});
  }
}

TEST_F(DatabaseIoTest, RejectsBadDataAxesSpec) {
  EditJson([](nlohmann::ordered_json& j) {
    ASSERT_EQ(j["data_axes"]["y"], "+y_S");
    j["data_axes"]["y"] = "+q_S";
  });
  ExpectMentions(LoadError(), {File("ship.json"), "/data_axes/y", "'+q_S'", "must be one of"});
}

TEST_F(DatabaseIoTest, RejectsDataAxesUsingAnAxisTwice) {
  EditJson([](nlohmann::ordered_json& j) { j["data_axes"]["z"] = "+x_S"; });
  ExpectMentions(LoadError(), {File("ship.json"), "/data_axes/z", "'+x_S'", "already used"});
}

TEST_F(DatabaseIoTest, RejectsBadFaceValue) {
  struct Case {
    nlohmann::ordered_json value;
    std::string printed;
  };
  for (const Case& c : {Case{"open", "'\"open\"'"}, Case{0, "'0'"}, Case{-2.5, "'-2.5'"}}) {
    TemporaryDirectory fresh;
    dir_ = WriteTestDatabase(fresh.Sub("db"));
    EditJson([&](nlohmann::ordered_json& j) { j["faces"]["top"] = c.value; });
    ExpectMentions(LoadError(), {File("ship.json"), "/faces/top", c.printed, "transition width"});
  }
}

TEST_F(DatabaseIoTest, RejectsBankedConfigurationWithoutItsUnbankedTwin) {
  // configurations[4] (15 deg, banked 10 deg) moved to 20 deg, where no phi = 0 configuration is.
  EditJson([](nlohmann::ordered_json& j) {
    ASSERT_EQ(j["configurations"][4]["phi_deg"], 10.0);
    j["configurations"][4]["beta_deg"] = 20.0;
  });
  ExpectMentions(LoadError(), {File("ship.json"), "configurations", "banked configurations at beta_deg 20", "phi_deg 0"});
}

TEST_F(DatabaseIoTest, RejectsMissingCsvFile) {
  ASSERT_TRUE(fs::remove(File("psd_v25_b0.csv")));
  ExpectMentions(LoadError(), {File("psd_v25_b0.csv"), "missing file"});
}

}  // namespace
}  // namespace deckwake::airwake
