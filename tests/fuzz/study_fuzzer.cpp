// libFuzzer target (tests/fuzz/fuzz_support.h): a study file (`deckwake run`), beside the shipped
// aircraft and ship motions.
#include "studies/study/study_spec.h"
#include "tests/fuzz/fuzz_support.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = fuzz::BesideTheShippedInputs("studies/examples/fuzzed.json");
  fuzz::FuzzFile(path, data, size, "LoadStudySpec", [] { study::LoadStudySpec(path); });
  return 0;
}
