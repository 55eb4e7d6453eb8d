// The roll advisor over DDS in one process, on shared memory only, in a domain of its own (a
// file lock over 100-199): a peer publishes navigation, wave spectrum and loading and receives
// risk, polar, alerts and health from the service (fake evaluator); bad input is named in
// health; a burst of 1000 nav messages in a second neither grows the memory nor stops the
// service. Every participant is deleted at the end of its test.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "roll_advisor_dds_peer.h"
#include "roll_advisor_fakes.h"
#include "sas/core/units.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas/roll_advisor/dds_node.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace dc = sas::dds_common;
using namespace sas::roll_advisor;
using namespace std::chrono_literals;

using test::eventually;
using test::find_input;
using test::kNavDeadlineS;
using test::Peer;

// The service with the fake evaluator, on the real clock, wired to DDS as main() does.
struct Service {
  explicit Service(std::uint32_t domain_id, std::vector<AlertStation> stations = {})
      : node(options(domain_id)),
        advisor(settings(std::move(stations)), clock, evaluator, node, node, &alert_logic) {
    node.attach(advisor);
    advisor.start();
  }
  ~Service() {
    node.detach();
    advisor.stop();
  }
  static DdsNodeOptions options(std::uint32_t domain_id) {
    DdsNodeOptions options;
    options.participant_name = "roll_advisor_under_test";
    options.domain_id = domain_id;
    options.transport = dc::Transport::kSharedMemory;
    options.nav_deadline_s = kNavDeadlineS;
    return options;
  }
  static RollAdvisorSettings settings(std::vector<AlertStation> stations) {
    RollAdvisorSettings settings;
    settings.alert_stations = std::move(stations);
    settings.service_name = "roll_advisor_under_test";
    settings.risk.roll_thresholds_rad = {sas::deg_to_rad(15.0), sas::deg_to_rad(25.0)};
    settings.risk.ensemble_size = 4;
    settings.health_period_s = 0.2;
    return settings;
  }
  SystemClock clock;
  test::FakeEvaluator evaluator;
  test::FakeAlertLogic alert_logic;
  DdsNode node;
  RollAdvisor advisor;
};

TimeNs now() { return SystemClock().now(); }

TEST(RollAdvisorDds, InputsGiveRiskPolarAlertAndHealthAndCommandsReachTheAlertLogic) {
  dc::DomainIdLock domain;
  Service service(domain.domain_id());
  service.evaluator.with_polar = true;
  Peer peer(domain.domain_id());
  ASSERT_TRUE(eventually([&] { return peer.matched(); }));

  peer.send_inputs(now(), 5.0, 45.0, 12.0);
  ASSERT_TRUE(eventually([&] {
    peer.poll();
    return !peer.risks.empty() && !peer.polars.empty() && !peer.alerts.empty();
  }));
  const sas::dds::RollRiskV1& risk = peer.risks.back();
  EXPECT_NEAR(risk.condition().heading_deg(), 45.0, 1e-9);
  EXPECT_NEAR(risk.condition().speed_through_water_kn(), 12.0, 1e-9);
  EXPECT_EQ(risk.condition().loading_name(), "LC1");
  EXPECT_EQ(risk.ensemble_size(), 4U);
  ASSERT_EQ(risk.exceedance().size(), 2U);
  EXPECT_NEAR(risk.exceedance()[0].threshold_deg(), 15.0, 1e-9);
  EXPECT_TRUE(risk.recommendation_valid());
  EXPECT_GT(risk.spectrum_stamp_utc_ns(), 0U);
  EXPECT_EQ(peer.polars.back().cells().size(), 4U);
  EXPECT_EQ(peer.alerts.back().id(), 3100U);
  EXPECT_EQ(peer.alerts.back().state(), sas::dds::ALERT_STATE_ACTIVE_UNACKNOWLEDGED);

  // The bridge acknowledges: the command reaches the alert logic, the new state comes back.
  sas::dds::AlertCommandV1 acknowledge;
  acknowledge.stamp_utc_ns(static_cast<unsigned long long>(now()));
  acknowledge.command(sas::dds::ALERT_COMMAND_ACKNOWLEDGE);
  acknowledge.id(3100);
  acknowledge.instance(1);
  acknowledge.source("bridge-ws1");
  peer.send(acknowledge);
  ASSERT_TRUE(eventually([&] {
    peer.poll();
    return peer.alerts.back().state() == sas::dds::ALERT_STATE_ACTIVE_ACKNOWLEDGED;
  }));

  // Health arrives periodically and says OK with all inputs fresh.
  ASSERT_TRUE(eventually([&] {
    peer.poll();
    return !peer.healths.empty() && peer.healths.back().state() == sas::dds::SERVICE_STATE_OK;
  })) << (peer.healths.empty() ? "no health" : peer.healths.back().state_reason());
  const sas::dds::ServiceHealthV1& health = peer.healths.back();
  EXPECT_EQ(health.service(), "roll_advisor_under_test");
  EXPECT_GE(health.evaluations_completed(), 1U);
  ASSERT_NE(find_input(health, "rt/bam/alert_commands"), nullptr);
  EXPECT_EQ(find_input(health, "rt/bam/alert_commands")->accepted(), 1U);
}

