// Issue 21's check of the member speed-up: with the Smith tables shared as series in the wave
// number (EnsembleSettings::share_smith_tables), every member of the C11 proxy's parametric
// head sea and of an oblique sea has the maximum roll it has with its own integrals, within
// 0.1 deg (the bound; the series equals the integrals to rounding, so the runs differ
// by rounding only).
#include <gtest/gtest.h>

#include <cstdio>

#include "c11_assessed_ship.h"
#include "sas/core/units.h"
#include "sas/risk/roll_ensemble.h"

namespace sas::risk {
namespace {

void expect_same_members(const AssessedCondition& condition, std::size_t members) {
  const AssessedShip& ship = testing::c11_lc1_assessed_ship();
  EnsembleSettings s;
  s.horizon = 600.0;
  s.time_step = 1.0;
  s.members = members;
  EnsembleSettings own = s;
  own.share_smith_tables = false;
  const RollRisk shared = run_ensemble(ship, condition, s);
  const RollRisk alone = run_ensemble(ship, condition, own);
  ASSERT_EQ(shared.members.size(), members);
  ASSERT_EQ(alone.members.size(), members);
  double largest = 0.0, largest_difference = 0.0;
  for (std::size_t m = 0; m < members; ++m) {
    const double a = rad_to_deg(shared.members[m].max_roll);
    const double b = rad_to_deg(alone.members[m].max_roll);
    EXPECT_NEAR(a, b, 0.1) << "member " << m;
    EXPECT_EQ(shared.members[m].outcome, alone.members[m].outcome) << "member " << m;
    largest = std::max(largest, b);
    largest_difference = std::max(largest_difference, std::abs(a - b));
  }
  std::printf("%zu members, max roll up to %.2f deg: largest difference %.2e deg\n", members,
              largest, largest_difference);
}

TEST(SharedSmithTables, MembersOfTheParametricHeadSeaKeepTheirMaximumRoll) {
  MeasuredSea sea;
  sea.hs = 8.0;
  sea.tp = 13.0;
  sea.gamma = 7.0;
  sea.direction_from = 0.0;
  expect_same_members({sea, {0.0, kn_to_m_s(5.6)}}, 20);
}

TEST(SharedSmithTables, MembersOfAnObliqueSeaKeepTheirMaximumRoll) {
  MeasuredSea sea;
  sea.hs = 7.0;
  sea.tp = 13.0;
  sea.direction_from = deg_to_rad(30.0);
  expect_same_members({sea, {0.0, kn_to_m_s(8.0)}}, 6);
}

}  // namespace
}  // namespace sas::risk
