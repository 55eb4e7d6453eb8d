// The bridge display's state: alerts by id and instance with the newest revision winning (repeats
// and out-of-order revisions ignored, ALF's wrap at 99 understood), the active list's order, the
// selection and the commands it gives, and risk / polar / health kept only when newer.
#include <gtest/gtest.h>

#include "sas/bridge_display/bridge_state.h"

namespace sas::bridge_display {
namespace {

using roll_advisor::AlertCategory;
using roll_advisor::AlertOrigin;
using roll_advisor::AlertPriority;
using roll_advisor::AlertState;
using roll_advisor::ServiceState;

constexpr TimeNs kSecond = 1'000'000'000LL;
constexpr TimeNs kEpoch = 1'797'163'200'000'000'000LL;  // 2026-12-13 12:00:00 UTC

Alert alert(std::uint32_t id, std::uint32_t instance, std::uint32_t revision, AlertState state,
            AlertPriority priority = AlertPriority::kWarning, TimeNs changed = kEpoch) {
  Alert a;
  a.id = id;
  a.instance = instance;
  a.revision = revision;
  a.state = state;
  a.priority = priority;
  a.category = AlertCategory::kA;
  a.origin = AlertOrigin::kRoll;
  a.stamp_ns = changed;
  a.last_change_ns = changed;
  a.source = "SAS-PRR";
  a.text = "Parametric roll";
  return a;
}

TEST(BridgeRevision, NewerCountsAndTheAlfWrap) {
  EXPECT_TRUE(revision_is_newer(2, 1));
  EXPECT_FALSE(revision_is_newer(1, 2));
  EXPECT_FALSE(revision_is_newer(5, 5));
  EXPECT_TRUE(revision_is_newer(0, 99));  // 99 wraps to 0
  EXPECT_TRUE(revision_is_newer(1, 98));
  EXPECT_FALSE(revision_is_newer(99, 0));    // the revision before the wrap
  EXPECT_TRUE(revision_is_newer(150, 120));  // counts that do not wrap (the service's uint32)
}

TEST(BridgeState, AlertTableKeepsTheNewestRevisionPerIdAndInstance) {
  BridgeState state;
  EXPECT_EQ(state.apply(alert(3001, 1, 1, AlertState::kActiveUnacknowledged)), AlertUpdate::kNew);
  EXPECT_EQ(state.apply(alert(3001, 1, 1, AlertState::kActiveUnacknowledged)),
            AlertUpdate::kDuplicate);
  EXPECT_EQ(state.apply(alert(3001, 1, 3, AlertState::kActiveAcknowledged)), AlertUpdate::kChanged);
  // Revision 2 arrives late: ignored, the acknowledged state stays.
  EXPECT_EQ(state.apply(alert(3001, 1, 2, AlertState::kActiveSilenced)), AlertUpdate::kOutOfOrder);
  EXPECT_EQ(state.alerts().at({3001, 1}).state, AlertState::kActiveAcknowledged);
  EXPECT_EQ(state.alerts().at({3001, 1}).revision, 3U);
  // Another instance of the same id is another alert.
  EXPECT_EQ(state.apply(alert(3001, 2, 1, AlertState::kActiveUnacknowledged)), AlertUpdate::kNew);
  EXPECT_EQ(state.active_alerts().size(), 2U);
  // Cleared: no longer active, but remembered so an old revision cannot bring it back.
  EXPECT_EQ(state.apply(alert(3001, 1, 4, AlertState::kNormal)), AlertUpdate::kChanged);
  EXPECT_EQ(state.apply(alert(3001, 1, 3, AlertState::kActiveAcknowledged)),
            AlertUpdate::kOutOfOrder);
  ASSERT_EQ(state.active_alerts().size(), 1U);
  EXPECT_EQ(state.active_alerts()[0].instance, 2U);
  EXPECT_EQ(state.alerts().size(), 2U);
}

TEST(BridgeState, ActiveAlertsMostUrgentFirst) {
  BridgeState state;
  state.apply(alert(9001, 1, 1, AlertState::kActiveAcknowledged, AlertPriority::kWarning,
                    kEpoch + 5 * kSecond));
  state.apply(alert(9003, 0, 1, AlertState::kActiveUnacknowledged, AlertPriority::kCaution));
  state.apply(alert(9002, 1, 1, AlertState::kActiveUnacknowledged, AlertPriority::kWarning,
                    kEpoch + 1 * kSecond));
  state.apply(alert(3001, 1, 1, AlertState::kActiveAcknowledged, AlertPriority::kAlarm));
  state.apply(alert(9004, 1, 1, AlertState::kActiveUnacknowledged, AlertPriority::kWarning,
                    kEpoch + 9 * kSecond));
  const std::vector<Alert> active = state.active_alerts();
  ASSERT_EQ(active.size(), 5U);
  // Alarm; then the unacknowledged warnings, newest first; the acknowledged one; the caution.
  EXPECT_EQ(active[0].id, 3001U);
  EXPECT_EQ(active[1].id, 9004U);
  EXPECT_EQ(active[2].id, 9002U);
  EXPECT_EQ(active[3].id, 9001U);
  EXPECT_EQ(active[4].id, 9003U);
}

TEST(BridgeState, SelectionFollowsTheAlertAndGivesItsCommand) {
  BridgeState state;
  EXPECT_FALSE(state.selected());
  EXPECT_FALSE(state.command_for_selected(AlertCommandType::kAcknowledge, kEpoch, "bridge-1"));
  state.apply(alert(3001, 1, 1, AlertState::kActiveUnacknowledged, AlertPriority::kAlarm));
  state.apply(alert(9001, 1, 1, AlertState::kActiveUnacknowledged, AlertPriority::kWarning));
  ASSERT_TRUE(state.selected());
  EXPECT_EQ(state.selected()->id, 3001U);  // the most urgent by default
  state.move_selection(1);
  EXPECT_EQ(state.selected()->id, 9001U);
  state.move_selection(5);  // stops at the end
  EXPECT_EQ(state.selected()->id, 9001U);
  const auto command = state.command_for_selected(AlertCommandType::kSilence, kEpoch, "bridge-1");
  ASSERT_TRUE(command);
  EXPECT_EQ(command->type, AlertCommandType::kSilence);
  EXPECT_EQ(command->id, 9001U);
  EXPECT_EQ(command->instance, 1U);
  EXPECT_EQ(command->stamp_ns, kEpoch);
  EXPECT_EQ(command->source, "bridge-1");
  // The selected alert clears: the selection falls back to the most urgent one.
  state.apply(alert(9001, 1, 2, AlertState::kNormal));
  EXPECT_EQ(state.selected()->id, 3001U);
  state.move_selection(-3);
  EXPECT_EQ(state.selected()->id, 3001U);
}

TEST(BridgeState, RiskPolarAndHealthOnlyWhenNewer) {
  BridgeState state;
  RollRisk risk;
  risk.evaluation_id = 5;
  risk.stamp_ns = kEpoch;
  EXPECT_TRUE(state.apply(risk));
  RollRisk older = risk;
  older.evaluation_id = 4;
  older.stamp_ns = kEpoch - kSecond;
  EXPECT_FALSE(state.apply(older));
  EXPECT_EQ(state.risk()->evaluation_id, 5U);
  EXPECT_FALSE(state.apply(risk));  // a repeat
  // A restarted service counts from 1 again, later.
  RollRisk restarted;
  restarted.evaluation_id = 1;
  restarted.stamp_ns = kEpoch + 10 * kSecond;
  EXPECT_TRUE(state.apply(restarted));
  EXPECT_EQ(state.risk()->evaluation_id, 1U);

  PolarLookup polar;
  polar.stamp_ns = kEpoch;
  polar.hs_m = 4.0;
  EXPECT_TRUE(state.apply(polar));
  PolarLookup stale = polar;
  stale.stamp_ns = kEpoch - kSecond;
  stale.hs_m = 9.0;
  EXPECT_FALSE(state.apply(stale));
  EXPECT_DOUBLE_EQ(state.polar()->hs_m, 4.0);

  HealthReport health;
  health.service = "roll_advisor";
  health.stamp_ns = kEpoch;
  health.state = ServiceState::kOk;
  EXPECT_TRUE(state.apply(health));  // first report of the service
  health.stamp_ns += kSecond;
  EXPECT_FALSE(state.apply(health));  // same state: not a change
  health.stamp_ns += kSecond;
  health.state = ServiceState::kDegraded;
  health.state_reason = "rt/env/wave_spectrum stale (700 s old)";
  EXPECT_TRUE(state.apply(health));
  health.stamp_ns -= 5 * kSecond;
  health.state = ServiceState::kOk;
  EXPECT_FALSE(state.apply(health));  // older report
  EXPECT_EQ(state.health().at("roll_advisor").state, ServiceState::kDegraded);
}

}  // namespace
}  // namespace sas::bridge_display
