// RollRiskV2 at the DDS edge (issues 21 and 24): the stage, completeness, advice status, the
// roll alert's rule and the forecast's start reach the message in its units (degrees, knots)
// and come back; the alternatives beyond the IDL's 64 are left off, the nearest kept.
#include <gtest/gtest.h>

#include <cmath>

#include "roll_advisor_fakes.h"
#include "sas/core/units.h"
#include "sas/roll_advisor/outputs_v2_conversions.h"

namespace {

using namespace sas::roll_advisor;

RollRisk partial_risk() {
  RollRisk risk;
  risk.stamp_ns = test::kTestEpoch;
  risk.evaluation_id = 9;  // V1's numbering: not in V2
  risk.assessment_id = 4;
  risk.revision = 2;
  risk.stage = RiskStage::kAlternativesPartial;
  risk.alternatives_planned = 10;
  risk.alternatives_evaluated = 3;
  risk.condition.heading_rad = sas::deg_to_rad(350.0);
  risk.condition.speed_m_s = sas::kn_to_m_s(8.0);
  risk.p95_max_roll_rad = sas::deg_to_rad(17.0);
  risk.exceedance = {{sas::deg_to_rad(15.0), 0.4}, {sas::deg_to_rad(25.0), 0.05}};
  risk.screening = Screening::kSusceptible;
  risk.advice = AdviceStatus::kPending;
  risk.alert_level = RiskAlertLevel::kWarning;
  risk.alert_rule = RiskAlertRule::kPredictedOverWarning;
  risk.from_measured_roll = true;
  risk.start_roll_rad = sas::deg_to_rad(-8.0);
  risk.start_roll_rate_rad_s = sas::deg_to_rad(2.5);
  for (int i = 0; i < 3; ++i) {
    risk.alternatives.push_back({sas::deg_to_rad(20.0 * i),
                                 sas::kn_to_m_s(4.0 + i),
                                 sas::deg_to_rad(5.0 + i),
                                 sas::deg_to_rad(6.0 + i),
                                 {0.1, 0.0}});
  }
  return risk;
}

TEST(RollRiskV2Conversions, StagesRuleAndStartReachTheMessageInItsUnits) {
  const sas::dds::RollRiskV2 out = to_dds_v2(partial_risk());
  EXPECT_EQ(out.evaluation_id(), 4U);
  EXPECT_EQ(out.revision(), 2U);
  EXPECT_EQ(out.stage(), sas::dds::STAGE_ALTERNATIVES_PARTIAL);
  EXPECT_EQ(out.alternatives_planned(), 10U);
  EXPECT_EQ(out.alternatives_evaluated(), 3U);
  EXPECT_NEAR(out.condition().heading_deg(), 350.0, 1e-9);
  EXPECT_NEAR(out.condition().speed_through_water_kn(), 8.0, 1e-9);
  EXPECT_NEAR(out.p95_max_roll_deg(), 17.0, 1e-9);
  EXPECT_EQ(out.advice_status(), sas::dds::ADVICE_PENDING);
  EXPECT_FALSE(out.recommendation_valid());
  EXPECT_EQ(out.roll_alert_level(), sas::dds::ROLL_ALERT_WARNING);
  EXPECT_EQ(out.roll_alert_rule(), sas::dds::RULE_PREDICTED_OVER_WARNING);
  EXPECT_EQ(out.forecast_start(), sas::dds::START_MEASURED_ROLL);
  EXPECT_NEAR(out.start_roll_deg(), -8.0, 1e-9);
  EXPECT_NEAR(out.start_roll_rate_deg_s(), 2.5, 1e-9);
  ASSERT_EQ(out.alternatives().size(), 3U);
  EXPECT_NEAR(out.alternatives()[1].heading_deg(), 20.0, 1e-9);
  EXPECT_NEAR(out.alternatives()[1].speed_kn(), 5.0, 1e-9);
  EXPECT_NEAR(out.alternatives()[1].p95_max_roll_deg(), 7.0, 1e-9);
  ASSERT_EQ(out.alternatives()[1].exceedance_probability().size(), 2U);

  const RollRisk back = risk_from_dds(out);
  EXPECT_EQ(back.assessment_id, 4U);
  EXPECT_EQ(back.stage, RiskStage::kAlternativesPartial);
  EXPECT_EQ(back.advice, AdviceStatus::kPending);
  EXPECT_EQ(back.alert_rule, RiskAlertRule::kPredictedOverWarning);
  EXPECT_EQ(back.alert_level, RiskAlertLevel::kWarning);
  EXPECT_TRUE(back.from_measured_roll);
  EXPECT_NEAR(back.start_roll_rad, sas::deg_to_rad(-8.0), 1e-12);
  ASSERT_EQ(back.alternatives.size(), 3U);
  EXPECT_NEAR(back.alternatives[2].speed_m_s, sas::kn_to_m_s(6.0), 1e-12);
}

TEST(RollRiskV2Conversions, TheSeedStartHasNoAngleAndEveryAdviceStatusSurvives) {
  RollRisk risk = partial_risk();
  risk.from_measured_roll = false;
  const sas::dds::RollRiskV2 seed = to_dds_v2(risk);
  EXPECT_EQ(seed.forecast_start(), sas::dds::START_CONFIGURED_SEED);
  EXPECT_TRUE(std::isnan(seed.start_roll_deg()));
  EXPECT_TRUE(std::isnan(seed.start_roll_rate_deg_s()));
  for (AdviceStatus status :
       {AdviceStatus::kNotNeeded, AdviceStatus::kAdvised, AdviceStatus::kNothingSafe,
        AdviceStatus::kNothingImproves, AdviceStatus::kPending}) {
    risk.advice = status;
    EXPECT_EQ(risk_from_dds(to_dds_v2(risk)).advice, status);
  }
  for (RiskAlertRule rule :
       {RiskAlertRule::kNone, RiskAlertRule::kScreeningOnly, RiskAlertRule::kPredictedOverWarning,
        RiskAlertRule::kPredictedOverAlarm, RiskAlertRule::kExceedanceOverAlarm}) {
    risk.alert_rule = rule;
    EXPECT_EQ(risk_from_dds(to_dds_v2(risk)).alert_rule, rule);
  }
}

TEST(RollRiskV2Conversions, AlternativesBeyondTheBoundAreLeftOffTheNearestKept) {
  RollRisk risk = partial_risk();
  risk.alternatives.clear();
  for (int i = 0; i < 70; ++i) risk.alternatives.push_back({sas::deg_to_rad(i), 1.0, 0.1, 0.1, {}});
  risk.alternatives_evaluated = 70;
  const sas::dds::RollRiskV2 out = to_dds_v2(risk);
  ASSERT_EQ(out.alternatives().size(), 64U);
  EXPECT_NEAR(out.alternatives().back().heading_deg(), 63.0, 1e-9);
  EXPECT_EQ(out.alternatives_evaluated(), 70U);
}

}  // namespace
