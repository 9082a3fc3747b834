// Runs tests/bad_inputs/catalogue.tsv (issue 11): every case through the real binary in a scratch
// folder holding the catalogue's files, a copy of the shipped database, the Lynx and a ship motion.
// Each must exit with its code and a message holding its words, write no file and change none
// (every file of the scratch folder hashed before and after the case).
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/deckwake_process.h"
#include "tests/support/temporary_directory.h"

namespace deckwake {
namespace {

namespace fs = std::filesystem;
const std::string kRoot = DECKWAKE_SOURCE_DIR;

struct Case {
  std::string id, message, arguments;
  int exit_code = 0;
};

std::vector<Case> ReadCatalogue() {
  std::vector<Case> cases;
  std::istringstream in(testing::ReadFile(kRoot + "/tests/bad_inputs/catalogue.tsv"));
  bool header = true;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, '\t');) cells.push_back(cell);
    if (cells.size() != 4) {
      ADD_FAILURE() << "catalogue line with " << cells.size() << " cells: " << line;
      continue;
    }
    cases.push_back({cells[0], cells[2], cells[3], std::stoi(cells[1])});
  }
  return cases;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

// Every regular file under `dir` and a hash of its bytes.
std::map<std::string, std::size_t> Snapshot(const fs::path& dir) {
  std::map<std::string, std::size_t> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    files[e.path().string()] = e.is_regular_file() ? std::hash<std::string>{}(testing::ReadFile(e.path().string())) : 0;
  return files;
}

TEST(BadInputCatalogue, EveryCaseFailsWithItsMessageAndWritesNothing) {
  testing::TemporaryDirectory dir;
  fs::copy(kRoot + "/tests/bad_inputs/files", dir.path(), fs::copy_options::recursive);
  fs::copy(kRoot + "/studies/ships/la_fayette_synthetic", dir.Sub("db"), fs::copy_options::recursive);
  fs::copy_file(kRoot + "/studies/aircraft/lynx.json", dir.Sub("lynx.json"));
  fs::copy_file(kRoot + "/studies/ship_motions/roll_5deg_5s.json", dir.Sub("roll.json"));
  fs::create_directories(dir.Sub("folder.json"));
  const std::vector<Case> cases = ReadCatalogue();
  EXPECT_GE(cases.size(), 65u);  // the catalogue as written: a case lost to a malformed line fails here
  const std::map<std::string, std::size_t> before = Snapshot(dir.path());
  for (const Case& c : cases) {
    const std::string arguments = Replace(c.arguments, "{dir}", dir.path().string());
    const testing::ProcessResult r = testing::RunDeckwake(arguments);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.id << ": deckwake " << arguments << "\n" << r.output;
    const std::string message = Replace(c.message, "{dir}", dir.path().string());
    EXPECT_NE(r.output.find(message), std::string::npos) << c.id << ": expected \"" << message << "\"\n" << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << c.id << "\n" << r.output;
    EXPECT_EQ(Snapshot(dir.path()), before) << c.id << ": a file was written or changed";
  }
}

}  // namespace
}  // namespace deckwake
