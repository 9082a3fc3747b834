// libFuzzer target (tests/fuzz/fuzz_support.h): a database's ship.json, read with its tables as `db
// check` and every command reads it.
#include "engine/airwake/database_io.h"
#include "tests/fuzz/fuzz_support.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::FixtureFile file(fuzz::FixtureDatabase() + "/ship.json");
  file.Fuzz(data, size, "LoadShipDatabase", [] { airwake::LoadShipDatabase(fuzz::FixtureDatabase()); });
  return 0;
}
