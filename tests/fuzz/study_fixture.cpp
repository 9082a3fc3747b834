#include "tests/fuzz/study_fixture.h"

#include <nlohmann/json.hpp>

#include "engine/airwake/database_io.h"
#include "engine/rotorcraft/aircraft_io.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/support/temporary_directory.h"

namespace deckwake::fuzz {

namespace {

std::string WorkspaceStudy() {
  nlohmann::json study = nlohmann::json::parse(testing::ReadFile(DECKWAKE_SOURCE_DIR "/tests/fuzz/fixtures/journal_study.json"));
  study["ship_database"] = FixtureDatabase();
  study["aircraft"] = CopySourceFolder("studies/aircraft") + "/lynx.json";
  const std::string path = InWorkspace("journal_study.json");
  WriteBytes(path, study.dump(2));
  return path;
}

}  // namespace

StudyFixture::StudyFixture()
    : spec(study::LoadStudySpec(WorkspaceStudy())),
      db(airwake::LoadShipDatabase(spec.base.ship_database)),
      aircraft(rotorcraft::LoadAircraft(spec.base.aircraft)),
      flight(spec, db, aircraft),
      run(FolderInWorkspace("run")) {
  { study::Journal fresh(run, flight.context(), info, /*resume=*/false); }  // writes the header alone
  header = testing::ReadFile(run + "/journal");
  header.pop_back();  // its newline
}

const StudyFixture& TheStudyFixture() {
  static const StudyFixture fixture;
  return fixture;
}

}  // namespace deckwake::fuzz
