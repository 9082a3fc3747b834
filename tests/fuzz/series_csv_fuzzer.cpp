// libFuzzer target (tests/fuzz/fuzz_support.h): a measured time history (`deckwake fit series`, the
// importers' records).
#include "studies/fit/measured_records.h"
#include "tests/fuzz/fuzz_support.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = fuzz::InWorkspace("series.csv");
  fuzz::FuzzFile(path, data, size, "ReadSeriesCsv", [] { fit::ReadSeriesCsv(path); });
  return 0;
}
