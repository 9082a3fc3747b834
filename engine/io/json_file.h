#pragma once
// Reading JSON input files strictly: parse errors give the line and column, and typed field access
// names the file and the field as a JSON pointer (RFC 6901: "ship.json: /configurations/2/wind_kt")
// of a missing or mistyped field, for every format alike.
#include <cstddef>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace deckwake::io {

/// Parses `path`. @throws InputError with file:line:column for malformed JSON or a missing file.
nlohmann::json ReadJsonFile(const std::string& path);
/// The same, keeping the fields in the file's order: for a file that is rewritten with additions
/// (a database's ship.json by `import --from`), so that what was there reads as it did.
nlohmann::ordered_json ReadOrderedJsonFile(const std::string& path);

/// A JSON object together with where it came from (a file, and the object's JSON pointer in it).
class JsonObject {
 public:
  /// The file's root object (`file` names it in messages).
  JsonObject(const nlohmann::json& value, std::string file);

  /// "db/ship.json: /geometry" (the file alone for the root).
  std::string where() const { return pointer_.empty() ? file_ : file_ + ": " + pointer_; }
  /// "db/ship.json: /geometry/length_m": the file, then the field's JSON pointer.
  std::string FieldWhere(const std::string& key) const { return file_ + ": " + pointer_ + "/" + EscapeKey(key); }
  /// "db/ship.json: /configurations/2": element i of the array field `key`.
  std::string ElementWhere(const std::string& key, std::size_t i) const { return FieldWhere(key) + "/" + std::to_string(i); }
  /// The object at element i of the array field `key`. @throws InputError if it is not an object.
  JsonObject Element(const std::string& key, std::size_t i) const;
  bool Has(const std::string& key) const { return value_.contains(key); }

  /// Required fields; @throws InputError if missing or of the wrong type.
  double Number(const std::string& key) const;
  /// Number that must be > 0.
  double PositiveNumber(const std::string& key) const;
  std::string String(const std::string& key) const;
  bool Bool(const std::string& key) const;
  std::vector<double> NumberArray(const std::string& key) const;
  JsonObject Object(const std::string& key) const;
  const nlohmann::json& Array(const std::string& key) const;
  const nlohmann::json& Raw(const std::string& key) const;

  /// Optional fields: the default when absent, InputError when present with the wrong type.
  double NumberOr(const std::string& key, double fallback) const;
  bool BoolOr(const std::string& key, bool fallback) const;
  std::string StringOr(const std::string& key, const std::string& fallback) const;

  /// A keyword field: the index of its string in `options` (engine/core/choice.h). @throws
  /// InputError if missing, not a string, or none of the options.
  std::size_t Choice(const std::string& key, std::initializer_list<const char*> options) const;
  /// The file's "format" field is `name` ("deckwake-trial", ...); checked first, so that a file of another kind (a ship motion
  /// given as an aircraft) is named as such, not reported by its first unknown field.
  void RequireFormat(const char* name) const;
  /// The file's "format_version" field is `version`, the one this deckwake reads. @throws InputError naming it.
  void RequireFormatVersion(int version) const;

  /// @throws InputError naming the first key not in `allowed` (catches typos such as "wind_kts").
  void RejectUnknownKeys(const std::vector<std::string>& allowed) const;

  /// A key in a JSON pointer: "~" as "~0", "/" as "~1".
  static std::string EscapeKey(const std::string& key);

 private:
  const nlohmann::json& Get(const std::string& key) const;
  JsonObject(const nlohmann::json& value, std::string file, std::string pointer);
  const nlohmann::json& value_;
  std::string file_, pointer_;
};

}  // namespace deckwake::io
