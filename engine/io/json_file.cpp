#include "engine/io/json_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/choice.h"
#include "engine/core/format.h"
#include "engine/core/input_error.h"

namespace deckwake::io {

namespace {

// Line:column of a byte offset of `text` (both from 1).
std::string LineColumn(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

// The strict reader behind ReadJsonFile and ReadOrderedJsonFile: Json is nlohmann::json (keys
// sorted) or nlohmann::ordered_json (keys in the file's order).
template <class Json>
Json ReadStrictJson(const std::string& path) {
  // The error_code form: a path the OS refuses (too long, a loop) is then the open's InputError below.
  std::error_code not_a_directory;
  if (std::filesystem::is_directory(path, not_a_directory)) throw InputError(path, "", "is a directory, not a JSON file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot be opened for reading (missing file?)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path, "", "is empty: a JSON object is expected");
  // Duplicate keys would silently keep the last value: reject them (strict reading), naming the
  // key's JSON pointer. A frame per open object or array: its name in its parent, the keys seen
  // (objects) or the index of the next element (arrays).
  struct Frame {
    std::string pointer;
    bool array = false;
    std::size_t index = 0;
    std::vector<std::string> keys;
  };
  std::vector<Frame> frames;
  std::string duplicate;
  auto child_pointer = [&]() -> std::string {
    if (frames.empty()) return "";
    const Frame& top = frames.back();
    return top.pointer + "/" + (top.array ? std::to_string(top.index) : JsonObject::EscapeKey(top.keys.empty() ? "" : top.keys.back()));
  };
  auto element_done = [&] {
    if (!frames.empty() && frames.back().array) ++frames.back().index;
  };
  const typename Json::parser_callback_t reject_duplicates = [&](int, typename Json::parse_event_t event, Json& parsed) {
    using Event = typename Json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start: {
        Frame f;
        f.pointer = child_pointer();
        f.array = event == Event::array_start;
        frames.push_back(std::move(f));
        break;
      }
      case Event::object_end:
      case Event::array_end:
        if (!frames.empty()) frames.pop_back();
        element_done();
        break;
      case Event::key: {
        Frame& top = frames.back();
        const std::string key = parsed.template get<std::string>();
        if (std::find(top.keys.begin(), top.keys.end(), key) != top.keys.end() && duplicate.empty())
          duplicate = top.pointer + "/" + JsonObject::EscapeKey(key);
        top.keys.push_back(key);
        break;
      }
      case Event::value:
        element_done();
        break;
    }
    return true;
  };
  try {
    Json parsed = Json::parse(text, reject_duplicates);
    if (!duplicate.empty()) throw InputError(path + ": " + duplicate, "", "is given twice in one object; each field may be given once");
    return parsed;
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    const auto colon = what.rfind(": ");
    throw InputError(path + ":" + LineColumn(text, e.byte > 0 ? e.byte - 1 : 0), "",
                     "is not valid JSON (" + (colon == std::string::npos ? what : what.substr(colon + 2)) + ")");
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond a double's range ("number overflow parsing '1e400'"): named with its place.
    std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    const std::string number = open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const std::size_t at = number.empty() ? std::string::npos : text.find(number);
    throw InputError(at == std::string::npos ? path : path + ":" + LineColumn(text, at), number,
                     "is beyond the range of a double: every number must be finite");
  }
}

}  // namespace

nlohmann::json ReadJsonFile(const std::string& path) { return ReadStrictJson<nlohmann::json>(path); }

nlohmann::ordered_json ReadOrderedJsonFile(const std::string& path) { return ReadStrictJson<nlohmann::ordered_json>(path); }

void JsonObject::RequireFormat(const char* name) const {
  if (!Has("format")) throw InputError(FieldWhere("format"), "", std::string("is missing: this is not a ") + name + " file");
  const nlohmann::json& f = value_.at("format");
  const std::string given = f.is_string() ? f.get<std::string>() : f.dump();
  if (given != name)
    throw InputError(FieldWhere("format"), given, std::string("must be ") + name + ": this file is of another kind (" + given +
                                                      "), given where a " + name + " file is read");
}

void JsonObject::RequireFormatVersion(int version) const {
  const double given = Number("format_version");
  if (given != version)
    throw InputError(FieldWhere("format_version"), FormatNumber(given), "unsupported; this deckwake reads version " + std::to_string(version));
}

JsonObject::JsonObject(const nlohmann::json& value, std::string file) : JsonObject(value, std::move(file), "") {}

JsonObject::JsonObject(const nlohmann::json& value, std::string file, std::string pointer)
    : value_(value), file_(std::move(file)), pointer_(std::move(pointer)) {
  if (!value_.is_object()) throw InputError(where(), value_.dump(), "must be a JSON object");
}

std::string JsonObject::EscapeKey(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

JsonObject JsonObject::Element(const std::string& key, std::size_t i) const {
  const nlohmann::json& list = Array(key);
  if (i >= list.size()) throw InputError(ElementWhere(key, i), "", "is missing");
  return JsonObject(list[i], file_, pointer_ + "/" + EscapeKey(key) + "/" + std::to_string(i));
}

const nlohmann::json& JsonObject::Get(const std::string& key) const {
  const auto it = value_.find(key);
  if (it == value_.end()) throw InputError(FieldWhere(key), "", "is required but missing");
  return *it;
}

const nlohmann::json& JsonObject::Raw(const std::string& key) const { return Get(key); }

double JsonObject::Number(const std::string& key) const {
  const auto& v = Get(key);
  if (!v.is_number()) throw InputError(FieldWhere(key), v.dump(), "must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(FieldWhere(key), v.dump(), "must be finite");
  return d;
}

double JsonObject::PositiveNumber(const std::string& key) const {
  const double d = Number(key);
  if (!(d > 0)) throw InputError(FieldWhere(key), Get(key).dump(), "must be > 0");
  return d;
}

std::string JsonObject::String(const std::string& key) const {
  const auto& v = Get(key);
  if (!v.is_string()) throw InputError(FieldWhere(key), v.dump(), "must be a string");
  return v.get<std::string>();
}

bool JsonObject::Bool(const std::string& key) const {
  const auto& v = Get(key);
  if (!v.is_boolean()) throw InputError(FieldWhere(key), v.dump(), "must be true or false");
  return v.get<bool>();
}

std::vector<double> JsonObject::NumberArray(const std::string& key) const {
  const auto& v = Get(key);
  if (!v.is_array()) throw InputError(FieldWhere(key), v.dump(), "must be an array of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number()) {
      throw InputError(ElementWhere(key, i), v[i].dump(), "must be a number");
    }
    const double d = v[i].get<double>();
    if (!std::isfinite(d)) throw InputError(ElementWhere(key, i), v[i].dump(), "must be finite");
    out.push_back(d);
  }
  return out;
}

JsonObject JsonObject::Object(const std::string& key) const { return JsonObject(Get(key), file_, pointer_ + "/" + EscapeKey(key)); }

const nlohmann::json& JsonObject::Array(const std::string& key) const {
  const auto& v = Get(key);
  if (!v.is_array()) throw InputError(FieldWhere(key), v.dump(), "must be an array");
  return v;
}

double JsonObject::NumberOr(const std::string& key, double fallback) const {
  return Has(key) ? Number(key) : fallback;
}
bool JsonObject::BoolOr(const std::string& key, bool fallback) const { return Has(key) ? Bool(key) : fallback; }
std::string JsonObject::StringOr(const std::string& key, const std::string& fallback) const {
  return Has(key) ? String(key) : fallback;
}

std::size_t JsonObject::Choice(const std::string& key, std::initializer_list<const char*> options) const {
  return ChoiceIndex(FieldWhere(key), String(key), options);
}

void JsonObject::RejectUnknownKeys(const std::vector<std::string>& allowed) const {
  for (const auto& [key, value] : value_.items()) {
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(FieldWhere(key), "", "is not a known field here (known: " + list + ")");
    }
  }
}

}  // namespace deckwake::io
