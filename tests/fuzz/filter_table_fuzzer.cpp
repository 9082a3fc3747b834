// libFuzzer target (tests/fuzz/fuzz_support.h): a fitted configuration's filter file (fits_*.json,
// `db fit`'s output).
#include "engine/airwake/database_io.h"
#include "tests/fuzz/fuzz_support.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::FixtureFile file(fuzz::FixtureFittedDatabase() + "/fits_v50_b0.json");
  file.Fuzz(data, size, "LoadShipDatabase", [] { airwake::LoadShipDatabase(fuzz::FixtureFittedDatabase()); });
  return 0;
}