// Issue 25 item 1: with alert stations configured, a command counts only from a station's
// participant and with a source of its own; the refusals are named in health.
TEST(RollAdvisorDds, AlertCommandsAreBoundToTheParticipantThatSentThem) {
  dc::DomainIdLock domain;
  Service service(domain.domain_id(), {{"bridge_ws", {"bridge-ws1"}}});
  Peer neighbour(domain.domain_id());  // "test_peer"
  Peer bridge(domain.domain_id(), dc::Transport::kSharedMemory, "bridge_ws");
  ASSERT_TRUE(eventually([&] { return neighbour.matched() && bridge.matched(); }));
  bridge.send_inputs(now(), 5.0, 45.0, 12.0);
  ASSERT_TRUE(eventually([&] {
    bridge.poll();
    return !bridge.alerts.empty();
  }));
  ASSERT_EQ(bridge.alerts.back().state(), sas::dds::ALERT_STATE_ACTIVE_UNACKNOWLEDGED);
  const auto rejection_says = [&](const std::string& text) {
    return eventually([&] {
      bridge.poll();
      if (bridge.healths.empty()) return false;
      const auto* input = find_input(bridge.healths.back(), "rt/bam/alert_commands");
      return input != nullptr && input->last_rejection().find(text) != std::string::npos;
    });
  };
  // The neighbour claims the bridge's source; the bridge claims another station's.
  neighbour.send(test::acknowledge_sample(now(), 3100, 1, "bridge-ws1"));
  EXPECT_TRUE(rejection_says("participant \"test_peer\" refused: not an alert station"));
  bridge.send(test::acknowledge_sample(now(), 3100, 1, "bridge-ws2"));
  EXPECT_TRUE(rejection_says("may not claim source \"bridge-ws2\""));
  std::this_thread::sleep_for(300ms);
  bridge.poll();
  EXPECT_EQ(bridge.alerts.back().state(), sas::dds::ALERT_STATE_ACTIVE_UNACKNOWLEDGED);
  bridge.send(test::acknowledge_sample(now(), 3100, 1, "bridge-ws1"));
  EXPECT_TRUE(eventually([&] {
    bridge.poll();
    return bridge.alerts.back().state() == sas::dds::ALERT_STATE_ACTIVE_ACKNOWLEDGED;
  }));
}

// Issues 21 and 24: rt/prr/risk_v2 carries every stage of an evaluation (here the fake's
// current risk, then two of its three alternatives, held there), rt/prr/risk only the
// current and the complete risk; both name the same inputs.
TEST(RollAdvisorDds, TheStagesOfAnEvaluationArriveOnRiskV2) {
  dc::DomainIdLock domain;
  Service service(domain.domain_id());
  service.evaluator.progressive = true;
  service.evaluator.partial_stages = 2;
  service.evaluator.hold_alternatives = true;
  Peer peer(domain.domain_id());
  ASSERT_TRUE(eventually([&] { return peer.matched(); }));
  peer.send_inputs(now(), 5.0, 45.0, 12.0);
  ASSERT_TRUE(eventually([&] {
    peer.poll();
    return !peer.risks_v2.empty() && peer.risks_v2.back().alternatives_evaluated() == 2;
  }));
  const sas::dds::RollRiskV2 partial = peer.risks_v2.back();
  EXPECT_EQ(partial.stage(), sas::dds::STAGE_ALTERNATIVES_PARTIAL);
  EXPECT_EQ(partial.alternatives_planned(), 3U);
  EXPECT_EQ(partial.alternatives().size(), 2U);
  EXPECT_EQ(partial.advice_status(), sas::dds::ADVICE_PENDING);
  EXPECT_NEAR(partial.condition().heading_deg(), 45.0, 1e-9);
  ASSERT_FALSE(peer.risks.empty());
  EXPECT_EQ(peer.risks.back().alternatives_evaluated(), 0U);  // V1: the current risk so far

  service.evaluator.hold_alternatives = false;
  ASSERT_TRUE(eventually([&] {
    peer.poll();
    return peer.risks_v2.back().stage() == sas::dds::STAGE_COMPLETE && !peer.risks.empty() &&
           peer.risks.back().alternatives_evaluated() == 3;
  }));
  const sas::dds::RollRiskV2& complete = peer.risks_v2.back();
  EXPECT_EQ(complete.evaluation_id(), partial.evaluation_id());
  EXPECT_GT(complete.revision(), partial.revision());
  EXPECT_EQ(complete.nav_stamp_utc_ns(), peer.risks.back().nav_stamp_utc_ns());
  EXPECT_EQ(complete.forecast_start(), sas::dds::START_CONFIGURED_SEED);
}

