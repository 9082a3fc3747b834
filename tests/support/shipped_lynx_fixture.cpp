#include "tests/support/shipped_lynx_fixture.h"

#include <string>

#include "engine/airwake/database_io.h"
#include "engine/rotorcraft/aircraft_io.h"

namespace deckwake::testing {

airwake::ShipDatabase* ShippedLynxTest::db_ = nullptr;
rotorcraft::Aircraft* ShippedLynxTest::aircraft_ = nullptr;

void ShippedLynxTest::SetUpTestSuite() {
  const std::string root = DECKWAKE_SOURCE_DIR;
  db_ = new airwake::ShipDatabase(airwake::LoadShipDatabase(root + "/studies/ships/la_fayette_synthetic"));
  aircraft_ = new rotorcraft::Aircraft(rotorcraft::LoadAircraft(root + "/studies/aircraft/lynx.json"));
}

void ShippedLynxTest::TearDownTestSuite() {
  delete db_;
  delete aircraft_;
  db_ = nullptr;
  aircraft_ = nullptr;
}

}  // namespace deckwake::testing
