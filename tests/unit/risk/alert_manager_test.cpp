// The bridge alert state machine (MSC.302(87)): every transition, silence expiry, escalation
// timing, refused commands with their reasons, updates that do not duplicate, and roll alerts
// kept apart from system alerts. Times in ns from an arbitrary UTC origin.
#include "sas/risk/alert_manager.h"

#include <gtest/gtest.h>

#include "sas/core/check.h"
#include "sas/risk/alert_catalogue.h"

namespace sas::risk {
namespace {

constexpr std::int64_t kSecond = 1'000'000'000;
constexpr std::int64_t kT0 = 1'700'000'000 * kSecond;

AlertRaise warning(std::uint32_t id = 100, AlertCategory category = AlertCategory::kB) {
  return {{id, 1}, AlertGroup::kRoll, AlertPriority::kWarning, category, "roll risk"};
}

CommandOutcome send(AlertManager& m, AlertCommandKind kind, std::int64_t now,
                    AlertKey key = {100, 1},
                    CommandSource source = CommandSource::kBridgeTaskStation) {
  return m.command({key, kind, source}, now);
}

AlertState state(const AlertManager& m, AlertKey key = {100, 1}) { return m.find(key)->state; }

TEST(AlertManager, RaiseAcknowledgeRectifyGoesToNormal) {
  AlertManager m;
  m.raise(warning(), kT0);
  const Alert* a = m.find({100, 1});
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->state, AlertState::kActiveUnacknowledged);
  EXPECT_EQ(a->revision, 1u);
  EXPECT_EQ(a->last_change_ns, kT0);
  EXPECT_TRUE(send(m, AlertCommandKind::kAcknowledge, kT0 + kSecond).accepted);
  EXPECT_EQ(state(m), AlertState::kActiveAcknowledged);
  m.rectify({100, 1}, kT0 + 2 * kSecond);
  EXPECT_EQ(state(m), AlertState::kNormal);
  EXPECT_EQ(m.find({100, 1})->revision, 3u);
  EXPECT_EQ(m.find({100, 1})->last_change_ns, kT0 + 2 * kSecond);
}

// Issue 25 (8): the revision counter wraps as alert.idl says, 99 -> 1 (never 0 or 100).
TEST(AlertManager, TheRevisionWrapsFrom99To1) {
  AlertManager m;
  std::int64_t now = kT0;
  m.raise(warning(), now);  // revision 1, active unacknowledged
  // The condition goes and comes back: rectified unacknowledged, active again, one revision
  // each.
  for (int i = 0; i < 500 && m.find({100, 1})->revision < 99; ++i) {
    now += kSecond;
    if (state(m) == AlertState::kActiveUnacknowledged)
      m.rectify({100, 1}, now);
    else
      m.raise(warning(), now);
  }
  ASSERT_EQ(m.find({100, 1})->revision, 99u);
  const AlertState before = state(m);
  if (before == AlertState::kActiveUnacknowledged)
    m.rectify({100, 1}, now + kSecond);
  else
    m.raise(warning(), now + kSecond);
  EXPECT_NE(state(m), before);
  EXPECT_EQ(m.find({100, 1})->revision, 1u);
}

TEST(AlertManager, RectifiedUnacknowledgedNeedsAnAcknowledgementOrComesBack) {
  AlertManager m;
  m.raise(warning(), kT0);
  m.rectify({100, 1}, kT0 + kSecond);
  EXPECT_EQ(state(m), AlertState::kRectifiedUnacknowledged);
  m.raise(warning(), kT0 + 2 * kSecond);  // the condition returns
  EXPECT_EQ(state(m), AlertState::kActiveUnacknowledged);
  m.rectify({100, 1}, kT0 + 3 * kSecond);
  EXPECT_TRUE(send(m, AlertCommandKind::kAcknowledge, kT0 + 4 * kSecond).accepted);
  EXPECT_EQ(state(m), AlertState::kNormal);
  EXPECT_EQ(m.alerts().size(), 1u);
}

TEST(AlertManager, SilenceLastsThirtySecondsThenSoundsAgain) {
  AlertManager m;
  m.raise(warning(), kT0);
  EXPECT_TRUE(send(m, AlertCommandKind::kSilence, kT0 + kSecond).accepted);
  EXPECT_EQ(state(m), AlertState::kActiveSilenced);
  EXPECT_EQ(*m.find({100, 1})->silenced_until_ns, kT0 + 31 * kSecond);
  m.advance(kT0 + 30 * kSecond);
  EXPECT_EQ(state(m), AlertState::kActiveSilenced);
  m.advance(kT0 + 31 * kSecond);
  EXPECT_EQ(state(m), AlertState::kActiveUnacknowledged);
  // Silenced, then acknowledged.
  EXPECT_TRUE(send(m, AlertCommandKind::kSilence, kT0 + 32 * kSecond).accepted);
  EXPECT_TRUE(send(m, AlertCommandKind::kAcknowledge, kT0 + 33 * kSecond).accepted);
  EXPECT_EQ(state(m), AlertState::kActiveAcknowledged);
  EXPECT_FALSE(m.find({100, 1})->silenced_until_ns.has_value());
}

TEST(AlertManager, SilencedAlertRectifiedIsRectifiedUnacknowledged) {
  AlertManager m;
  m.raise(warning(), kT0);
  send(m, AlertCommandKind::kSilence, kT0);
  m.rectify({100, 1}, kT0 + kSecond);
  EXPECT_EQ(state(m), AlertState::kRectifiedUnacknowledged);
}

TEST(AlertManager, ResponsibilityTransferThenAcknowledgeOrRectify) {
  AlertManager m;
  m.raise(warning(), kT0);
  EXPECT_TRUE(send(m, AlertCommandKind::kTransferResponsibility, kT0 + kSecond).accepted);
  EXPECT_EQ(state(m), AlertState::kActiveResponsibilityTransferred);
  m.advance(kT0 + 3600 * kSecond);  // no escalation once someone has taken it over
  EXPECT_EQ(m.find({100, 1})->priority, AlertPriority::kWarning);
  EXPECT_TRUE(send(m, AlertCommandKind::kAcknowledge, kT0 + 3601 * kSecond).accepted);
  EXPECT_EQ(state(m), AlertState::kActiveAcknowledged);

  m.raise(warning(101), kT0);
  send(m, AlertCommandKind::kTransferResponsibility, kT0, {101, 1});
  m.rectify({101, 1}, kT0 + kSecond);
  EXPECT_EQ(state(m, {101, 1}), AlertState::kNormal);
}

TEST(AlertManager, UnacknowledgedWarningEscalatesToAlarmAfterTheSetTime) {
  AlertManagerSettings settings;
  settings.escalation_time_ns = 60 * kSecond;
  AlertManager m(settings);
  m.raise(warning(), kT0);
  send(m, AlertCommandKind::kSilence, kT0 + 10 * kSecond);  // silencing is not acknowledging
  m.advance(kT0 + 59 * kSecond);
  EXPECT_EQ(m.find({100, 1})->priority, AlertPriority::kWarning);
  m.advance(kT0 + 60 * kSecond);
  const Alert* a = m.find({100, 1});
  EXPECT_EQ(a->priority, AlertPriority::kAlarm);
  EXPECT_EQ(a->escalation_count, 1u);
  EXPECT_EQ(a->state, AlertState::kActiveUnacknowledged);
  // The condition is raised again as a warning: the escalation stands, no new revision.
  const std::uint32_t revision = a->revision;
  m.raise(warning(), kT0 + 61 * kSecond);
  EXPECT_EQ(m.find({100, 1})->priority, AlertPriority::kAlarm);
  EXPECT_EQ(m.find({100, 1})->revision, revision);
  // Still unacknowledged a period later: escalated again, priority unchanged.
  m.advance(kT0 + 119 * kSecond);
  EXPECT_EQ(m.find({100, 1})->escalation_count, 1u);
  m.advance(kT0 + 120 * kSecond);
  EXPECT_EQ(m.find({100, 1})->escalation_count, 2u);
  EXPECT_EQ(m.find({100, 1})->priority, AlertPriority::kAlarm);
  // Acknowledged: a later warning raise lowers the priority back, no escalation.
  send(m, AlertCommandKind::kAcknowledge, kT0 + 121 * kSecond);
  m.raise(warning(), kT0 + 122 * kSecond);
  EXPECT_EQ(m.find({100, 1})->priority, AlertPriority::kWarning);
  m.advance(kT0 + 1000 * kSecond);
  EXPECT_EQ(m.find({100, 1})->priority, AlertPriority::kWarning);
}

TEST(AlertManager, RaisingAgainUpdatesWithoutDuplicating) {
  AlertManager m;
  m.raise(warning(), kT0);
  send(m, AlertCommandKind::kAcknowledge, kT0);
  const std::uint32_t revision = m.find({100, 1})->revision;
  m.raise(warning(), kT0 + kSecond);  // unchanged: nothing to publish
  EXPECT_EQ(m.find({100, 1})->revision, revision);
  AlertRaise changed = warning();
  changed.text = "roll risk rising";
  m.raise(changed, kT0 + 2 * kSecond);
  EXPECT_EQ(m.alerts().size(), 1u);
  EXPECT_EQ(m.find({100, 1})->revision, revision + 1);
  EXPECT_EQ(m.find({100, 1})->text, "roll risk rising");
  EXPECT_EQ(state(m), AlertState::kActiveAcknowledged);  // same priority: stays acknowledged
  changed.priority = AlertPriority::kAlarm;
  m.raise(changed, kT0 + 3 * kSecond);  // worse news must be acknowledged again
  EXPECT_EQ(state(m), AlertState::kActiveUnacknowledged);
  EXPECT_EQ(m.find({100, 1})->priority, AlertPriority::kAlarm);
}

TEST(AlertManager, RefusesCommandsThatAreNotAllowedWithAReason) {
  AlertManager m;
  EXPECT_EQ(send(m, AlertCommandKind::kAcknowledge, kT0, {7, 2}).reason,
            "alert 7 instance 2: unknown alert");
  m.raise(warning(), kT0);
  send(m, AlertCommandKind::kAcknowledge, kT0);
  const CommandOutcome again = send(m, AlertCommandKind::kAcknowledge, kT0);
  EXPECT_FALSE(again.accepted);
  EXPECT_EQ(again.reason, "alert 100 instance 1: cannot acknowledge in state active-acknowledged");
  EXPECT_FALSE(send(m, AlertCommandKind::kSilence, kT0).accepted);
  EXPECT_FALSE(send(m, AlertCommandKind::kTransferResponsibility, kT0).accepted);
  m.rectify({100, 1}, kT0);
  EXPECT_EQ(send(m, AlertCommandKind::kAcknowledge, kT0).reason,
            "alert 100 instance 1: cannot acknowledge in state normal");
  // A refused command changes nothing.
  EXPECT_EQ(m.find({100, 1})->revision, 3u);
}

TEST(AlertManager, CategoryAIsAcknowledgedOnlyAtTheBridgeTaskStation) {
  AlertManager m;
  m.raise(parametric_roll_alert(AlertPriority::kAlarm, "parametric roll"), kT0);
  const AlertKey key{kParametricRollAlertId, 1};
  const CommandOutcome remote =
      send(m, AlertCommandKind::kAcknowledge, kT0, key, CommandSource::kCentralAlertManagement);
  EXPECT_FALSE(remote.accepted);
  EXPECT_EQ(remote.reason,
            "alert 3001 instance 1: category A: only the bridge task station may acknowledge or "
            "transfer it");
  EXPECT_FALSE(send(m, AlertCommandKind::kTransferResponsibility, kT0, key, CommandSource::kRemote)
                   .accepted);
  EXPECT_TRUE(send(m, AlertCommandKind::kSilence, kT0, key, CommandSource::kCentralAlertManagement)
                  .accepted);
  EXPECT_TRUE(send(m, AlertCommandKind::kAcknowledge, kT0, key).accepted);
  // Category B may be acknowledged at the central alert management HMI.
  m.raise(system_alert(SystemCondition::kStaleInput, 1, "navigation stale"), kT0);
  EXPECT_TRUE(send(m, AlertCommandKind::kAcknowledge, kT0,
                   {system_alert_id(SystemCondition::kStaleInput), 1},
                   CommandSource::kCentralAlertManagement)
                  .accepted);
}

TEST(AlertManager, CautionsAreShownNotAcknowledged) {
  AlertManager m;
  m.raise(system_alert(SystemCondition::kOverload, 1, "ensemble queue full"), kT0);
  const AlertKey key{system_alert_id(SystemCondition::kOverload), 1};
  EXPECT_EQ(m.find(key)->priority, AlertPriority::kCaution);
  EXPECT_FALSE(send(m, AlertCommandKind::kAcknowledge, kT0, key).accepted);
  EXPECT_FALSE(send(m, AlertCommandKind::kSilence, kT0, key).accepted);
  m.advance(kT0 + 3600 * kSecond);
  EXPECT_EQ(m.find(key)->priority, AlertPriority::kCaution);  // cautions do not escalate
  m.rectify(key, kT0 + 3601 * kSecond);
  EXPECT_EQ(m.find(key)->state, AlertState::kNormal);
}

TEST(AlertManager, RollAndSystemAlertsAreKeptApart) {
  AlertManager m;
  m.raise(parametric_roll_alert(AlertPriority::kWarning, "parametric roll"), kT0);
  m.raise(system_alert(SystemCondition::kStaleInput, 2, "wave radar stale"), kT0);
  m.raise(system_alert(SystemCondition::kMissedDeadline, 1, "risk late"), kT0);
  ASSERT_EQ(m.current(AlertGroup::kRoll).size(), 1u);
  EXPECT_EQ(m.current(AlertGroup::kRoll)[0].key.id, kParametricRollAlertId);
  EXPECT_EQ(m.current(AlertGroup::kSystem).size(), 2u);
  m.rectify({system_alert_id(SystemCondition::kMissedDeadline), 1}, kT0 + kSecond);
  send(m, AlertCommandKind::kAcknowledge, kT0 + kSecond,
       {system_alert_id(SystemCondition::kMissedDeadline), 1});
  EXPECT_EQ(m.current(AlertGroup::kSystem).size(), 1u);
  AlertRaise clash = system_alert(SystemCondition::kOverload, 1, "x");
  clash.key = {kParametricRollAlertId, 1};
  EXPECT_THROW(m.raise(clash, kT0), InputError);
}

TEST(AlertManager, ChangeCountMovesOnEveryChangeOnly) {
  AlertManager m;
  m.raise(warning(), kT0);
  const std::uint64_t before = m.change_count();
  m.advance(kT0 + kSecond);
  m.raise(warning(), kT0 + kSecond);
  m.rectify({55, 1}, kT0);  // unknown: nothing
  EXPECT_EQ(m.change_count(), before);
  send(m, AlertCommandKind::kAcknowledge, kT0 + kSecond);
  EXPECT_EQ(m.change_count(), before + 1);
}

TEST(AlertManager, RejectsNonPositiveDurations) {
  AlertManagerSettings s;
  s.silence_duration_ns = 0;
  EXPECT_THROW(AlertManager{s}, InputError);
}

}  // namespace
}  // namespace sas::risk
