// The C11 proxy in LC1 as the risk engine assesses it (sas::risk::AssessedShip), on the small
// database of c11_motion_fixture.h: shared by the ensemble, advice and service tests.
#pragma once

#include "c11_motion_fixture.h"
#include "sas/risk/assessed_ship.h"

namespace sas::testing {

inline const risk::AssessedShip& c11_lc1_assessed_ship() {
  static const C11Motion& c = C11Motion::lc1();
  static const risk::AssessedShip ship(c.vessel, c.loading, c.config(), c.db);
  return ship;
}

}  // namespace sas::testing
