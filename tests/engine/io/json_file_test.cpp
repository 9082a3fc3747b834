// Strict JSON input (engine/io/json_file.h): parse errors at file:line:column, typed field access
// that names the field of a missing or mistyped value, and typo detection.
#include "engine/io/json_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "engine/core/input_error.h"
#include "tests/support/temporary_directory.h"

namespace deckwake::io {
namespace {

using testing::TemporaryDirectory;

constexpr const char* kWhere = "db/ship.json";

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return "";
}

const nlohmann::json& Sample() {
  static const nlohmann::json j = nlohmann::json::parse(R"({
    "wind_kt": 35.5, "zero": 0, "negative": -2, "name": "frigate", "synthetic": true,
    "grid": [1, 2.5, 4], "mixed": [1, "two", 3], "geometry": {"length_m": 120},
    "configurations": [{"name": "a"}], "nothing": null
  })");
  return j;
}

TEST(JsonFileTest, ReadsAValidFile) {
  TemporaryDirectory dir;
  const std::string path = dir.Sub("ok.json");
  testing::WriteFile(path, "{\"a\": [1, 2], \"b\": {\"c\": \"d\"}}\n");
  const nlohmann::json j = ReadJsonFile(path);
  EXPECT_EQ(j["a"][1].get<int>(), 2);
  EXPECT_EQ(j["b"]["c"].get<std::string>(), "d");
}

TEST(JsonFileTest, ParseErrorGivesFileLineAndColumn) {
  TemporaryDirectory dir;
  const std::string path = dir.Sub("bad.json");
  // The stray ']' is on line 3, column 8.
  testing::WriteFile(path, "{\n  \"a\": 1,\n  \"b\": ],\n  \"c\": 2\n}\n");
  const std::string message = ErrorOf([&] { ReadJsonFile(path); });
  EXPECT_NE(message.find(path + ":3:8"), std::string::npos) << message;
  EXPECT_NE(message.find("not valid JSON"), std::string::npos) << message;
}

TEST(JsonFileTest, ParseErrorOnFirstLine) {
  TemporaryDirectory dir;
  const std::string path = dir.Sub("bad.json");
  testing::WriteFile(path, "{\"a\" 1}\n");  // missing ':' before the '1' at column 6
  const std::string message = ErrorOf([&] { ReadJsonFile(path); });
  EXPECT_NE(message.find(path + ":1:6"), std::string::npos) << message;
}

