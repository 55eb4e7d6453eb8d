// The rig's judgement of the service's reports: each fault counts as reported only by evidence
// inside its window (rejections above the count before the fault, with the matching reason; a
// stale input; a matching system alert), with the detection time from the fault's start; and
// the latency tracker's percentiles and risk / alert attribution against hand-worked values.
#include <gtest/gtest.h>

#include <cmath>

#include "sas/hil_rig/fault_judge.h"
#include "sas/hil_rig/latency_tracker.h"

namespace sas::hil_rig {
namespace {

using roll_advisor::Alert;
using roll_advisor::AlertOrigin;
using roll_advisor::AlertPriority;
using roll_advisor::AlertState;
using roll_advisor::HealthReport;
using roll_advisor::InputHealth;
using roll_advisor::InputState;

// The latency tracker's times: a millisecond, and a start (2026-12-13T12:00Z) [ns].
constexpr roll_advisor::TimeNs ms = 1'000'000;
constexpr roll_advisor::TimeNs t0 = 1'797'163'200'000'000'000LL;

HealthReport health(unsigned long long nav_rejected, const std::string& last_rejection,
                    InputState nav_state = InputState::kOk,
                    InputState spectrum_state = InputState::kOk) {
  HealthReport report;
  report.service = "roll_advisor";
  InputHealth nav;
  nav.topic = "rt/nav/state";
  nav.state = nav_state;
  nav.rejected = nav_rejected;
  nav.last_rejection = last_rejection;
  InputHealth spectrum;
  spectrum.topic = "rt/env/wave_spectrum";
  spectrum.state = spectrum_state;
  spectrum.age_s = 4.5;
  report.inputs = {nav, spectrum};
  return report;
}

Alert system_alert(const std::string& text, AlertState state = AlertState::kActiveUnacknowledged) {
  Alert alert;
  alert.id = 9002;
  alert.instance = 1;
  alert.origin = AlertOrigin::kSystem;
  alert.state = state;
  alert.text = text;
  return alert;
}

TEST(FaultJudge, RejectionsCountOnlyAboveTheBaselineWithTheRightReason) {
  FaultJudge judge(
      {{FaultKind::kInvalidHeading, 2.0, 1.0}, {FaultKind::kOutOfOrderMessages, 5.0, 1.0}}, 1.0);
  // Two earlier rejections (before the first fault) are the baseline, not evidence.
  judge.on_health(health(2, "rt/nav/state: heading_deg must be in [0, 360], got 400"), 1.5);
  judge.on_health(health(2, "rt/nav/state: heading_deg must be in [0, 360], got 400"), 2.25);
  EXPECT_FALSE(judge.outcomes()[0].reported);
  judge.on_health(health(5, "rt/nav/state: heading_deg must be in [0, 360], got nan"), 2.5);
  EXPECT_TRUE(judge.outcomes()[0].reported);
  EXPECT_NEAR(judge.outcomes()[0].detected_after_s, 0.5, 1e-12);
  EXPECT_EQ(
      judge.outcomes()[0].health_evidence,
      "rt/nav/state rejected +3, last: rt/nav/state: heading_deg must be in [0, 360], got nan");
  // The out-of-order fault: the same count (5) before it; a heading rejection is not its reason.
  judge.on_health(health(5, "x"), 4.9);
  judge.on_health(health(6, "rt/nav/state: heading_deg must be in [0, 360], got nan"), 5.2);
  EXPECT_FALSE(judge.outcomes()[1].reported);
  judge.on_health(health(9, "rt/nav/state: out of order: stamp_utc_ns 1 is not newer"), 5.4);
  EXPECT_TRUE(judge.outcomes()[1].reported);
  EXPECT_NEAR(judge.outcomes()[1].detected_after_s, 0.4, 1e-12);
}

// Duplicates are counted by the service, not rejected (issue 25): the count's rise is the
// evidence, an "invalid input" alert is not.
TEST(FaultJudge, DuplicatesAreReportedByTheirCount) {
  FaultJudge judge({{FaultKind::kDuplicateMessages, 2.0, 1.0}}, 1.0);
  const auto with_duplicates = [](unsigned long long count) {
    HealthReport report = health(0, "");
    InputHealth repeats;
    repeats.topic = "rt/nav/state: duplicates";
    repeats.accepted = count;
    report.inputs.push_back(repeats);
    return report;
  };
  judge.on_health(with_duplicates(4), 1.5);  // the baseline
  judge.on_alert(system_alert("rt/nav/state: invalid input rejected"), 2.2);
  judge.on_health(with_duplicates(4), 2.25);
  EXPECT_FALSE(judge.outcomes()[0].reported);
  judge.on_health(with_duplicates(10), 2.5);
  EXPECT_TRUE(judge.outcomes()[0].reported);
  EXPECT_EQ(judge.outcomes()[0].health_evidence, "rt/nav/state: duplicates +6");
  EXPECT_NEAR(judge.outcomes()[0].detected_after_s, 0.5, 1e-12);
}

TEST(FaultJudge, EvidenceAfterTheGraceDoesNotCount) {
  FaultJudge judge({{FaultKind::kStaleRadar, 1.0, 2.0}}, 0.5);
  judge.on_health(health(0, "", InputState::kOk, InputState::kStale), 3.6);  // after 3 + 0.5
  judge.on_alert(system_alert("rt/env/wave_spectrum: input stale"), 3.7);
  EXPECT_FALSE(judge.outcomes()[0].reported);
  EXPECT_TRUE(std::isnan(judge.outcomes()[0].detected_after_s));
}

TEST(FaultJudge, StaleInputsAndSystemAlerts) {
  FaultJudge judge({{FaultKind::kStaleRadar, 1.0, 3.0}, {FaultKind::kPublisherRestart, 6.0, 1.5}},
                   1.0);
  // A system alert on another input does not count; the stale-spectrum alert does.
  judge.on_alert(system_alert("rt/nav/state: invalid input rejected"), 2.0);
  EXPECT_FALSE(judge.outcomes()[0].reported);
  judge.on_alert(system_alert("rt/env/wave_spectrum: input stale"), 3.5);
  EXPECT_TRUE(judge.outcomes()[0].reported);
  EXPECT_EQ(judge.outcomes()[0].alert_evidence, "alert 9002.1: rt/env/wave_spectrum: input stale");
  // Health said so earlier than the alert arrived: the detection time is the earlier one.
  judge.on_health(health(0, "", InputState::kOk, InputState::kStale), 3.0);
  EXPECT_NEAR(judge.outcomes()[0].detected_after_s, 2.0, 1e-12);
  EXPECT_EQ(judge.outcomes()[0].health_evidence, "rt/env/wave_spectrum stale (4.5 s old)");
  // A rectified alert is not a report of a new fault.
  judge.on_alert(system_alert("rt/nav/state: input stale", AlertState::kRectifiedUnacknowledged),
                 6.5);
  EXPECT_FALSE(judge.outcomes()[1].reported);
  judge.on_health(health(0, "", InputState::kStale), 7.2);
  EXPECT_TRUE(judge.outcomes()[1].reported);
  EXPECT_NEAR(judge.outcomes()[1].detected_after_s, 1.2, 1e-12);
}

TEST(LatencySummary, NearestRankPercentiles) {
  // 1..100 ms: p50 = 50, p99 = 99 by nearest rank (ceil(p n)-th value).
  std::vector<double> values;
  for (int i = 100; i >= 1; --i) values.push_back(i);
  const LatencySummary summary = summarize_ms(values);
  EXPECT_EQ(summary.count, 100);
  EXPECT_DOUBLE_EQ(summary.p50_ms, 50.0);
  EXPECT_DOUBLE_EQ(summary.p99_ms, 99.0);
  EXPECT_DOUBLE_EQ(summary.max_ms, 100.0);
  const LatencySummary three = summarize_ms({30.0, 10.0, 20.0});
  EXPECT_DOUBLE_EQ(three.p50_ms, 20.0);  // ceil(1.5) = 2nd
  EXPECT_DOUBLE_EQ(three.p99_ms, 30.0);
  EXPECT_EQ(summarize_ms({}).count, 0);
}

TEST(LatencyTracker, RisksFromTheirTriggerAndAlertsFromTheRiskThatRaisedThem) {
  LatencyTracker tracker;
  roll_advisor::RollRisk risk;
  // Spectrum at t0 triggers risk 1 (stamped t0 + 40 ms, arrives t0 + 42 ms).
  risk.spectrum_stamp_ns = t0;
  risk.nav_stamp_ns = t0 + 10 * ms;
  risk.stamp_ns = t0 + 40 * ms;
  tracker.on_risk(risk, t0 + 42 * ms);
  // Same spectrum, nav at t0 + 500 ms: a nav-triggered risk (arrives t0 + 530 ms).
  risk.nav_stamp_ns = t0 + 500 * ms;
  risk.stamp_ns = t0 + 525 * ms;
  tracker.on_risk(risk, t0 + 530 * ms);
  EXPECT_EQ(tracker.spectrum_triggered(), 1);
  EXPECT_EQ(tracker.nav_triggered(), 1);
  const LatencySummary risks = tracker.risk_latency();
  EXPECT_EQ(risks.count, 2);
  EXPECT_DOUBLE_EQ(risks.max_ms, 42.0);
  EXPECT_DOUBLE_EQ(risks.p50_ms, 30.0);

  // The roll alert rises after risk 1 (changed t0 + 41 ms, arrives t0 + 45 ms): 45 ms from the
  // spectrum. A repeat, an acknowledgement and a system alert are not rises; the escalation to
  // an alarm after risk 2 is (from risk 2's nav: 535 - 500 = 35 ms).
  Alert alert;
  alert.id = 3001;
  alert.instance = 1;
  alert.origin = AlertOrigin::kRoll;
  alert.priority = AlertPriority::kWarning;
  alert.state = AlertState::kActiveUnacknowledged;
  alert.revision = 1;
  alert.last_change_ns = t0 + 41 * ms;
  tracker.on_alert(alert, t0 + 45 * ms);
  tracker.on_alert(alert, t0 + 46 * ms);
  alert.revision = 2;
  alert.state = AlertState::kActiveAcknowledged;
  tracker.on_alert(alert, t0 + 100 * ms);
  Alert system = alert;
  system.id = 9001;
  system.origin = AlertOrigin::kSystem;
  tracker.on_alert(system, t0 + 101 * ms);
  alert.revision = 3;
  alert.priority = AlertPriority::kAlarm;
  alert.state = AlertState::kActiveUnacknowledged;
  alert.last_change_ns = t0 + 526 * ms;
  tracker.on_alert(alert, t0 + 535 * ms);
  EXPECT_EQ(tracker.roll_alert_raises(), 2);
  const LatencySummary alerts = tracker.input_to_alert_latency();
  ASSERT_EQ(alerts.count, 2);
  EXPECT_DOUBLE_EQ(alerts.p50_ms, 35.0);
  EXPECT_DOUBLE_EQ(alerts.max_ms, 45.0);
}

// Issue 21: the current condition's risk (alternatives_evaluated 0) gives the risk latency; the
// complete risk of the same evaluation (same input stamps, alternatives evaluated) gives the
// alternatives latency from the same trigger and is not a new trigger. A risk complete at once
// gives both.
TEST(LatencyTracker, TheCurrentRiskAndTheAlternativesHaveTheirOwnLatencies) {
  LatencyTracker tracker;
  roll_advisor::RollRisk risk;
  risk.spectrum_stamp_ns = t0;
  risk.nav_stamp_ns = t0 + 10 * ms;
  risk.stamp_ns = t0 + 800 * ms;
  risk.alternatives_evaluated = 0;
  tracker.on_risk(risk, t0 + 810 * ms);  // current: 810 ms after the spectrum
  risk.stamp_ns = t0 + 7000 * ms;
  risk.alternatives_evaluated = 18;
  tracker.on_risk(risk, t0 + 7005 * ms);  // its alternatives: 7005 ms
  // A nav-triggered evaluation whose risk is complete at once: 300 ms for both.
  risk.nav_stamp_ns = t0 + 9000 * ms;
  risk.stamp_ns = t0 + 9290 * ms;
  tracker.on_risk(risk, t0 + 9300 * ms);
  EXPECT_EQ(tracker.spectrum_triggered(), 1);
  EXPECT_EQ(tracker.nav_triggered(), 1);
  const LatencySummary current = tracker.risk_latency();
  ASSERT_EQ(current.count, 2);
  EXPECT_DOUBLE_EQ(current.max_ms, 810.0);
  EXPECT_DOUBLE_EQ(current.p50_ms, 300.0);
  const LatencySummary alternatives = tracker.alternatives_latency();
  ASSERT_EQ(alternatives.count, 2);
  EXPECT_DOUBLE_EQ(alternatives.max_ms, 7005.0);
  EXPECT_DOUBLE_EQ(alternatives.p50_ms, 300.0);
}

// The rig's warm-up ends at the service's first risk, its current condition's; the complete
// risk of that evaluation arrives during the drive and counts as alternatives latency only,
// not as a current risk published 7 s late.
TEST(LatencyTracker, TheWarmUpEvaluationsCompleteRiskIsNotACurrentRisk) {
  LatencyTracker tracker;
  roll_advisor::RollRisk risk;
  risk.spectrum_stamp_ns = t0;
  risk.nav_stamp_ns = t0 + 10 * ms;
  risk.alternatives_evaluated = 0;
  tracker.on_warmup_risk(risk);
  risk.alternatives_evaluated = 10;
  tracker.on_risk(risk, t0 + 7010 * ms);
  EXPECT_EQ(tracker.risk_latency().count, 0);
  const LatencySummary alternatives = tracker.alternatives_latency();
  ASSERT_EQ(alternatives.count, 1);
  EXPECT_DOUBLE_EQ(alternatives.max_ms, 7000.0);  // from the later of its inputs, the nav
  // The next spectrum is a new trigger as usual.
  risk.spectrum_stamp_ns = t0 + 60000 * ms;
  risk.alternatives_evaluated = 0;
  tracker.on_risk(risk, t0 + 60900 * ms);
  EXPECT_EQ(tracker.risk_latency().count, 1);
  EXPECT_DOUBLE_EQ(tracker.risk_latency().max_ms, 900.0);
  EXPECT_EQ(tracker.spectrum_triggered(), 1);
}

}  // namespace
}  // namespace sas::hil_rig
