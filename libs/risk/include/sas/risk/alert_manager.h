// Bridge alert management after IMO MSC.302(87) and IEC 62923: the alerts the service raises,
// their states and the bridge's commands, as pure logic (time is passed in; nothing is sent).
// The NMEA/DDS adapter maps an Alert one to one onto ALF/ALC, a command onto ACN and a refusal
// onto ARC.
//
// STATES and transitions (what raise / rectify / commands / advance do):
//   normal or new --raise--> active-unacknowledged (audible)
//   active-unacknowledged --silence--> active-silenced (30 s) --expiry--> active-unacknowledged
//   active-unacknowledged | active-silenced --acknowledge--> active-acknowledged
//   active-unacknowledged | active-silenced --transfer--> active-responsibility-transferred
//   active-responsibility-transferred --acknowledge--> active-acknowledged
//   active-unacknowledged | active-silenced --rectify--> rectified-unacknowledged
//   rectified-unacknowledged --acknowledge--> normal;  --raise--> active-unacknowledged
//   active-acknowledged | active-responsibility-transferred --rectify--> normal
// Raising an active alert again updates it (text, priority) and never duplicates it; a raise
// with a higher priority than the alert has makes it active-unacknowledged again (the bridge
// must see the worse news). Cautions are shown, not acknowledged or silenced: they go from
// active-unacknowledged straight to normal when rectified.
// ESCALATION: a warning left unacknowledged (silenced or not: silencing is not acknowledging)
// for `escalation_time` becomes an alarm (escalation counter + 1, active-unacknowledged); an
// alarm left unacknowledged for a further `escalation_time` is escalated again (counter + 1,
// for the adapter to pass on, e.g. to the backup navigator), its priority unchanged. Raising
// the same condition at warning priority does not undo an escalation until acknowledged.
// REFUSALS (ARC): unknown id or instance, a command the state does not allow, cautions, and a
// category A alert acknowledged or transferred from anywhere but the bridge task station
// (MSC.302: category A alerts need the decision support at the task station; for parametric
// roll, the polar and the advice).
// Every change increments the alert's revision counter (kept across occurrences of the same
// id and instance; 1..99, then 1 again) and sets its time of last change. Times are UTC [ns],
// non-decreasing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sas::risk {

enum class AlertPriority { kEmergencyAlarm, kAlarm, kWarning, kCaution };  ///< most urgent first
enum class AlertCategory { kA, kB, kC };
enum class AlertState {
  kActiveUnacknowledged,
  kActiveSilenced,
  kActiveAcknowledged,
  kActiveResponsibilityTransferred,
  kRectifiedUnacknowledged,
  kNormal,
};
/// Roll alerts (the advice's subject) and system alerts (the service's own health: stale or
/// invalid input, missed deadline, overload) are kept apart so a display can show them apart.
enum class AlertGroup { kRoll, kSystem };
enum class CommandSource { kBridgeTaskStation, kCentralAlertManagement, kRemote };

const char* alert_priority_name(AlertPriority priority);
const char* alert_state_name(AlertState state);

/// true when a is more urgent than b.
constexpr bool more_urgent(AlertPriority a, AlertPriority b) {
  return static_cast<int>(a) < static_cast<int>(b);
}

struct AlertKey {
  std::uint32_t id = 0;
  std::uint32_t instance = 0;
  friend bool operator==(const AlertKey&, const AlertKey&) = default;
};

/// What the condition's owner reports when the condition holds.
struct AlertRaise {
  AlertKey key;
  AlertGroup group = AlertGroup::kRoll;
  AlertPriority priority = AlertPriority::kWarning;
  AlertCategory category = AlertCategory::kB;
  std::string text;
};

struct Alert {
  AlertKey key;
  AlertGroup group = AlertGroup::kRoll;
  AlertPriority priority = AlertPriority::kWarning;
  AlertCategory category = AlertCategory::kB;
  AlertState state = AlertState::kNormal;
  std::uint32_t revision = 0;                     ///< + 1 on every change, 99 -> 1
  std::uint32_t escalation_count = 0;             ///< escalations since it last became active
  std::int64_t last_change_ns = 0;                ///< UTC [ns]
  std::int64_t unacknowledged_since_ns = 0;       ///< start of the escalation clock
  std::optional<std::int64_t> silenced_until_ns;  ///< while active-silenced
  std::string text;
  bool active() const {
    return state != AlertState::kRectifiedUnacknowledged && state != AlertState::kNormal;
  }
};

enum class AlertCommandKind { kAcknowledge, kSilence, kTransferResponsibility };

struct AlertCommand {
  AlertKey key;
  AlertCommandKind kind = AlertCommandKind::kAcknowledge;
  CommandSource source = CommandSource::kBridgeTaskStation;
};

struct CommandOutcome {
  bool accepted = false;
  std::string reason;  ///< why it was refused (the ARC sentence's text), empty when accepted
};

struct AlertManagerSettings {
  std::int64_t silence_duration_ns = 30'000'000'000;  ///< MSC.302: 30 s, > 0
  std::int64_t escalation_time_ns = 60'000'000'000;   ///< unacknowledged warning -> alarm, > 0
};

class AlertManager {
 public:
  /// Throws sas::InputError on a non-positive duration.
  explicit AlertManager(const AlertManagerSettings& settings = {});

  /// The condition holds at `now_ns`: a new alert, a return of a rectified one, or an update.
  /// Throws sas::InputError when the key is already used by the other group (a roll alert and
  /// a system alert never share an id).
  void raise(const AlertRaise& raise, std::int64_t now_ns);
  /// The condition no longer holds (no-op for an unknown or inactive key).
  void rectify(const AlertKey& key, std::int64_t now_ns);
  /// A command from the bridge; refused with a reason when not allowed.
  CommandOutcome command(const AlertCommand& command, std::int64_t now_ns);
  /// Time passes: silences expire, unacknowledged alerts escalate. Call at least once a second.
  void advance(std::int64_t now_ns);

  const Alert* find(const AlertKey& key) const;
  /// Every alert known, normal ones included (their revision counters live on), in the order
  /// first raised.
  const std::vector<Alert>& alerts() const { return alerts_; }
  /// The alerts of one group that are not normal (for the cyclic list, ALC).
  std::vector<Alert> current(AlertGroup group) const;
  /// + 1 on every change of any alert: the adapter publishes when it moves.
  std::uint64_t change_count() const { return change_count_; }

  /// Re-installs `alerts` (as alerts() returned them, e.g. before a restart) exactly: state,
  /// priority, revision and escalation counters, times of last change, escalation clocks and
  /// silence expiries. Replaces every alert the manager knows; change_count() moves by one.
  /// Nothing is re-timed: call advance() with the present time afterwards for what fell due.
  /// Throws sas::InputError naming the alert and the field (a key given twice or used by both
  /// groups' ids, revision 0, a silence expiry on an alert that is not silenced or none on one
  /// that is, a silenced or escalated caution); the manager is unchanged then.
  void restore(std::vector<Alert> alerts);

 private:
  Alert* find_mutable(const AlertKey& key);
  void touch(Alert& alert, std::int64_t now_ns);

  AlertManagerSettings settings_;
  std::vector<Alert> alerts_;
  std::uint64_t change_count_ = 0;
};

}  // namespace sas::risk
