#include "tests/fuzz/fuzz_support.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "engine/airwake/database_io.h"
#include "studies/fit/database_fit.h"
#include "tests/support/temporary_directory.h"
#include "tests/support/test_database.h"

namespace deckwake::fuzz {

namespace fs = std::filesystem;

namespace {

void RemoveWorkspace() {
  std::error_code ignored;
  fs::remove_all(Workspace(), ignored);
}

}  // namespace

const std::string& Workspace() {
  static const std::string path = [] {
    const fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    const fs::path dir = base / ("deckwake-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir.string();
  }();
  static const bool registered = (std::atexit(RemoveWorkspace), true);
  (void)registered;
  return path;
}

std::string InWorkspace(const std::string& name) {
  const fs::path path = fs::path(Workspace()) / name;
  fs::create_directories(path.parent_path());
  return path.string();
}

std::string FolderInWorkspace(const std::string& name) {
  const fs::path path = fs::path(Workspace()) / name;
  fs::create_directories(path);
  return path.string();
}

void WriteBytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  WriteBytes(path, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

std::string CopySourceFolder(const std::string& relative) {
  const fs::path folder = FolderInWorkspace(relative);
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(DECKWAKE_SOURCE_DIR) / relative))
    if (e.is_regular_file()) fs::copy_file(e.path(), folder / e.path().filename(), fs::copy_options::overwrite_existing);
  return folder.string();
}

std::string BesideTheShippedInputs(const std::string& relative) {
  static const bool copied = (CopySourceFolder("studies/aircraft"), CopySourceFolder("studies/ship_motions"), true);
  (void)copied;
  return InWorkspace(relative);
}

FixtureFile::FixtureFile(std::string path) : path_(std::move(path)), original_(testing::ReadFile(path_)) {
  if (original_.empty()) {
    std::fprintf(stderr, "fuzz: fixture %s is missing or empty\n", path_.c_str());
    std::abort();
  }
}

const std::string& FixtureDatabase() {
  static const std::string dir = [] {
    // One configuration: every execution loads the whole database, and a table's reader is the same
    // for each (five configurations ran at a fifth of the rate).
    airwake::ShipDatabase db = testing::MakeTestDatabase();
    db.configurations.resize(1);
    const std::string out = InWorkspace("fixtures/test_database");
    airwake::WriteShipDatabase(db, out);
    return out;
  }();
  return dir;
}

const std::string& FixtureFittedDatabase() {
  static const std::string dir = [] {
    const airwake::ShipDatabase db = airwake::LoadShipDatabase(FixtureDatabase());
    // The test database's PSD is flat in frequency: every node fits, and nodes share filters.
    const std::vector<airwake::FittedConfiguration> fitted = fit::FitDatabase(db, {28.5, 1.0});
    const std::string out = InWorkspace("fixtures/fitted_database");
    airwake::WriteFittedDatabase(db, fitted, out);
    return out;
  }();
  return dir;
}

}  // namespace deckwake::fuzz
