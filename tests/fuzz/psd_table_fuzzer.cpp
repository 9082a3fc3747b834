// libFuzzer target (tests/fuzz/fuzz_support.h): a configuration's PSD table (psd_*.csv) inside an
// otherwise valid database.
#include "engine/airwake/database_io.h"
#include "tests/fuzz/fuzz_support.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::FixtureFile file(fuzz::FixtureDatabase() + "/psd_v50_b0.csv");
  file.Fuzz(data, size, "LoadShipDatabase", [] { airwake::LoadShipDatabase(fuzz::FixtureDatabase()); });
  return 0;
}