TEST(JsonFileTest, MissingFileNamesThePath) {
  TemporaryDirectory dir;
  const std::string path = dir.Sub("absent.json");
  const std::string message = ErrorOf([&] { ReadJsonFile(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("missing file"), std::string::npos) << message;
}

TEST(JsonObjectTest, ConstructorRejectsANonObject) {
  const nlohmann::json array = nlohmann::json::array({1, 2});
  const std::string message = ErrorOf([&] { JsonObject(array, kWhere); });
  EXPECT_NE(message.find(kWhere), std::string::npos) << message;
  EXPECT_NE(message.find("must be a JSON object"), std::string::npos) << message;
}

TEST(JsonObjectTest, TypedGettersReturnTheValues) {
  const JsonObject o(Sample(), kWhere);
  EXPECT_EQ(o.where(), kWhere);
  EXPECT_EQ(o.FieldWhere("wind_kt"), std::string(kWhere) + ": /wind_kt");  // a JSON pointer (RFC 6901)
  EXPECT_EQ(o.ElementWhere("grid", 2), std::string(kWhere) + ": /grid/2");
  EXPECT_EQ(o.FieldWhere("a/b~c"), std::string(kWhere) + ": /a~1b~0c");  // escaped
  EXPECT_TRUE(o.Has("nothing"));
  EXPECT_FALSE(o.Has("absent"));
  EXPECT_EQ(o.Number("wind_kt"), 35.5);
  EXPECT_EQ(o.Number("negative"), -2.0);
  EXPECT_EQ(o.PositiveNumber("wind_kt"), 35.5);
  EXPECT_EQ(o.String("name"), "frigate");
  EXPECT_TRUE(o.Bool("synthetic"));
  EXPECT_EQ(o.NumberArray("grid"), (std::vector<double>{1, 2.5, 4}));
  EXPECT_EQ(o.Array("configurations").size(), 1u);
  EXPECT_TRUE(o.Raw("nothing").is_null());
  const JsonObject g = o.Object("geometry");
  EXPECT_EQ(g.Number("length_m"), 120.0);
  EXPECT_EQ(g.FieldWhere("length_m"), std::string(kWhere) + ": /geometry/length_m");
  EXPECT_EQ(g.where(), std::string(kWhere) + ": /geometry");
}

TEST(JsonObjectTest, MissingFieldIsNamed) {
  const JsonObject o(Sample(), kWhere);
  for (const auto& get : std::vector<std::function<void()>>{
           [&] { o.Number("beam_m"); }, [&] { o.String("beam_m"); }, [&] { o.Bool("beam_m"); },
           [&] { o.NumberArray("beam_m"); }, [&] { o.Object("beam_m"); }, [&] { o.Array("beam_m"); },
           [&] { o.Raw("beam_m"); }, [&] { o.PositiveNumber("beam_m"); }}) {
    const std::string message = ErrorOf(get);
    EXPECT_NE(message.find(std::string(kWhere) + ": /beam_m"), std::string::npos) << message;
    EXPECT_NE(message.find("required but missing"), std::string::npos) << message;
  }
  const std::string nested = ErrorOf([&] { o.Object("geometry").Number("beam_m"); });
  EXPECT_NE(nested.find(std::string(kWhere) + ": /geometry/beam_m"), std::string::npos) << nested;
}

TEST(JsonObjectTest, WrongTypeIsNamedWithTheValue) {
  const JsonObject o(Sample(), kWhere);
  struct Case {
    std::function<void()> get;
    std::string field, value, rule;
  };
  const std::vector<Case> cases = {
      {[&] { o.Number("name"); }, "name", "'\"frigate\"'", "must be a number"},
      {[&] { o.Number("synthetic"); }, "synthetic", "'true'", "must be a number"},
      {[&] { o.String("wind_kt"); }, "wind_kt", "'35.5'", "must be a string"},
      {[&] { o.Bool("zero"); }, "zero", "'0'", "must be true or false"},
      {[&] { o.NumberArray("wind_kt"); }, "wind_kt", "'35.5'", "must be an array of numbers"},
      {[&] { o.NumberArray("mixed"); }, "mixed/1", "'\"two\"'", "must be a number"},
      {[&] { o.Object("grid"); }, "grid", "'[1,2.5,4]'", "must be a JSON object"},
      {[&] { o.Array("geometry"); }, "geometry", "'{\"length_m\":120}'", "must be an array"},
  };
  for (const Case& c : cases) {
    const std::string message = ErrorOf(c.get);
    EXPECT_NE(message.find(std::string(kWhere) + ": /" + c.field), std::string::npos) << message;
    EXPECT_NE(message.find(c.value), std::string::npos) << message;
    EXPECT_NE(message.find(c.rule), std::string::npos) << message;
  }
}

TEST(JsonObjectTest, NumberRejectsNonFinite) {
  nlohmann::json j;
  j["x"] = std::numeric_limits<double>::quiet_NaN();
  j["y"] = std::numeric_limits<double>::infinity();
  const JsonObject o(j, kWhere);
  EXPECT_NE(ErrorOf([&] { o.Number("x"); }).find("must be finite"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { o.Number("y"); }).find("must be finite"), std::string::npos);
}

TEST(JsonObjectTest, PositiveNumberRejectsZeroAndNegative) {
  const JsonObject o(Sample(), kWhere);
  const std::string zero = ErrorOf([&] { o.PositiveNumber("zero"); });
  EXPECT_NE(zero.find(std::string(kWhere) + ": /zero"), std::string::npos) << zero;
  EXPECT_NE(zero.find("'0'"), std::string::npos) << zero;
  EXPECT_NE(zero.find("must be > 0"), std::string::npos) << zero;
  const std::string negative = ErrorOf([&] { o.PositiveNumber("negative"); });
  EXPECT_NE(negative.find("'-2'"), std::string::npos) << negative;
  EXPECT_NE(negative.find("must be > 0"), std::string::npos) << negative;
}

TEST(JsonObjectTest, OptionalGettersDefaultWhenAbsent) {
  const JsonObject o(Sample(), kWhere);
  EXPECT_EQ(o.NumberOr("absent", 7.25), 7.25);
  EXPECT_FALSE(o.BoolOr("absent", false));
  EXPECT_TRUE(o.BoolOr("absent", true));
  EXPECT_EQ(o.StringOr("absent", "fallback"), "fallback");
  // Present values win over the defaults.
  EXPECT_EQ(o.NumberOr("wind_kt", 7.25), 35.5);
  EXPECT_TRUE(o.BoolOr("synthetic", false));
  EXPECT_EQ(o.StringOr("name", "fallback"), "frigate");
}

TEST(JsonObjectTest, OptionalGettersRejectAPresentValueOfTheWrongType) {
  const JsonObject o(Sample(), kWhere);
  EXPECT_NE(ErrorOf([&] { o.NumberOr("name", 1.0); }).find(": /name"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { o.BoolOr("wind_kt", true); }).find(": /wind_kt"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { o.StringOr("synthetic", "x"); }).find(": /synthetic"), std::string::npos);
  // null is present, not absent.
  EXPECT_NE(ErrorOf([&] { o.NumberOr("nothing", 1.0); }).find("must be a number"), std::string::npos);
}

TEST(JsonObjectTest, RejectUnknownKeysNamesTheTypo) {
  const nlohmann::json j = nlohmann::json::parse(R"({"configurations": [{}, {}, {"name": "a", "wind_kts": 40, "beta_deg": 0}]})");
  const JsonObject o = JsonObject(j, "db/ship.json").Element("configurations", 2);
  const std::string message = ErrorOf([&] { o.RejectUnknownKeys({"name", "wind_kt", "beta_deg"}); });
  EXPECT_NE(message.find("db/ship.json: /configurations/2/wind_kts"), std::string::npos) << message;
  EXPECT_NE(message.find("not a known field"), std::string::npos) << message;
  EXPECT_NE(message.find("wind_kt,"), std::string::npos) << message;  // lists what is known
  EXPECT_NO_THROW(o.RejectUnknownKeys({"name", "wind_kts", "beta_deg", "phi_deg"}));
}

}  // namespace
}  // namespace deckwake::io

