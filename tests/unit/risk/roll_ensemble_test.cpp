// The ensemble's mechanics on the C11 proxy (LC1, the small test database): bad input named,
// bit-identical reruns, the same result from a worker pool in any order, and cancellation
// between members. Short runs (120 s at 1 s steps, 2-3 members): physics is in
// c11_parametric_risk_test.cpp.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <thread>

#include "c11_assessed_ship.h"
#include "sas/core/check.h"
#include "sas/risk/roll_ensemble.h"

namespace sas::risk {
namespace {

const AssessedShip& c11_ship() { return testing::c11_lc1_assessed_ship(); }

AssessedCondition oblique_sea() {
  MeasuredSea sea;
  sea.hs = 6.0;
  sea.tp = 13.0;
  sea.direction_from = deg_to_rad(30.0);
  return {sea, {0.0, kn_to_m_s(5.0)}};
}

EnsembleSettings quick(std::size_t members = 2) {
  EnsembleSettings s;
  s.horizon = 120.0;
  s.time_step = 1.0;
  s.ramp_duration = 30.0;
  s.members = members;
  return s;
}

std::string error_of(const AssessedCondition& condition, const EnsembleSettings& settings) {
  try {
    plan_ensemble(c11_ship(), condition, settings);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RollEnsemble, BadInputIsAnInputErrorNamingTheFieldAndValue) {
  AssessedCondition c = oblique_sea();
  c.track.heading = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of(c, quick()), "roll risk: track.heading must be finite, got nan");
  c = oblique_sea();
  c.track.speed = -1.0;
  EXPECT_EQ(error_of(c, quick()), "roll risk: track.speed must be >= 0 m/s, got -1");
  c = oblique_sea();
  c.track.speed = kn_to_m_s(20.0);
  EXPECT_NE(error_of(c, quick()).find("outside the database's speed range"), std::string::npos);
  c = oblique_sea();
  c.sea.hs = 0.0;
  EXPECT_EQ(error_of(c, quick()),
            "roll risk: sea.hs must be > 0 m (a sea with no energy is no sea state), got 0");
  c = oblique_sea();
  c.sea.tz = 9.0;
  EXPECT_EQ(error_of(c, quick()), "roll risk: the sea needs exactly one of sea.tp and sea.tz");
  EnsembleSettings s = quick();
  s.horizon = 0.0;
  EXPECT_EQ(error_of(oblique_sea(), s), "roll ensemble: horizon must be > 0 s, got 0");
  s = quick();
  s.horizon = -5.0;
  EXPECT_EQ(error_of(oblique_sea(), s), "roll ensemble: horizon must be > 0 s, got -5");
  s = quick();
  s.members = 0;
  EXPECT_EQ(error_of(oblique_sea(), s), "roll ensemble: members must be within 1..10000, got 0");
}

TEST(RollEnsemble, SeedsDependOnTheSeaNotOnTheTrack) {
  const AssessedCondition c = oblique_sea();
  MeasuredSea other = c.sea;
  other.hs += 0.01;
  EXPECT_EQ(sea_realisation_seed(c.sea, 1), sea_realisation_seed(c.sea, 1));
  EXPECT_NE(sea_realisation_seed(c.sea, 1), sea_realisation_seed(other, 1));
  EXPECT_NE(sea_realisation_seed(c.sea, 1), sea_realisation_seed(c.sea, 2));
}

TEST(RollEnsemble, SameInputsGiveBitIdenticalResultsSequentialOrOnAPool) {
  const RollRisk first = run_ensemble(c11_ship(), oblique_sea(), quick(3));
  const RollRisk second = run_ensemble(c11_ship(), oblique_sea(), quick(3));
  ASSERT_TRUE(first.complete);
  ASSERT_EQ(first.members.size(), 3u);
  EXPECT_GT(first.statistics.max_roll_p95, 0.0);
  // Different realisations differ.
  EXPECT_NE(first.members[0].max_roll, first.members[1].max_roll);

  // The same jobs on two threads, in reverse order.
  const std::vector<EnsembleJob> jobs = plan_ensemble(c11_ship(), oblique_sea(), quick(3));
  std::vector<MemberResult> pooled;
  std::mutex mutex;
  {
    std::vector<std::jthread> workers;
    for (std::size_t w = 0; w < 2; ++w) {
      workers.emplace_back([&, w] {
        for (std::size_t i = jobs.size(); i-- > 0;) {
          if (i % 2 != w) continue;
          std::optional<MemberResult> m = jobs[i].run();
          const std::lock_guard lock(mutex);
          pooled.push_back(std::move(*m));
        }
      });
    }
  }
  const RollRisk third = collect_ensemble(oblique_sea(), quick(3), std::move(pooled));
  for (const RollRisk* r : {&second, &third}) {
    ASSERT_EQ(r->members.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(r->members[i].member_index, i);
      EXPECT_EQ(std::memcmp(&r->members[i].max_roll, &first.members[i].max_roll, sizeof(double)),
                0);
      EXPECT_EQ(r->members[i].significant_roll, first.members[i].significant_roll);
    }
    EXPECT_EQ(r->statistics.max_roll_p95, first.statistics.max_roll_p95);
    EXPECT_EQ(r->statistics.expected_max_roll, first.statistics.expected_max_roll);
  }
}

TEST(RollEnsemble, CancellationAbandonsTheRemainingMembers) {
  std::stop_source stop;
  stop.request_stop();
  const RollRisk none = run_ensemble(c11_ship(), oblique_sea(), quick(50), stop.get_token());
  EXPECT_FALSE(none.complete);
  EXPECT_EQ(none.members_run, 0u);
  EXPECT_EQ(none.members_planned, 50u);

  // Stopped after the first member: the second job does not start.
  const std::vector<EnsembleJob> jobs = plan_ensemble(c11_ship(), oblique_sea(), quick(50));
  std::stop_source later;
  std::vector<MemberResult> done;
  for (const EnsembleJob& job : jobs) {
    std::optional<MemberResult> m = job.run(later.get_token());
    if (!m) break;
    done.push_back(*m);
    later.request_stop();  // newer input arrived
  }
  EXPECT_EQ(done.size(), 1u);
  const RollRisk partial = collect_ensemble(oblique_sea(), quick(50), done);
  EXPECT_FALSE(partial.complete);
  EXPECT_EQ(partial.statistics.members_used, 1u);
}

TEST(RollEnsemble, AStopDuringAMemberLeavesNoResult) {
  // Stopped before it starts: nothing.
  const std::vector<EnsembleJob> short_jobs = plan_ensemble(c11_ship(), oblique_sea(), quick(1));
  std::stop_source stopped;
  stopped.request_stop();
  EXPECT_FALSE(short_jobs[0].run(stopped.get_token()).has_value());
  // A member of 6 hours (seconds of work) stopped after 50 ms, i.e. inside its run (the
  // simulation checks before every step): no partial member counts.
  EnsembleSettings long_member = quick(1);
  long_member.horizon = 6.0 * 3600.0;
  const std::vector<EnsembleJob> jobs = plan_ensemble(c11_ship(), oblique_sea(), long_member);
  std::optional<MemberResult> result{MemberResult{}};
  std::stop_source stop;
  std::jthread worker([&] { result = jobs[0].run(stop.get_token()); });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  stop.request_stop();
  worker.join();
  EXPECT_FALSE(result.has_value());
}

TEST(RollEnsemble, ShortCrestedSeaRuns) {
  AssessedCondition c = oblique_sea();
  c.sea.spreading_sigma = deg_to_rad(20.0);
  const RollRisk r = run_ensemble(c11_ship(), c, quick(1));
  ASSERT_TRUE(r.complete);
  EXPECT_GT(r.statistics.max_roll_p95, 0.0);
  EXPECT_EQ(r.statistics.members_diverged, 0u);
}

}  // namespace
}  // namespace sas::risk
