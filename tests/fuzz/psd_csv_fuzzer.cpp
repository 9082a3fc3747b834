// libFuzzer target (tests/fuzz/fuzz_support.h): a PSD table (`deckwake fit psd`; `wake --psd-out`'s
// format).
#include "studies/fit/measured_records.h"
#include "tests/fuzz/fuzz_support.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = fuzz::InWorkspace("psd.csv");
  fuzz::FuzzFile(path, data, size, "ReadPsdCsv", [] { fit::ReadPsdCsv(path, 28.5); });
  return 0;
}
