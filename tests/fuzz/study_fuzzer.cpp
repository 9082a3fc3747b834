// libFuzzer target (tests/fuzz/fuzz_support.h): a study file (`deckwake run`), beside the shipped aircraft and ship motions.
#include "tests/fuzz/fuzz_support.h"
#include "studies/study/study_spec.h"
using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = [] {
    fuzz::CopySourceFolder("studies/aircraft");
    fuzz::CopySourceFolder("studies/ship_motions");
    return fuzz::InWorkspace("studies/examples/fuzzed.json");
  }();
  fuzz::WriteBytes(path, data, size);
  fuzz::ExpectInputErrorsOnly("LoadStudySpec", [] { study::LoadStudySpec(path); });
  return 0;
}