namespace deckwake::io {
namespace {

TEST(ReadJsonFileDuplicates, RejectsAKeyGivenTwice) {
  testing::TemporaryDirectory dir;
  const std::string path = dir.Sub("twice.json");
  testing::WriteFile(path, R"({"a": {"wind_kt": 50, "wind_kt": 25}, "b": {"wind_kt": 1}})");
  try {
    ReadJsonFile(path);
    ADD_FAILURE() << "duplicate key accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wind_kt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos) << e.what();
  }
  // The same key in two different objects is fine.
  testing::WriteFile(path, R"({"a": {"wind_kt": 50}, "b": {"wind_kt": 1}})");
  EXPECT_NO_THROW(ReadJsonFile(path));
}

TEST(ReadJsonFileDuplicates, NamesTheDuplicateByItsJsonPointer) {
  // Through objects and arrays (issue 11: the message named no path).
  testing::TemporaryDirectory dir;
  const std::string path = dir.Sub("twice.json");
  testing::WriteFile(path, R"({"x": [1, {"y": 2}], "c": [{"name": "a"}, [3, 4], {"name": "b", "speed": 1, "speed": 2}]})");
  const std::string message = ErrorOf([&] { ReadJsonFile(path); });
  EXPECT_NE(message.find(path + ": /c/2/speed: is given twice"), std::string::npos) << message;
}

TEST(ReadOrderedJsonFile, KeepsTheFieldsInTheFilesOrderAndIsAsStrict) {
  testing::TemporaryDirectory dir;
  const std::string path = dir.Sub("ordered.json");
  testing::WriteFile(path, R"({"name": "a", "wind_kt": 50, "inner": {"z": 1, "b": [2, {"y": 3, "a": 4}]}})");
  EXPECT_EQ(ReadOrderedJsonFile(path).dump(), R"({"name":"a","wind_kt":50,"inner":{"z":1,"b":[2,{"y":3,"a":4}]}})");
  EXPECT_EQ(ReadJsonFile(path).dump(), R"({"inner":{"b":[2,{"a":4,"y":3}],"z":1},"name":"a","wind_kt":50})");
  testing::WriteFile(path, R"({"c": [{"name": "b", "speed": 1, "speed": 2}]})");
  EXPECT_NE(ErrorOf([&] { ReadOrderedJsonFile(path); }).find(path + ": /c/0/speed: is given twice"), std::string::npos);
  testing::WriteFile(path, "{\n  \"a\": 1,\n  \"b\": ],\n  \"c\": 2\n}\n");
  EXPECT_NE(ErrorOf([&] { ReadOrderedJsonFile(path); }).find(path + ":3:8"), std::string::npos);
}

TEST(JsonFileTest, ANumberBeyondADoubleIsNamedWithItsPlace) {
  testing::TemporaryDirectory dir;
  const std::string path = dir.Sub("big.json");
  testing::WriteFile(path, "{\n  \"wind_kt\": 1e400\n}\n");
  const std::string message = ErrorOf([&] { ReadJsonFile(path); });  // an InputError, not an internal error
  EXPECT_NE(message.find(path + ":2:14: value '1e400' is beyond the range of a double"), std::string::npos) << message;
}

TEST(JsonFileTest, ADirectoryOrAnEmptyFileIsNamedAsSuch) {
  testing::TemporaryDirectory dir;
  std::filesystem::create_directories(dir.Sub("folder.json"));
  EXPECT_NE(ErrorOf([&] { ReadJsonFile(dir.Sub("folder.json")); }).find("is a directory, not a JSON file"), std::string::npos);
  testing::WriteFile(dir.Sub("empty.json"), " \n");
  EXPECT_NE(ErrorOf([&] { ReadJsonFile(dir.Sub("empty.json")); }).find("is empty"), std::string::npos);
}

TEST(JsonObjectTest, AFileOfAnotherKindIsNamedByItsFormat) {
  const nlohmann::json j = nlohmann::json::parse(R"({"format": "deckwake-ship-motion", "sinusoids": []})");
  const JsonObject o(j, "roll.json");
  const std::string message = ErrorOf([&] { o.RequireFormat("deckwake-aircraft"); });
  EXPECT_NE(message.find("roll.json: /format: value 'deckwake-ship-motion' must be deckwake-aircraft"), std::string::npos) << message;
  const nlohmann::json none = nlohmann::json::parse(R"({"sinusoids": []})");
  EXPECT_NE(ErrorOf([&] { JsonObject(none, "x.json").RequireFormat("deckwake-aircraft"); }).find("/format: is missing"), std::string::npos);
}

}  // namespace
}  // namespace deckwake::io
