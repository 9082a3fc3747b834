// libFuzzer target (tests/fuzz/fuzz_support.h): a trial file (`deckwake fly`), beside the shipped
// aircraft and ship motions.
#include "studies/trial/trial_spec.h"
#include "tests/fuzz/fuzz_support.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = fuzz::BesideTheShippedInputs("studies/flights/fuzzed.json");
  fuzz::FuzzFile(path, data, size, "LoadTrialSpec", [] { trial::LoadTrialSpec(path); });
  return 0;
}
