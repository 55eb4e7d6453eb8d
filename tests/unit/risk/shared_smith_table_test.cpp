// Issue 21's check of the member speed-up: with the Smith tables shared as series in the wave
// number (EnsembleSettings::share_smith_tables), every member of the C11 proxy's parametric
// head sea and of an oblique sea has the maximum roll it has with its own integrals, within
// 0.1 deg (the bound; the series equals the integrals to rounding, so the runs differ
// by rounding only).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "c11_assessed_ship.h"
#include "sas/core/units.h"
#include "sas/risk/roll_ensemble.h"

namespace sas::risk {
namespace {

// The members of one ensemble run with shared tables and with their own, compared.
struct Comparison {
  std::size_t shared_members = 0, own_members = 0;
  double largest_roll_deg = 0.0;        // over the members (own tables)
  double largest_difference_deg = 0.0;  // of a member's maximum roll
  bool same_outcomes = true;
};

Comparison compare_members(const AssessedCondition& condition, std::size_t members) {
  const AssessedShip& ship = testing::c11_lc1_assessed_ship();
  EnsembleSettings s;
  s.horizon = 600.0;
  s.time_step = 1.0;
  s.members = members;
  EnsembleSettings own = s;
  own.share_smith_tables = false;
  const RollRisk shared = run_ensemble(ship, condition, s);
  const RollRisk alone = run_ensemble(ship, condition, own);
  Comparison c{shared.members.size(), alone.members.size()};
  for (std::size_t m = 0; m < std::min(c.shared_members, c.own_members); ++m) {
    const double a = rad_to_deg(shared.members[m].max_roll);
    const double b = rad_to_deg(alone.members[m].max_roll);
    c.largest_roll_deg = std::max(c.largest_roll_deg, b);
    c.largest_difference_deg = std::max(c.largest_difference_deg, std::abs(a - b));
    c.same_outcomes = c.same_outcomes && shared.members[m].outcome == alone.members[m].outcome;
  }
  std::printf("%zu members, max roll up to %.2f deg: largest difference %.2e deg\n", members,
              c.largest_roll_deg, c.largest_difference_deg);
  return c;
}

TEST(SharedSmithTables, MembersOfTheParametricHeadSeaKeepTheirMaximumRoll) {
  MeasuredSea sea;
  sea.hs = 8.0;
  sea.tp = 13.0;
  sea.gamma = 7.0;
  sea.direction_from = 0.0;
  const Comparison c = compare_members({sea, {0.0, kn_to_m_s(5.6)}}, 20);
  ASSERT_EQ(c.shared_members, 20u);
  ASSERT_EQ(c.own_members, 20u);
  EXPECT_LT(c.largest_difference_deg, 0.1);
  EXPECT_TRUE(c.same_outcomes);
  EXPECT_GT(c.largest_roll_deg, 10.0) << "parametric roll developed in some members";
}

TEST(SharedSmithTables, MembersOfAnObliqueSeaKeepTheirMaximumRoll) {
  MeasuredSea sea;
  sea.hs = 7.0;
  sea.tp = 13.0;
  sea.direction_from = deg_to_rad(30.0);
  const Comparison c = compare_members({sea, {0.0, kn_to_m_s(8.0)}}, 6);
  ASSERT_EQ(c.shared_members, 6u);
  ASSERT_EQ(c.own_members, 6u);
  EXPECT_LT(c.largest_difference_deg, 0.1);
  EXPECT_TRUE(c.same_outcomes);
}

}  // namespace
}  // namespace sas::risk
