// Issue 21: the service publishes an evaluation in stages (the current condition, the
// alternatives as they finish, the complete risk), each numbered within the evaluation and
// saying how complete it is; the partial stages are RollRiskV2's alone (RollRiskV1's numbering
// counts only the current and the complete risk) and never go to the alert logic. Each risk
// names the roll alert's level and the rule that raised it (the real alert logic's).
#ifdef SAS_HAVE_RISK
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "roll_advisor_fakes.h"
#include "sas/core/constants.h"
#include "sas/core/units.h"
#include "sas/roll_advisor/risk_alert_logic.h"
#include "sas/roll_advisor/roll_advisor.h"

namespace {

using namespace sas::roll_advisor;
using namespace std::chrono_literals;
using test::kTestEpoch;

RollAdvisorSettings settings() {
  RollAdvisorSettings s;
  s.risk.roll_thresholds_rad = {sas::deg_to_rad(15.0), sas::deg_to_rad(25.0)};
  s.risk.ensemble_size = 4;
  s.health_period_s = 60.0;
  return s;
}

struct Fixture {
  ManualClock clock{kTestEpoch};
  test::FakeEvaluator evaluator;
  test::RecordingSink sink;
  test::FakeAlertLogic alerts;
  RollAdvisor advisor{settings(), clock, evaluator, sink, sink, &alerts};
  Fixture() {
    evaluator.progressive = true;
    evaluator.partial_stages = 3;
    advisor.start();
  }
  void feed(double heading_deg, double hs_m) {
    ASSERT_TRUE(advisor.on_loading(test::loading_sample(clock.now())));
    ASSERT_TRUE(advisor.on_wave_spectrum(test::spectrum_sample(clock.now(), hs_m)));
    ASSERT_TRUE(advisor.on_nav(test::nav_sample(clock.now(), heading_deg, 12.0)));
  }
};

TEST(ProgressiveRisk, EachEvaluationIsPublishedInNumberedStages) {
  Fixture f;
  f.feed(30.0, 1.0);
  ASSERT_TRUE(f.advisor.wait_for_completed(1, 5s));
  f.clock.advance_s(1.0);
  ASSERT_TRUE(f.advisor.on_nav(test::nav_sample(f.clock.now(), 90.0, 12.0)));
  ASSERT_TRUE(f.advisor.wait_for_completed(2, 5s));
  f.advisor.stop();
  const std::vector<RollRisk> risks = f.sink.copy(f.sink.risks);
  ASSERT_EQ(risks.size(), 10U);  // 2 evaluations x (current, 3 partial, complete)
  std::uint64_t v1_id = 0;
  for (std::size_t e = 0; e < 2; ++e) {
    const RollRisk* stages = &risks[5 * e];
    for (std::uint32_t r = 0; r < 5; ++r) {
      SCOPED_TRACE(testing::Message() << "evaluation " << e << " stage " << r);
      EXPECT_EQ(stages[r].assessment_id, e + 1);
      EXPECT_EQ(stages[r].revision, r);
      EXPECT_EQ(stages[r].alternatives_planned, 4U);
    }
    EXPECT_EQ(stages[0].stage, RiskStage::kCurrentCondition);
    EXPECT_EQ(stages[0].alternatives_evaluated, 0U);
    for (unsigned k = 1; k <= 3; ++k) {
      EXPECT_EQ(stages[k].stage, RiskStage::kAlternativesPartial);
      EXPECT_EQ(stages[k].alternatives_evaluated, k);
      EXPECT_EQ(stages[k].evaluation_id, 0U);  // not numbered on rt/prr/risk
      EXPECT_EQ(stages[k].nav_stamp_ns, stages[0].nav_stamp_ns);
    }
    EXPECT_EQ(stages[4].stage, RiskStage::kComplete);
    EXPECT_EQ(stages[4].alternatives_evaluated, 4U);
    // RollRiskV1's numbers: the current and the complete risk only, one after the other.
    EXPECT_EQ(stages[0].evaluation_id, ++v1_id);
    EXPECT_EQ(stages[4].evaluation_id, ++v1_id);
  }
  // The alert logic saw each evaluation once as an assessment and once for its advice.
  EXPECT_EQ(f.alerts.assessments.load(), 2);
  EXPECT_EQ(f.alerts.advices.load(), 2);
}

// The fake evaluator's p95 is 0.15 rad per metre of Hs, its screening marginal: Hs 2 m gives
// 17.2 deg (over the 15 deg warning, under the 25 deg alarm), Hs 4 m 34.4 deg (over the
// alarm); Hs 0.5 m 4.3 deg, clear.
TEST(ProgressiveRisk, EveryStageNamesTheRollAlertAndItsRule) {
  ManualClock clock{kTestEpoch};
  test::FakeEvaluator evaluator;
  evaluator.progressive = true;
  evaluator.partial_stages = 1;
  test::RecordingSink sink;
  RiskAlertLogic logic;
  RollAdvisor advisor(settings(), clock, evaluator, sink, sink, &logic);
  advisor.start();
  ASSERT_TRUE(advisor.on_loading(test::loading_sample(clock.now())));
  ASSERT_TRUE(advisor.on_wave_spectrum(test::spectrum_sample(clock.now(), 2.0)));
  ASSERT_TRUE(advisor.on_nav(test::nav_sample(clock.now(), 0.0, 12.0)));
  ASSERT_TRUE(advisor.wait_for_completed(1, 5s));
  for (const RollRisk& risk : sink.copy(sink.risks)) {
    EXPECT_EQ(risk.alert_level, RiskAlertLevel::kWarning);
    EXPECT_EQ(risk.alert_rule, RiskAlertRule::kPredictedOverWarning);
  }
  clock.advance_s(1.0);
  ASSERT_TRUE(advisor.on_wave_spectrum(test::spectrum_sample(clock.now(), 4.0)));
  ASSERT_TRUE(advisor.wait_for_completed(2, 5s));
  const RollRisk alarm = sink.copy(sink.risks).back();
  EXPECT_EQ(alarm.alert_level, RiskAlertLevel::kAlarm);
  EXPECT_EQ(alarm.alert_rule, RiskAlertRule::kPredictedOverAlarm);
  advisor.stop();
}

// Issue 24: with valid attitude the risk says the forecast started from the measured roll,
// at the angle and rate the attitude monitor measured (a sinusoid of 8 deg amplitude and
// 22 s period, sampled at 10 Hz: at t = 60 s roll 8 sin(2 pi 60 / 22) = -7.79 deg, rate
// 8 (2 pi / 22) cos(...) = -0.52 deg/s; within 0.05 deg and 0.05 deg/s, the monitor's
// quadratic fit over the last second).
TEST(ProgressiveRisk, TheRiskNamesTheMeasuredRollItStartedFrom) {
  Fixture f;
  f.evaluator.progressive = false;
  const double omega = 2.0 * sas::kPi / 22.0;
  const auto roll_deg = [&](double t) { return 8.0 * std::sin(omega * t); };
  for (double t = 0.0; t <= 60.0 + 1e-9; t += 0.1) {
    f.clock.set(kTestEpoch + static_cast<TimeNs>(t * 1e9));
    ASSERT_TRUE(f.advisor.on_attitude(test::attitude_sample(f.clock.now(), roll_deg(t), 0.3)));
  }
  f.feed(0.0, 1.0);
  ASSERT_TRUE(f.advisor.wait_for_completed(1, 5s));
  f.advisor.stop();
  const RollRisk risk = f.sink.copy(f.sink.risks).back();
  ASSERT_TRUE(risk.from_measured_roll);
  EXPECT_NEAR(sas::rad_to_deg(risk.start_roll_rad), roll_deg(60.0), 0.05);
  EXPECT_NEAR(sas::rad_to_deg(risk.start_roll_rate_rad_s), 8.0 * omega * std::cos(omega * 60.0),
              0.05);
}

}  // namespace
#endif  // SAS_HAVE_RISK
