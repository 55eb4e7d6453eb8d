// The service loop without DDS: a manual clock, the fake evaluator and recording sinks. New
// input triggers evaluations, small changes do not, newer input cancels running work, and every
// rejection shows in the health report with its field.
#include <gtest/gtest.h>

#include <chrono>

#include "roll_advisor_fakes.h"
#include "sas/core/units.h"
#include "sas/roll_advisor/conversions.h"
#include "sas/roll_advisor/roll_advisor.h"

namespace {

using namespace sas::roll_advisor;
using namespace std::chrono_literals;
using test::kTestEpoch;
using test::loading_sample;
using test::nav_sample;
using test::spectrum_sample;

RollAdvisorSettings test_settings() {
  RollAdvisorSettings settings;
  settings.risk.roll_thresholds_rad = {sas::deg_to_rad(15.0), sas::deg_to_rad(25.0)};
  settings.risk.ensemble_size = 4;
  settings.health_period_s = 60.0;  // tests publish health themselves
  return settings;
}

struct Fixture {
  ManualClock clock{kTestEpoch};
  test::FakeEvaluator evaluator;
  test::RecordingSink sink;
  test::FakeAlertLogic alerts;
  RollAdvisor advisor{test_settings(), clock, evaluator, sink, sink, &alerts};
  Fixture() { advisor.start(); }
  TimeNs now() const { return clock.now(); }
  void feed_all(double heading_deg = 0.0, double hs_m = 4.0) {
    ASSERT_TRUE(advisor.on_loading(loading_sample(now())));
    ASSERT_TRUE(advisor.on_wave_spectrum(spectrum_sample(now(), hs_m)));
    ASSERT_TRUE(advisor.on_nav(nav_sample(now(), heading_deg, 12.0)));
  }
};

const InputHealth& input(const HealthReport& health, const std::string& topic) {
  for (const InputHealth& one : health.inputs) {
    if (one.topic == topic) return one;
  }
  throw std::runtime_error("no input " + topic);
}

TEST(RollAdvisorLoop, EvaluatesWhenAllInputsArriveAndPublishesTheRisk) {
  Fixture f;
  f.feed_all(30.0, 5.0);
  ASSERT_TRUE(f.advisor.wait_for_completed(1, 5s));
  const std::vector<RollRisk> risks = f.sink.copy(f.sink.risks);
  ASSERT_GE(risks.size(), 1U);
  const RollRisk& risk = risks.back();
  EXPECT_EQ(risk.evaluation_id, risks.size());
  EXPECT_NEAR(risk.condition.heading_rad, sas::deg_to_rad(30.0), 1e-9);
  EXPECT_EQ(risk.condition.loading_name, "LC1");
  EXPECT_EQ(risk.nav_stamp_ns, kTestEpoch);
  EXPECT_EQ(risk.spectrum_stamp_ns, kTestEpoch);
  EXPECT_EQ(risk.ensemble_size, 4U);
  EXPECT_GT(risk.stamp_ns, 0);
  // p95 = 0.15 * 5 = 0.75 rad is over the 15 deg threshold: the fake alert logic raised it.
  ASSERT_TRUE(f.sink.wait_until([](auto& s) { return !s.alerts.empty(); }));
  EXPECT_EQ(f.sink.copy(f.sink.alerts).front().state, AlertState::kActiveUnacknowledged);

  f.advisor.publish_health_now();
  const HealthReport health = f.sink.copy(f.sink.healths).back();
  EXPECT_EQ(health.state, ServiceState::kOk) << health.state_reason;
  EXPECT_GE(health.evaluations_completed, 1U);
  EXPECT_GT(health.resident_memory_bytes, 0U);
  EXPECT_EQ(health.inputs.size(), 5U);  // nav, spectrum, loading, commands, attitude
}

// Issue 21: an evaluator that hands the current condition's risk on first gets it published at
// once (its own evaluation id, the inputs' stamps), and the complete risk follows; the alert
// logic assesses the current risk and then takes up only the advice, so one evaluation counts
// once in its hysteresis.
TEST(RollAdvisorLoop, TheCurrentRiskIsPublishedBeforeTheCompleteOne) {
  Fixture f;
  f.evaluator.progressive = true;
  f.feed_all(30.0, 5.0);
  ASSERT_TRUE(f.advisor.wait_for_completed(1, 5s));
  f.advisor.stop();  // nothing more: the counts below are final
  const std::vector<RollRisk> risks = f.sink.copy(f.sink.risks);
  ASSERT_GE(risks.size(), 2U);
  EXPECT_EQ(risks[0].alternatives_evaluated, 0U);
  EXPECT_FALSE(risks[0].recommendation.has_value());
  EXPECT_EQ(risks[1].alternatives_evaluated, 1U);
  EXPECT_TRUE(risks[1].recommendation.has_value());
  EXPECT_EQ(risks[0].evaluation_id + 1, risks[1].evaluation_id);
  EXPECT_EQ(risks[0].nav_stamp_ns, risks[1].nav_stamp_ns);
  EXPECT_EQ(risks[0].spectrum_stamp_ns, risks[1].spectrum_stamp_ns);
  int current_only = 0, complete = 0;
  for (const RollRisk& risk : risks) (risk.alternatives_evaluated == 0 ? current_only : complete)++;
  EXPECT_EQ(f.alerts.assessments.load(), current_only);
  EXPECT_EQ(f.alerts.advices.load(), complete);
}
TEST(RollAdvisorLoop, SmallChangesDoNotTriggerButSignificantOnesDo) {
  Fixture f;
  f.feed_all(100.0);
  ASSERT_TRUE(f.advisor.wait_for_completed(1, 5s));
  const int calls = f.evaluator.calls.load();
  // 3 deg and 0.5 kn: below the 5 deg / 1 kn triggers.
  f.clock.advance_s(0.1);
  ASSERT_TRUE(f.advisor.on_nav(nav_sample(f.now(), 103.0, 12.5)));
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(f.evaluator.calls.load(), calls);
  // 6 deg: a new evaluation.
  f.clock.advance_s(0.1);
  ASSERT_TRUE(f.advisor.on_nav(nav_sample(f.now(), 106.0, 12.0)));
  ASSERT_TRUE(f.advisor.wait_for_completed(2, 5s));
  // 1.5 kn: another.
  f.clock.advance_s(0.1);
  ASSERT_TRUE(f.advisor.on_nav(nav_sample(f.now(), 106.0, 13.5)));
  ASSERT_TRUE(f.advisor.wait_for_completed(3, 5s));
  // 4 deg from the heading of the last evaluation: still below the trigger.
  f.clock.advance_s(0.1);
  ASSERT_TRUE(f.advisor.on_nav(nav_sample(f.now(), 110.0, 13.5)));
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(f.evaluator.calls.load(), calls + 2);
  // Same loading again: nothing; a new GM: evaluation.
  f.clock.advance_s(0.1);
  ASSERT_TRUE(f.advisor.on_loading(loading_sample(f.now())));
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(f.evaluator.calls.load(), calls + 2);
  f.clock.advance_s(0.1);
  ASSERT_TRUE(f.advisor.on_loading(loading_sample(f.now(), 1.2)));
  ASSERT_TRUE(f.advisor.wait_for_completed(4, 5s));
  EXPECT_DOUBLE_EQ(f.sink.copy(f.sink.risks).back().condition.gm_m, 1.2);
}

TEST(RollAdvisorLoop, HeadingChangeAcrossNorthIsTheShortWayRound) {
  Fixture f;
  f.feed_all(358.0);
  ASSERT_TRUE(f.advisor.wait_for_completed(1, 5s));
  const int calls = f.evaluator.calls.load();
  f.clock.advance_s(0.1);
  ASSERT_TRUE(f.advisor.on_nav(nav_sample(f.now(), 2.0, 12.0)));  // 4 deg, not 356
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(f.evaluator.calls.load(), calls);
  f.clock.advance_s(0.1);
  ASSERT_TRUE(f.advisor.on_nav(nav_sample(f.now(), 4.0, 12.0)));  // 6 deg
  ASSERT_TRUE(f.advisor.wait_for_completed(2, 5s));
}

TEST(RollAdvisorLoop, SpectrumDuringANavOutageIsEvaluatedWhenNavReturns) {
  Fixture f;
  f.feed_all(200.0);
  ASSERT_TRUE(f.advisor.wait_for_completed(1, 5s));
  f.clock.advance_s(10.0);  // nav (limit 5 s) is stale now
  ASSERT_TRUE(f.advisor.on_wave_spectrum(spectrum_sample(f.now(), 6.0)));
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(f.advisor.health().evaluations_completed, 1U);
  // Nav returns on the same heading: the waiting spectrum is evaluated now.
  ASSERT_TRUE(f.advisor.on_nav(nav_sample(f.now(), 200.0, 12.0)));
  ASSERT_TRUE(f.advisor.wait_for_completed(2, 5s));
  EXPECT_NEAR(f.sink.copy(f.sink.risks).back().condition.hs_m, 6.0, 1e-12);
}

TEST(RollAdvisorLoop, NewerSpectrumCancelsARunningEvaluation) {
  Fixture f;
  f.evaluator.delay_ms = 2000;
  f.feed_all();
  // Wait until the slow evaluation runs, then send a newer spectrum.
  for (int i = 0; i < 5000 && f.evaluator.calls.load() < 1; ++i) std::this_thread::sleep_for(1ms);
  ASSERT_GE(f.evaluator.calls.load(), 1);
  f.evaluator.delay_ms = 0;
  f.clock.advance_s(1.0);
  ASSERT_TRUE(f.advisor.on_wave_spectrum(spectrum_sample(f.now(), 7.0)));
  ASSERT_TRUE(f.advisor.wait_for_completed(1, 5s));
  const HealthReport health = f.advisor.health();
  EXPECT_GE(health.evaluations_cancelled, 1U);
  // Only the newer spectrum's result was published.
  const std::vector<RollRisk> risks = f.sink.copy(f.sink.risks);
  ASSERT_EQ(risks.size(), 1U);
  EXPECT_EQ(risks[0].spectrum_stamp_ns, f.now());
  EXPECT_NEAR(risks[0].condition.hs_m, 7.0, 1e-12);
}

// Issue 21: once an evaluation's current risk is out, newer input cancels its alternatives at
// once, so the new current condition does not wait for them; this holds also for the
// evaluation right after a cancellation, whose current-condition phase alone is protected
// from the flood rule. (The fake holds every evaluation in its alternatives' phase: a risk
// with alternatives never comes, so only cancellation lets the next one start.)
TEST(RollAdvisorLoop, NewerInputCancelsTheAlternativesOfAnEvaluationWhoseCurrentRiskIsOut) {
  Fixture f;
  f.evaluator.progressive = true;
  f.evaluator.hold_alternatives = true;
  f.feed_all(30.0, 5.0);
  const auto current_risks = [&f](std::size_t n) {
    return f.sink.wait_until([n](auto& s) { return s.risks.size() >= n; });
  };
  ASSERT_TRUE(current_risks(1));
  // Three newer spectra in turn, each after the previous one's current risk: each cancels the
  // held alternatives (the second and third right after a cancellation) and gets its own
  // current risk.
  for (int i = 0; i < 3; ++i) {
    f.clock.advance_s(1.0);
    ASSERT_TRUE(f.advisor.on_wave_spectrum(spectrum_sample(f.now(), 6.0 + i)));
    ASSERT_TRUE(current_risks(static_cast<std::size_t>(i) + 2)) << "spectrum " << i;
    EXPECT_EQ(f.sink.copy(f.sink.risks).back().spectrum_stamp_ns, f.now());
  }
  f.advisor.stop();
  EXPECT_GE(f.advisor.health().evaluations_cancelled, 3U);
  for (const RollRisk& risk : f.sink.copy(f.sink.risks)) EXPECT_EQ(risk.alternatives_evaluated, 0U);
}

// Input that arrives while the evaluation after a cancellation is still on its current
// condition waits for that risk (the flood rule), and then cancels its alternatives at once.
TEST(RollAdvisorLoop, InputDuringAProtectedCurrentPhaseCancelsTheAlternativesAfterIt) {
  Fixture f;
  f.evaluator.progressive = true;
  f.evaluator.hold_alternatives = true;
  f.feed_all(30.0, 5.0);
  ASSERT_TRUE(f.sink.wait_until([](auto& s) { return s.risks.size() >= 1; }));
  f.evaluator.hold_current = true;  // the next evaluation stays on its current condition
  f.clock.advance_s(1.0);
  ASSERT_TRUE(f.advisor.on_wave_spectrum(spectrum_sample(f.now(), 6.0)));  // cancels the first
  for (int i = 0; i < 5000 && f.evaluator.calls.load() < 2; ++i) std::this_thread::sleep_for(1ms);
  ASSERT_EQ(f.evaluator.calls.load(), 2);
  f.clock.advance_s(1.0);
  ASSERT_TRUE(f.advisor.on_wave_spectrum(spectrum_sample(f.now(), 7.0)));  // waits: protected
  const TimeNs newest = f.now();
  f.evaluator.hold_current = false;
  ASSERT_TRUE(f.sink.wait_until([newest](auto& s) {
    return !s.risks.empty() && s.risks.back().spectrum_stamp_ns == newest;
  }));
  f.advisor.stop();
  EXPECT_EQ(f.evaluator.calls.load(), 3);
  EXPECT_GE(f.advisor.health().evaluations_cancelled, 2U);
}

// Issue 25 (1): an alert command stamped 1 ns after the epoch, or further ahead than the
// future-stamp limit, is refused as not an operator's action of now, named in health and never
// reaches the alert logic; one stamped now is taken.
TEST(RollAdvisorLoop, StaleOrFutureAlertCommandsAreRefused) {
  Fixture f;
  f.clock.advance_s(60.0);
  const auto command = [](TimeNs stamp) {
    sas::dds::AlertCommandV1 c;
    c.stamp_utc_ns(static_cast<unsigned long long>(stamp));
    c.command(sas::dds::ALERT_COMMAND_ACKNOWLEDGE);
    c.id(3001);
    c.instance(1);
    c.source("bridge-1");
    return c;
  };
  const auto commands = [&f] {
    f.advisor.publish_health_now();
    return input(f.sink.copy(f.sink.healths).back(), "rt/bam/alert_commands");
  };
  f.advisor.on_alert_command(command(1));
  EXPECT_EQ(commands().rejected, 1U);
  EXPECT_NE(commands().last_rejection.find("rt/bam/alert_commands: stale: stamp_utc_ns 1 is "),
            std::string::npos)
      << commands().last_rejection;
  f.advisor.on_alert_command(command(f.now() + 3'000'000'000LL));  // 3 s ahead, limit 2 s
  EXPECT_EQ(commands().rejected, 2U);
  EXPECT_NE(commands().last_rejection.find("s in the future, limit 2 s"), std::string::npos)
      << commands().last_rejection;
  EXPECT_EQ(f.alerts.commands.load(), 0);
  f.advisor.on_alert_command(command(f.now() - 1'000'000'000LL));  // 1 s old: an operator's
  EXPECT_EQ(commands().accepted, 1U);
  EXPECT_EQ(f.alerts.commands.load(), 1);
}

// Issue 25 (7): alert commands are limited per claimed source (10 within a second) and in all
// (40: the source is only a claim), refused beyond with the reason in health, and taken again
// in the next second. Each taken command reaches the alert logic, no refused one does.
TEST(RollAdvisorLoop, AlertCommandsAreRateLimitedPerSourceAndInAll) {
  Fixture f;
  const auto repeat_request = [&f](const std::string& source) {
    sas::dds::AlertCommandV1 c;
    c.stamp_utc_ns(static_cast<unsigned long long>(f.now()));
    c.command(sas::dds::ALERT_COMMAND_REQUEST_REPEAT);
    c.id(3001);
    c.instance(0);
    c.source(source);
    f.advisor.on_alert_command(c);
  };
  const auto commands = [&f] {
    f.advisor.publish_health_now();
    return input(f.sink.copy(f.sink.healths).back(), "rt/bam/alert_commands");
  };
  for (int i = 0; i < 12; ++i) repeat_request("bridge-1");
  EXPECT_EQ(commands().accepted, 10U);
  EXPECT_EQ(commands().rejected, 2U);
  EXPECT_EQ(commands().last_rejection,
            "rt/bam/alert_commands: rate limit: more than 10 alert commands within 1 s from "
            "\"bridge-1\"");
  // Other names get their own ten, up to 40 in all.
  for (int i = 0; i < 40; ++i) repeat_request("display-" + std::to_string(i % 4));
  EXPECT_EQ(commands().accepted, 40U);
  EXPECT_EQ(commands().last_rejection,
            "rt/bam/alert_commands: rate limit: more than 40 alert commands within 1 s");
  EXPECT_EQ(f.alerts.commands.load(), 40);
  f.clock.advance_s(1.0);
  repeat_request("bridge-1");
  EXPECT_EQ(commands().accepted, 41U);
  EXPECT_EQ(f.alerts.commands.load(), 41);
}

// Issue 25 (8): while the evaluator's ship is still the configuration's loading (a newer
// sample refused, or still building), the risk names that loading's stamp, not the sample's.
TEST(RollAdvisorLoop, TheRiskNamesTheLoadingItsShipWasBuiltFor) {
  ManualClock clock{kTestEpoch};
  test::FakeEvaluator evaluator;
  evaluator.initial_loading_assessed = true;
  test::RecordingSink sink;
  RollAdvisorSettings settings = test_settings();
  LoadingCondition initial = *from_dds(loading_sample(kTestEpoch)).value;
  initial.name = "LC1";
  settings.initial_loading = initial;
  RollAdvisor advisor{settings, clock, evaluator, sink, sink, nullptr};
  advisor.start();
  clock.advance_s(1.0);
  ASSERT_TRUE(advisor.on_loading(loading_sample(clock.now())));  // a sample the ship lacks
  ASSERT_TRUE(advisor.on_wave_spectrum(spectrum_sample(clock.now(), 4.0)));
  ASSERT_TRUE(advisor.on_nav(nav_sample(clock.now(), 10.0, 12.0)));
  ASSERT_TRUE(advisor.wait_for_completed(1, 5s));
  advisor.stop();
  const RollRisk risk = sink.copy(sink.risks).back();
  EXPECT_EQ(risk.loading_stamp_ns, kTestEpoch);  // assumed at the start, not the sample's
  EXPECT_EQ(risk.nav_stamp_ns, clock.now());
}

// Issue 25 item 8: a repeat of the latest sample (normal on a redundant network) is counted
// in an entry of its own and raises no "invalid input"; a sample with the latest stamp from
// another source is still refused.
TEST(RollAdvisorLoop, DuplicatesAreCountedNotRejected) {
  Fixture f;
  f.feed_all(50.0);
  ASSERT_TRUE(f.advisor.wait_for_completed(1, 5s));
  f.advisor.publish_health_now();  // starts a clean period
  f.clock.advance_s(0.5);
  const sas::dds::NavStateV1 nav = nav_sample(f.now(), 50.0, 12.0);
  EXPECT_TRUE(f.advisor.on_nav(nav));
  EXPECT_FALSE(f.advisor.on_nav(nav));
  EXPECT_FALSE(f.advisor.on_nav(nav));
  HealthReport health = f.advisor.health();
  EXPECT_EQ(input(health, "rt/nav/state").rejected, 0U);
  EXPECT_EQ(input(health, "rt/nav/state: duplicates").accepted, 2U);
  EXPECT_EQ(health.state, ServiceState::kOk) << health.state_reason;
  sas::dds::NavStateV1 other = nav;
  other.source("gyro-2");
  EXPECT_FALSE(f.advisor.on_nav(other));
  health = f.advisor.health();
  EXPECT_EQ(input(health, "rt/nav/state").rejected, 1U);
  EXPECT_NE(input(health, "rt/nav/state").last_rejection.find("out of order"), std::string::npos);
}

TEST(RollAdvisorLoop, RejectionsAreCountedAndNamedInHealth) {
  Fixture f;
  f.feed_all(50.0);
  ASSERT_TRUE(f.advisor.wait_for_completed(1, 5s));
  f.advisor.publish_health_now();  // starts a clean period
  f.clock.advance_s(0.5);
  EXPECT_FALSE(f.advisor.on_nav(nav_sample(f.now(), std::nan(""), 12.0)));
  HealthReport health = f.advisor.health();
  EXPECT_EQ(health.state, ServiceState::kDegraded);
  EXPECT_EQ(input(health, "rt/nav/state").last_rejection,
            "rt/nav/state: heading_deg must be in [0, 360] deg, got nan");
  EXPECT_NE(health.state_reason.find("heading_deg"), std::string::npos) << health.state_reason;

  EXPECT_FALSE(f.advisor.on_nav(nav_sample(f.now(), 10.0, -2.0)));
  EXPECT_NE(input(f.advisor.health(), "rt/nav/state").last_rejection.find("speed_through_water_kn"),
            std::string::npos);
  EXPECT_FALSE(f.advisor.on_wave_spectrum(spectrum_sample(f.now(), 0.0)));
  EXPECT_NE(input(f.advisor.health(), "rt/env/wave_spectrum").last_rejection.find("no energy"),
            std::string::npos);
  // Out of order (older than the accepted spectrum) and stale (beyond 600 s).
  EXPECT_FALSE(f.advisor.on_wave_spectrum(spectrum_sample(kTestEpoch - 1'000'000, 3.0)));
  EXPECT_NE(input(f.advisor.health(), "rt/env/wave_spectrum").last_rejection.find("out of order"),
            std::string::npos);
  f.clock.advance_s(1000.0);
  EXPECT_FALSE(f.advisor.on_wave_spectrum(
      spectrum_sample(f.now() - sas::roll_advisor::seconds_to_ns(700.0), 3.0)));
  health = f.advisor.health();
  const InputHealth& spectrum = input(health, "rt/env/wave_spectrum");
  EXPECT_NE(spectrum.last_rejection.find("stale"), std::string::npos) << spectrum.last_rejection;
  EXPECT_EQ(spectrum.rejected, 3U);
  EXPECT_EQ(input(health, "rt/nav/state").rejected, 2U);
  // 1000 s later nav and spectrum are stale too.
  EXPECT_EQ(input(health, "rt/nav/state").state, InputState::kStale);

  // The alert logic hears of it as system conditions at the next report.
  f.advisor.publish_health_now();
  std::lock_guard lock(f.alerts.mutex);
  bool stale_nav = false;
  for (const SystemCondition& condition : f.alerts.last_conditions) {
    if (condition.key == "rt/nav/state stale") stale_nav = condition.active;
  }
  EXPECT_TRUE(stale_nav);
}

// The system conditions are those of the three inputs the evaluation needs (and the service's
// own): one acknowledgement, reported twice a second apart, is no "input flooding" of
// rt/bam/alert_commands (the conditions loop once read the commands' and the motion sensor's
// entries against the three inputs' flood limits, past their end: the demo's single recorded
// command raised and cleared a flooding caution every second).
TEST(RollAdvisorLoop, OnlyTheThreeInputsHaveStaleMissingInvalidAndFloodingConditions) {
  Fixture f;
  f.feed_all();
  sas::dds::AlertCommandV1 c;
  c.stamp_utc_ns(static_cast<unsigned long long>(f.now()));
  c.command(sas::dds::ALERT_COMMAND_ACKNOWLEDGE);
  c.id(3001);
  c.instance(1);
  c.source("bridge-1");
  f.advisor.on_alert_command(c);
  for (int report = 0; report < 2; ++report) {
    f.clock.advance_s(1.0);
    f.advisor.publish_health_now();
    std::lock_guard lock(f.alerts.mutex);
    int per_input = 0;
    for (const SystemCondition& condition : f.alerts.last_conditions) {
      EXPECT_EQ(condition.key.find("rt/bam/alert_commands"), std::string::npos) << condition.key;
      EXPECT_EQ(condition.key.find("rt/nav/attitude"), std::string::npos) << condition.key;
      if (condition.instance >= 1) ++per_input;
      EXPECT_FALSE(condition.kind == SystemConditionKind::kFloodingInput && condition.active)
          << condition.key;
    }
    EXPECT_EQ(per_input, 12);  // stale, missing, invalid, flooding of nav, spectrum, loading
  }
}

TEST(RollAdvisorLoop, FailingEvaluatorIsReportedAndStopSaysStopping) {
  Fixture f;
  f.evaluator.fail = true;
  f.feed_all();
  for (int i = 0; i < 5000 && f.advisor.health().evaluations_failed < 1; ++i) {
    std::this_thread::sleep_for(1ms);
  }
  const HealthReport health = f.advisor.health();
  EXPECT_EQ(health.state, ServiceState::kFailed);
  EXPECT_NE(health.state_reason.find("fake evaluator failure"), std::string::npos);
  f.advisor.stop();
  EXPECT_EQ(f.sink.copy(f.sink.healths).back().state, ServiceState::kStopping);
}

// The configuration's initial loading: C11 LC2 at even keel.
RollAdvisorSettings settings_with_configured_lc2() {
  RollAdvisorSettings settings = test_settings();
  LoadingCondition initial;
  initial.name = "LC2";
  initial.gm_m = 0.987;
  initial.draught_fore_m = initial.draught_aft_m = 12.34;
  settings.initial_loading = initial;
  return settings;
}

TEST(RollAdvisorLoop, InitialLoadingFromTheConfigAllowsAnEvaluation) {
  ManualClock clock{kTestEpoch};
  test::FakeEvaluator evaluator;
  test::RecordingSink sink;
  const RollAdvisorSettings settings = settings_with_configured_lc2();
  RollAdvisor advisor(settings, clock, evaluator, sink, sink);
  advisor.start();
  ASSERT_TRUE(advisor.on_wave_spectrum(spectrum_sample(clock.now(), 4.0)));
  ASSERT_TRUE(advisor.on_nav(nav_sample(clock.now(), 0.0, 10.0)));
  ASSERT_TRUE(advisor.wait_for_completed(1, 5s));
  EXPECT_EQ(sink.copy(sink.risks).back().condition.loading_name, "LC2");
}

TEST(RollAdvisorLoop, StaleInputAgeInHealthToTheMillisecond) {
  // The bridge prints the health reason: "5.123 s old", not "5.123456789 s old".
  Fixture f;
  f.feed_all();
  ASSERT_TRUE(f.advisor.wait_for_completed(1, 5s));
  f.clock.advance_s(5.123456789);  // past the 5 s nav limit
  f.advisor.publish_health_now();
  const HealthReport health = f.sink.copy(f.sink.healths).back();
  EXPECT_NE(health.state_reason.find("rt/nav/state stale (5.123 s old)"), std::string::npos)
      << health.state_reason;
}

TEST(RollAdvisorLoop, ShipsLoadingStampedAtTheStartReplacesTheConfigs) {
  // A replay's first loading carries the first simulated time, which is also the time the
  // service took the configuration's loading at: the ship's one must win, not be rejected as
  // out of order (it was, as "rt/ship/loading: invalid input rejected" at every demo start).
  ManualClock clock{kTestEpoch};
  test::FakeEvaluator evaluator;
  test::RecordingSink sink;
  const RollAdvisorSettings settings = settings_with_configured_lc2();
  RollAdvisor advisor(settings, clock, evaluator, sink, sink);
  advisor.start();
  EXPECT_TRUE(advisor.on_loading(loading_sample(clock.now(), 1.5)));
  ASSERT_TRUE(advisor.on_wave_spectrum(spectrum_sample(clock.now(), 4.0)));
  ASSERT_TRUE(advisor.on_nav(nav_sample(clock.now(), 0.0, 10.0)));
  ASSERT_TRUE(advisor.wait_for_completed(1, 5s));
  const RollRisk risk = sink.copy(sink.risks).back();
  EXPECT_EQ(risk.condition.loading_name, "LC1");
  EXPECT_DOUBLE_EQ(risk.condition.gm_m, 1.5);
  advisor.publish_health_now();
  const HealthReport health = sink.copy(sink.healths).back();
  const InputHealth& loading = input(health, "rt/ship/loading");
  EXPECT_EQ(loading.rejected, 0U) << loading.last_rejection;
  EXPECT_EQ(loading.accepted, 1U);
  // Order still holds among the ship's own loadings.
  EXPECT_FALSE(advisor.on_loading(loading_sample(clock.now(), 1.6)));
}

}  // namespace
