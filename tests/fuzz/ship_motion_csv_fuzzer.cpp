// libFuzzer target (tests/fuzz/fuzz_support.h): a ship motion as a time history (.csv).
#include "engine/ship/ship_motion.h"
#include "tests/fuzz/fuzz_support.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = fuzz::InWorkspace("ship_motion.csv");
  fuzz::FuzzFile(path, data, size, "ShipMotion::Load", [] { ship::ShipMotion::Load(path); });
  return 0;
}
