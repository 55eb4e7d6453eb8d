#include "sas/risk/alert_manager.h"

#include <algorithm>

#include "sas/core/check.h"

namespace sas::risk {

const char* alert_priority_name(AlertPriority priority) {
  switch (priority) {
    case AlertPriority::kEmergencyAlarm:
      return "emergency alarm";
    case AlertPriority::kAlarm:
      return "alarm";
    case AlertPriority::kWarning:
      return "warning";
    case AlertPriority::kCaution:
      return "caution";
  }
  return "unknown";
}

const char* alert_state_name(AlertState state) {
  switch (state) {
    case AlertState::kActiveUnacknowledged:
      return "active-unacknowledged";
    case AlertState::kActiveSilenced:
      return "active-silenced";
    case AlertState::kActiveAcknowledged:
      return "active-acknowledged";
    case AlertState::kActiveResponsibilityTransferred:
      return "active-responsibility-transferred";
    case AlertState::kRectifiedUnacknowledged:
      return "rectified-unacknowledged";
    case AlertState::kNormal:
      return "normal";
  }
  return "unknown";
}

namespace {

bool awaiting_acknowledgement(const Alert& a) {
  return a.state == AlertState::kActiveUnacknowledged || a.state == AlertState::kActiveSilenced;
}

CommandOutcome refused(const Alert& a, const std::string& why) {
  return {false, detail::concat("alert ", a.key.id, " instance ", a.key.instance, ": ", why)};
}

void make_active_unacknowledged(Alert& a, std::int64_t now_ns) {
  a.state = AlertState::kActiveUnacknowledged;
  a.unacknowledged_since_ns = now_ns;
  a.silenced_until_ns.reset();
}

}  // namespace

AlertManager::AlertManager(const AlertManagerSettings& settings) : settings_(settings) {
  SAS_THROW_UNLESS(settings.silence_duration_ns > 0,
                   "AlertManager: silence_duration_ns must be > 0, got ",
                   settings.silence_duration_ns);
  SAS_THROW_UNLESS(settings.escalation_time_ns > 0,
                   "AlertManager: escalation_time_ns must be > 0, got ",
                   settings.escalation_time_ns);
}

Alert* AlertManager::find_mutable(const AlertKey& key) {
  const auto it =
      std::find_if(alerts_.begin(), alerts_.end(), [&](const Alert& a) { return a.key == key; });
  return it == alerts_.end() ? nullptr : &*it;
}

const Alert* AlertManager::find(const AlertKey& key) const {
  return const_cast<AlertManager*>(this)->find_mutable(key);
}

void AlertManager::touch(Alert& alert, std::int64_t now_ns) {
  // 1..99 and then 1 again, as alert.idl and IEC 61924-2's ALF revision counter have it.
  alert.revision = alert.revision >= 99 ? 1 : alert.revision + 1;
  alert.last_change_ns = now_ns;
  ++change_count_;
}

void AlertManager::raise(const AlertRaise& r, std::int64_t now_ns) {
  Alert* a = find_mutable(r.key);
  if (a == nullptr) {
    Alert fresh;
    fresh.key = r.key;
    fresh.group = r.group;
    fresh.priority = r.priority;
    fresh.category = r.category;
    fresh.text = r.text;
    make_active_unacknowledged(fresh, now_ns);
    alerts_.push_back(fresh);
    touch(alerts_.back(), now_ns);
    return;
  }
  SAS_THROW_UNLESS(a->group == r.group, "AlertManager: alert ", r.key.id, " instance ",
                   r.key.instance, " is a ", a->group == AlertGroup::kRoll ? "roll" : "system",
                   " alert and cannot be raised in the other group");
  if (!a->active()) {
    // The condition is back: a new occurrence of the same alert.
    a->priority = r.priority;
    a->category = r.category;
    a->text = r.text;
    a->escalation_count = 0;
    make_active_unacknowledged(*a, now_ns);
    touch(*a, now_ns);
    return;
  }
  // Still active: update in place. An escalation stands until the alert is acknowledged.
  AlertPriority priority = r.priority;
  if (a->escalation_count > 0 && awaiting_acknowledgement(*a) && more_urgent(a->priority, priority))
    priority = a->priority;
  bool changed = false;
  if (more_urgent(priority, a->priority)) {
    a->priority = priority;
    a->escalation_count = 0;
    make_active_unacknowledged(*a, now_ns);  // worse news must be acknowledged again
    changed = true;
  } else if (priority != a->priority) {
    a->priority = priority;
    changed = true;
  }
  if (a->text != r.text || a->category != r.category) {
    a->text = r.text;
    a->category = r.category;
    changed = true;
  }
  if (changed) touch(*a, now_ns);
}

void AlertManager::rectify(const AlertKey& key, std::int64_t now_ns) {
  Alert* a = find_mutable(key);
  if (a == nullptr || !a->active()) return;
  const bool needs_acknowledgement =
      awaiting_acknowledgement(*a) && a->priority != AlertPriority::kCaution;
  a->state = needs_acknowledgement ? AlertState::kRectifiedUnacknowledged : AlertState::kNormal;
  a->silenced_until_ns.reset();
  touch(*a, now_ns);
}

CommandOutcome AlertManager::command(const AlertCommand& c, std::int64_t now_ns) {
  Alert* a = find_mutable(c.key);
  if (a == nullptr)
    return {false,
            detail::concat("alert ", c.key.id, " instance ", c.key.instance, ": unknown alert")};
  if (a->priority == AlertPriority::kCaution)
    return refused(*a, "a caution is shown only; it is not acknowledged, silenced or transferred");
  const bool from_task_station = c.source == CommandSource::kBridgeTaskStation;
  if (a->category == AlertCategory::kA && !from_task_station &&
      c.kind != AlertCommandKind::kSilence)
    return refused(*a, "category A: only the bridge task station may acknowledge or transfer it");
  switch (c.kind) {
    case AlertCommandKind::kAcknowledge:
      if (a->state == AlertState::kRectifiedUnacknowledged) {
        a->state = AlertState::kNormal;
      } else if (awaiting_acknowledgement(*a) ||
                 a->state == AlertState::kActiveResponsibilityTransferred) {
        a->state = AlertState::kActiveAcknowledged;
        a->silenced_until_ns.reset();
      } else {
        return refused(*a,
                       detail::concat("cannot acknowledge in state ", alert_state_name(a->state)));
      }
      break;
    case AlertCommandKind::kSilence:
      if (!awaiting_acknowledgement(*a))
        return refused(
            *a, detail::concat("nothing audible to silence in state ", alert_state_name(a->state)));
      a->state = AlertState::kActiveSilenced;  // a second silence restarts the period
      a->silenced_until_ns = now_ns + settings_.silence_duration_ns;
      break;
    case AlertCommandKind::kTransferResponsibility:
      if (!awaiting_acknowledgement(*a))
        return refused(*a, detail::concat("cannot transfer responsibility in state ",
                                          alert_state_name(a->state)));
      a->state = AlertState::kActiveResponsibilityTransferred;
      a->silenced_until_ns.reset();
      break;
  }
  touch(*a, now_ns);
  return {true, {}};
}

void AlertManager::advance(std::int64_t now_ns) {
  for (Alert& a : alerts_) {
    if (a.state == AlertState::kActiveSilenced && a.silenced_until_ns &&
        now_ns >= *a.silenced_until_ns) {
      a.state = AlertState::kActiveUnacknowledged;  // audible again
      a.silenced_until_ns.reset();
      touch(a, now_ns);
    }
    if (!awaiting_acknowledgement(a) ||
        now_ns - a.unacknowledged_since_ns < settings_.escalation_time_ns)
      continue;
    if (a.priority == AlertPriority::kWarning) {
      a.priority = AlertPriority::kAlarm;
      make_active_unacknowledged(a, now_ns);
    } else if (a.priority == AlertPriority::kAlarm) {
      a.unacknowledged_since_ns = now_ns;  // escalated again after another period
    } else {
      continue;  // emergency alarms are at the top already; cautions do not escalate
    }
    ++a.escalation_count;
    touch(a, now_ns);
  }
}

std::vector<Alert> AlertManager::current(AlertGroup group) const {
  std::vector<Alert> out;
  for (const Alert& a : alerts_)
    if (a.group == group && a.state != AlertState::kNormal) out.push_back(a);
  return out;
}

}  // namespace sas::risk
