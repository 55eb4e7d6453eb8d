// The roll-risk ensemble's time step: the service runs its members at 1 s (a member costs half
// of one at 0.5 s), so 1 s must give the converged ensemble. Reference: the same members at
// 0.25 s (RK4's error at 0.25 s is 1/256 of that at 1 s). Measured on three seas (20 members,
// 600 s; the narrow-band head sea at 5.6 kn, JONSWAP gamma 3.3 at 8 kn, short-crested 20 deg
// off the bow): p95 of the maximum roll 0.04-0.07 deg and its mean 0.05-0.07 deg below the
// reference, single members within 0.15 deg; the ensemble's own sampling spread (20 members)
// is degrees. Asserted here on ten members of the second sea: p95 and mean within 0.25 deg
// and every member within 0.5 deg.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "c11_assessed_ship.h"
#include "sas/risk/roll_ensemble.h"

namespace sas::risk {
namespace {

TEST(EnsembleTimeStep, OneSecondGivesTheConvergedEnsemble) {
  const AssessedShip& ship = testing::c11_lc1_assessed_ship();
  MeasuredSea sea;
  sea.hs = 8.0;
  sea.tp = 13.0;
  sea.gamma = 3.3;
  const AssessedCondition condition{sea, {0.0, kn_to_m_s(8.0)}};
  const auto run = [&](double dt) {
    EnsembleSettings s;
    s.horizon = 600.0;
    s.time_step = dt;
    s.members = 10;
    return run_ensemble(ship, condition, s);
  };
  const RollRisk reference = run(0.25), service = run(1.0);
  ASSERT_EQ(service.members.size(), reference.members.size());
  std::printf("p95 %.3f deg at 1 s, %.3f deg at 0.25 s\n",
              rad_to_deg(service.statistics.max_roll_p95),
              rad_to_deg(reference.statistics.max_roll_p95));
  EXPECT_NEAR(rad_to_deg(service.statistics.max_roll_p95),
              rad_to_deg(reference.statistics.max_roll_p95), 0.25);
  EXPECT_NEAR(rad_to_deg(service.statistics.expected_max_roll),
              rad_to_deg(reference.statistics.expected_max_roll), 0.25);
  for (std::size_t i = 0; i < service.members.size(); ++i) {
    EXPECT_NEAR(rad_to_deg(service.members[i].max_roll), rad_to_deg(reference.members[i].max_roll),
                0.5)
        << "member " << i;
  }
}

}  // namespace
}  // namespace sas::risk
