// RiskAlertLogic::restore (risk_alert_logic.h): the alerts of the durable state replayed into
// libs/risk's AlertManager through its public transitions, so the manager's rules stay the
// only way an alert changes: each alert is raised at its time of last change, then brought to
// its state by the command or rectification that leads there (from the bridge task station,
// which may do all of them). What the replay cannot carry: the revision counter restarts (1
// or 2 after the replay), the escalation counter restarts at 0 (the escalated priority stays),
// and an unacknowledged alert's escalation clock restarts at its last change.
#include <algorithm>

#include "sas/risk/alert_catalogue.h"
#include "sas/roll_advisor/risk_alert_logic.h"

namespace sas::roll_advisor {

namespace {

risk::AlertPriority to_risk(AlertPriority priority) {
  switch (priority) {
    case AlertPriority::kEmergencyAlarm:
      return risk::AlertPriority::kEmergencyAlarm;
    case AlertPriority::kAlarm:
      return risk::AlertPriority::kAlarm;
    case AlertPriority::kWarning:
      return risk::AlertPriority::kWarning;
    case AlertPriority::kCaution:
      return risk::AlertPriority::kCaution;
  }
  return risk::AlertPriority::kWarning;
}

risk::AlertCategory to_risk(AlertCategory category) {
  switch (category) {
    case AlertCategory::kA:
      return risk::AlertCategory::kA;
    case AlertCategory::kB:
      return risk::AlertCategory::kB;
    case AlertCategory::kC:
      return risk::AlertCategory::kC;
  }
  return risk::AlertCategory::kB;
}

}  // namespace

void RiskAlertLogic::restore(const std::vector<Alert>& alerts, TimeNs now, AlertSink& sink) {
  // The manager needs non-decreasing times: replay in the order the alerts last changed.
  std::vector<Alert> ordered = alerts;
  std::stable_sort(ordered.begin(), ordered.end(), [](const Alert& a, const Alert& b) {
    return a.last_change_ns < b.last_change_ns;
  });
  for (const Alert& alert : ordered) {
    if (alert.state == AlertState::kNormal) continue;
    const TimeNs at = monotonic(std::min(alert.last_change_ns, now));
    const risk::AlertKey key{alert.id, alert.instance};
    risk::AlertRaise raise;
    raise.key = key;
    raise.group =
        alert.origin == AlertOrigin::kRoll ? risk::AlertGroup::kRoll : risk::AlertGroup::kSystem;
    raise.priority = to_risk(alert.priority);
    raise.category = to_risk(alert.category);
    raise.text = alert.text;
    manager_.raise(raise, at);
    const auto command = [&](risk::AlertCommandKind kind) {
      manager_.command({key, kind, risk::CommandSource::kBridgeTaskStation}, at);
    };
    switch (alert.state) {
      case AlertState::kActiveSilenced:
        command(risk::AlertCommandKind::kSilence);
        break;
      case AlertState::kActiveAcknowledged:
        command(risk::AlertCommandKind::kAcknowledge);
        break;
      case AlertState::kActiveResponsibilityTransferred:
        command(risk::AlertCommandKind::kTransferResponsibility);
        break;
      case AlertState::kRectifiedUnacknowledged:
        manager_.rectify(key, at);
        break;
      case AlertState::kActiveUnacknowledged:
      case AlertState::kNormal:
        break;
    }
  }
  // Silences that ran out and escalations due while the service was down happen now.
  manager_.advance(monotonic(now));
  publish_changes(monotonic(now), sink, true);
}

}  // namespace sas::roll_advisor
