#pragma once
// The study context the run-journal and trials.csv fuzzers read against: fixtures/journal_study.json
// (the smoke study's sweep, 1 s trials) moved into the workspace, its database the small fixture
// (fuzz_support.h) and its aircraft a copy of the shipped Lynx. Small inputs, because a journal's
// header hashes every input at each read (the shipped tables' 13 MB made a read take 50 ms).
#include <string>

#include "engine/airwake/ship_database.h"
#include "engine/rotorcraft/aircraft.h"
#include "studies/study/run_directory.h"
#include "studies/study/study_runner.h"
#include "studies/study/study_spec.h"

namespace deckwake::fuzz {

struct StudyFixture {
  StudyFixture();
  study::StudySpec spec;
  airwake::ShipDatabase db;
  rotorcraft::Aircraft aircraft;
  study::StudyFlight flight;
  study::RunInfo info;
  std::string run;     ///< a run directory in the workspace
  std::string header;  ///< the first line of this study's journal, without its newline
  const study::StudyContext& context() const { return flight.context(); }
};

/// Made once, on first use.
const StudyFixture& TheStudyFixture();

}  // namespace deckwake::fuzz
