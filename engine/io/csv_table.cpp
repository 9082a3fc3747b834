#include "engine/io/csv_table.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/input_error.h"

namespace deckwake::io {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(Trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

// The quantity part of a column name "quantity_unit" (e.g. "x" of "x_m"), for unit messages.
std::string Quantity(const std::string& column) {
  const auto underscore = column.find('_');
  return underscore == std::string::npos ? column : column.substr(0, underscore);
}

}  // namespace

std::string CsvTable::Where(std::size_t row) const { return path + ":" + std::to_string(lines[row]); }
std::string CsvTable::Where(std::size_t row, std::size_t column) const {
  return Where(row) + ":" + std::to_string(column + 1) + " (" + columns[column] + ")";
}

CsvTable ReadCsvTable(const std::string& path, const std::vector<std::string>& expected_columns) {
  // The error_code form: a path the OS refuses (too long, a loop) is then the open's InputError below.
  std::error_code not_a_directory;
  if (std::filesystem::is_directory(path, not_a_directory)) throw InputError(path, "", "is a directory, not a CSV file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot be opened for reading (missing file?)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  CsvTable table;
  table.path = path;
  std::size_t line_number = 0, pos = 0;
  bool have_header = false;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    if (!have_header) {
      table.columns = SplitCells(trimmed);
      have_header = true;
      if (!expected_columns.empty()) RequireColumns(table, expected_columns);
      continue;
    }
    // Fast path: parse numbers in place with from_chars (locale independent).
    const char* p = trimmed.data();
    const char* const last = trimmed.data() + trimmed.size();
    std::size_t column = 0;
    while (true) {
      while (p < last && (*p == ' ' || *p == '\t')) ++p;
      const char* cell_begin = p;
      double value = 0;
      auto [next, ec] = std::from_chars(p, last, value);
      const char* cell_end = next;
      while (cell_end < last && (*cell_end == ' ' || *cell_end == '\t')) ++cell_end;
      const bool ok = ec == std::errc() && next != cell_begin && (cell_end == last || *cell_end == ',');
      if (!ok || !std::isfinite(value)) {
        const char* stop = cell_begin;
        while (stop < last && *stop != ',') ++stop;
        std::string cell = Trim(std::string(cell_begin, stop));
        const std::string col = column < table.columns.size() ? " (" + table.columns[column] + ")" : "";
        // A number beyond a double's range (1e400) is a number, just not a finite one.
        const bool out_of_range = ec == std::errc::result_out_of_range;
        // A long bad cell is shown by its head only (a 5 MB cell must not fill the terminal).
        if (cell.size() > 60) cell = cell.substr(0, 60) + "... (" + std::to_string(cell.size()) + " characters)";
        throw InputError(path + ":" + std::to_string(line_number) + ":" + std::to_string(column + 1) + col, cell,
                         ok ? "must be a finite number (NaN and Inf are rejected)"
                            : out_of_range ? "is beyond the range of a double (too large or too small): every number must be a finite double"
                                           : "is not a number");
      }
      table.values.push_back(value);
      ++column;
      if (cell_end == last) break;
      p = cell_end + 1;
    }
    if (column != table.columns.size()) {
      throw InputError(path + ":" + std::to_string(line_number), std::to_string(column) + " cells",
                       "row must have " + std::to_string(table.columns.size()) + " cells like the header");
    }
    table.lines.push_back(line_number);
  }
  if (!have_header) throw InputError(path, "", "is empty: a header row and data rows are required");
  if (table.lines.empty()) throw InputError(path, "", "has a header but no data rows");
  return table;
}

void RequireColumns(const CsvTable& table, const std::vector<std::string>& expected) {
  std::string expected_list;
  for (const auto& e : expected) expected_list += (expected_list.empty() ? "" : ",") + e;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (i >= table.columns.size()) {
      throw InputError(table.path + ":header", "", "missing column '" + expected[i] + "'; expected " + expected_list);
    }
    const std::string& got = table.columns[i];
    if (got == expected[i]) continue;
    if (Quantity(got) == Quantity(expected[i]) && got.find('_') != std::string::npos) {
      throw InputError(table.path + ":header column " + std::to_string(i + 1), got,
                       "unknown unit '" + got.substr(got.find('_') + 1) + "'; this column must be '" + expected[i] +
                           "' (expected header " + expected_list + ")");
    }
    throw InputError(table.path + ":header column " + std::to_string(i + 1), got,
                     "must be '" + expected[i] + "' (expected header " + expected_list + ")");
  }
  if (table.columns.size() != expected.size()) {
    throw InputError(table.path + ":header", table.columns.back(), "extra column; expected " + expected_list);
  }
}

}  // namespace deckwake::io
