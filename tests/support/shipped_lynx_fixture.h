#pragma once
// A test fixture holding the shipped synthetic frigate database and the Westland Lynx, loaded once
// per test suite (the trial tests fly through them).
#include <gtest/gtest.h>

#include "engine/airwake/ship_database.h"
#include "engine/rotorcraft/aircraft.h"

namespace deckwake::testing {

class ShippedLynxTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  static airwake::ShipDatabase* db_;
  static rotorcraft::Aircraft* aircraft_;
};

}  // namespace deckwake::testing