TEST(RollAdvisorDds, InvalidInputIsRejectedAndNamedInHealth) {
  dc::DomainIdLock domain;
  Service service(domain.domain_id());
  Peer peer(domain.domain_id());
  ASSERT_TRUE(eventually([&] { return peer.matched(); }));
  peer.send(test::loading_sample(now()));
  peer.send(test::spectrum_sample(now(), 4.0));
  peer.stream_nav(10.0, 12.0);
  ASSERT_TRUE(eventually([&] {
    peer.poll();
    return !peer.risks.empty();
  }));

  peer.stream_nav(std::nan(""), 12.0);
  peer.send(test::spectrum_sample(now(), 0.0));
  ASSERT_TRUE(eventually([&] {
    peer.poll();
    if (peer.healths.empty()) return false;
    const auto* nav = find_input(peer.healths.back(), "rt/nav/state");
    const auto* spectrum = find_input(peer.healths.back(), "rt/env/wave_spectrum");
    return nav != nullptr && spectrum != nullptr && nav->rejected() >= 1 &&
           spectrum->rejected() >= 1;
  }));
  const sas::dds::ServiceHealthV1& health = peer.healths.back();
  EXPECT_EQ(find_input(health, "rt/nav/state")->last_rejection(),
            "rt/nav/state: heading_deg must be in [0, 360] deg, got nan");
  EXPECT_NE(find_input(health, "rt/env/wave_spectrum")->last_rejection().find("no energy"),
            std::string::npos);

  // The service goes on: a valid heading change gives a new risk.
  const std::size_t risks_before = peer.risks.size();
  peer.stream_nav(40.0, 12.0);
  ASSERT_TRUE(eventually([&] {
    peer.poll();
    return peer.risks.size() > risks_before;
  }));
  EXPECT_NEAR(peer.risks.back().condition().heading_deg(), 40.0, 1e-9);
}

TEST(RollAdvisorDds, BurstOfNavMessagesKeepsMemoryFlatAndServiceAlive) {
  dc::DomainIdLock domain;
  Service service(domain.domain_id());
  service.evaluator.delay_ms = 20;  // so heading swings in the burst cancel running work
  Peer peer(domain.domain_id());
  ASSERT_TRUE(eventually([&] { return peer.matched(); }));
  peer.send(test::loading_sample(now()));
  peer.send(test::spectrum_sample(now(), 4.0));
  // Warm-up: allocations that happen once (pools, first evaluations).
  for (int i = 0; i < 200; ++i) {
    peer.send(test::nav_sample(now(), (i % 2) * 10.0, 12.0));
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_TRUE(service.advisor.wait_for_completed(1, 60s));
  std::this_thread::sleep_for(300ms);
  const HealthReport before = service.advisor.health();

  // 1000 messages within about one second, the heading swinging by 10 deg each time.
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 1000; ++i) {
    peer.send(test::nav_sample(now(), (i % 2) * 10.0, 12.0));
    std::this_thread::sleep_until(start + std::chrono::microseconds(1000 * (i + 1)));
  }
  std::this_thread::sleep_for(300ms);
  const HealthReport after = service.advisor.health();
  const std::uint64_t accepted_before = before.inputs[0].accepted;
  const std::uint64_t accepted_after = after.inputs[0].accepted;
  std::printf(
      "burst: %llu of 1000 nav accepted, %llu evaluations cancelled, RSS %+.2f MB\n",
      static_cast<unsigned long long>(accepted_after - accepted_before),
      static_cast<unsigned long long>(after.evaluations_cancelled - before.evaluations_cancelled),
      (static_cast<double>(after.resident_memory_bytes) -
       static_cast<double>(before.resident_memory_bytes)) /
          1e6);
  EXPECT_GE(accepted_after - accepted_before, 500U) << "best effort may drop some, not most";
  EXPECT_GE(after.evaluations_cancelled, before.evaluations_cancelled + 1);
  // Memory: latest values only. Allow allocator noise, not growth with the message count.
  const double growth_mb = (static_cast<double>(after.resident_memory_bytes) -
                            static_cast<double>(before.resident_memory_bytes)) /
                           1e6;
  EXPECT_LT(growth_mb, 8.0) << "before " << before.resident_memory_bytes << " after "
                            << after.resident_memory_bytes;
  EXPECT_LE(after.queue_depth, 1U);

  // Still publishing: new health reports and a risk for a settled heading.
  peer.poll();
  const std::size_t healths_before = peer.healths.size();
  const std::size_t risks_before = peer.risks.size();
  service.evaluator.delay_ms = 0;
  peer.stream_nav(90.0, 12.0);
  ASSERT_TRUE(eventually([&] {
    peer.poll();
    return peer.healths.size() > healths_before + 1 && peer.risks.size() > risks_before &&
           std::abs(peer.risks.back().condition().heading_deg() - 90.0) < 1e-9;
  }));
}

}  // namespace
