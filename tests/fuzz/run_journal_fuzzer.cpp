// libFuzzer target (tests/fuzz/fuzz_support.h): a run's journal (RUN/journal), read record by record
// as `deckwake run --resume` and `deckwake merge` read it (study::RecoverJournalFile), for the study
// of study_fixture.h.
//
// The fuzzer's bytes are the records' rows, one a line. The target writes them as Journal::Append
// does, each behind its checksum, after the header of this study's journal: a journal's header and
// each record's checksum are gates no mutation gets through (a journal of another build or study is
// refused at its first line; a torn or corrupt record ends the recovery, as after a SIGKILL), and the
// row parser behind them is what a fuzzer can test. The gates themselves: the seeds' first line is a
// record whose checksum is kept as written (the line starts with "#!"), so that both paths run.
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_support.h"
#include "tests/fuzz/study_fixture.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::StudyFixture& fixture = fuzz::TheStudyFixture();
  static const std::string path = fixture.run + "/journal";
  std::string journal = fixture.header + "\n";
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    const bool torn = end == std::string::npos;  // a last line without its newline: as a kill leaves it
    if (torn) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    if (line.rfind("#!", 0) == 0)
      journal += line.substr(2) + (torn ? "" : "\n");  // as written: its own checksum, right or wrong
    else if (torn)
      journal += study::JournalRecord(line).substr(0, 17 + line.size());
    else
      journal += study::JournalRecord(line);
    begin = end + 1;
  }
  fuzz::WriteBytes(path, journal);
  fuzz::ExpectInputErrorsOnly("RecoverJournalFile", [&] {
    std::vector<bool> seen(fixture.context().cells.size() * fixture.spec.trials_per_cell, false);
    std::vector<study::TrialRow> rows;
    study::RecoverJournalFile(path, fixture.header, fixture.context(), seen, rows);
  });
  return 0;
}
