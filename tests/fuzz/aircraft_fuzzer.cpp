// libFuzzer target (tests/fuzz/fuzz_support.h): an aircraft file, beside the shipped ones (so that
// `mirror_of` finds its base).
#include "engine/rotorcraft/aircraft_io.h"
#include "tests/fuzz/fuzz_support.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = fuzz::CopySourceFolder("studies/aircraft") + "/fuzzed.json";
  fuzz::FuzzFile(path, data, size, "LoadAircraft", [] { rotorcraft::LoadAircraft(path); });
  return 0;
}
