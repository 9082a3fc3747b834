// libFuzzer target (tests/fuzz/fuzz_support.h): a run's trials.csv, read as `deckwake merge` reads its
// shards' tables and `deckwake report` rebuilds a run, for the study of study_fixture.h.
#include "studies/study/study_outputs.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/fuzz/study_fixture.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::StudyFixture& fixture = fuzz::TheStudyFixture();
  static const std::string path = fuzz::InWorkspace("trials.csv");
  fuzz::FuzzFile(path, data, size, "ReadTrialsCsv", [&] { study::ReadTrialsCsv(path, fixture.context()); });
  return 0;
}
