#include "sas/roll_advisor/risk_alert_logic.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "sas/core/units.h"
#include "sas/risk/alert_catalogue.h"

namespace sas::roll_advisor {

namespace {

AlertPriority to_priority(risk::AlertPriority priority) {
  switch (priority) {
    case risk::AlertPriority::kEmergencyAlarm:
      return AlertPriority::kEmergencyAlarm;
    case risk::AlertPriority::kAlarm:
      return AlertPriority::kAlarm;
    case risk::AlertPriority::kWarning:
      return AlertPriority::kWarning;
    case risk::AlertPriority::kCaution:
      return AlertPriority::kCaution;
  }
  return AlertPriority::kWarning;
}

AlertState to_state(risk::AlertState state) {
  switch (state) {
    case risk::AlertState::kActiveUnacknowledged:
      return AlertState::kActiveUnacknowledged;
    case risk::AlertState::kActiveSilenced:
      return AlertState::kActiveSilenced;
    case risk::AlertState::kActiveAcknowledged:
      return AlertState::kActiveAcknowledged;
    case risk::AlertState::kActiveResponsibilityTransferred:
      return AlertState::kActiveResponsibilityTransferred;
    case risk::AlertState::kRectifiedUnacknowledged:
      return AlertState::kRectifiedUnacknowledged;
    case risk::AlertState::kNormal:
      return AlertState::kNormal;
  }
  return AlertState::kNormal;
}

AlertCategory to_category(risk::AlertCategory category) {
  switch (category) {
    case risk::AlertCategory::kA:
      return AlertCategory::kA;
    case risk::AlertCategory::kB:
      return AlertCategory::kB;
    case risk::AlertCategory::kC:
      return AlertCategory::kC;
  }
  return AlertCategory::kB;
}

risk::CommandSource command_source(const std::string& source) {
  if (source.rfind("bridge", 0) == 0) return risk::CommandSource::kBridgeTaskStation;
  if (source.rfind("cam", 0) == 0) return risk::CommandSource::kCentralAlertManagement;
  return risk::CommandSource::kRemote;
}

// The short ALF text (<= 64 characters) of the roll alert: the predicted roll, the rule that
// raised the alert (risk::reason_text), and the advice with the advised track's own p95, or
// why there is none.
std::string roll_text(const RollRisk& risk, risk::RollAlertReason reason) {
  char text[128];
  const double p95_deg = sas::rad_to_deg(risk.p95_max_roll_rad);
  if (reason == risk::RollAlertReason::kNone) {
    // The text a rectified alert keeps: neither the screening nor the roll flags it.
    std::snprintf(text, sizeof text, "Parametric roll p95 %.0f deg; screening clear", p95_deg);
    return text;
  }
  const int head = std::snprintf(text, sizeof text, "Parametric roll p95 %.0f deg, %s", p95_deg,
                                 risk::reason_text(reason));
  char* rest = text + head;
  const std::size_t room = sizeof text - static_cast<std::size_t>(head);
  if (risk.recommendation) {
    std::snprintf(rest, room, "; HDG %03.0f %.1f kn p95 %.0f",
                  sas::rad_to_deg(sas::wrap_to_two_pi(risk.recommendation->heading_rad)),
                  sas::m_s_to_kn(risk.recommendation->speed_m_s),
                  sas::rad_to_deg(risk.recommendation->p95_max_roll_rad));
    return text;
  }
  switch (risk.advice) {
    case AdviceStatus::kNothingImproves:
      std::snprintf(rest, room, "; none nearby rolls less");
      break;
    case AdviceStatus::kPending:  // the complete risk brings the advice
      std::snprintf(rest, room, "; assessing alternatives");
      break;
    case AdviceStatus::kAdvised:  // (with a recommendation, above)
    case AdviceStatus::kNothingSafe:
    case AdviceStatus::kNotNeeded:  // held by the hysteresis while the track is safe again
      std::snprintf(rest, room, "; no safe course nearby");
      break;
  }
  return text;
}

}  // namespace

RiskAlertLogic::RiskAlertLogic(const RiskAlertLogicSettings& settings)
    : manager_(settings.manager),
      policy_settings_(settings.policy),
      policy_(settings.policy),
      source_(settings.source) {
  policy_settings_.validate();
}

TimeNs RiskAlertLogic::monotonic(TimeNs now) {
  // The alert manager needs non-decreasing times; a clock step back holds the time.
  last_now_ = std::max(last_now_, now);
  return last_now_;
}

void RiskAlertLogic::on_risk(const RollRisk& risk, TimeNs now, AlertSink& sink) {
  now = monotonic(now);
  risk::RollAlertInput input;
  input.max_roll_p95 = risk.p95_max_roll_rad;
  // Without the alarm threshold among the configured ones, the p95 criterion decides alone.
  input.alarm_exceedance_probability = 0.0;
  for (const RollExceedance& exceedance : risk.exceedance) {
    if (std::abs(exceedance.threshold_rad - policy_settings_.alarm_roll) < 1e-6) {
      input.alarm_exceedance_probability = exceedance.probability;
    }
  }
  input.parametric_roll_conditions = risk.screening == Screening::kSusceptible;
  const risk::RollAlertLevel level = policy_.update(input);
  risk::apply_roll_alert(manager_, level, roll_text(risk, policy_.reason()), now);
  publish_changes(now, sink, false);
}

std::pair<RiskAlertLevel, RiskAlertRule> RiskAlertLogic::roll_alert() const {
  RiskAlertLevel level = RiskAlertLevel::kNone;
  switch (policy_.level()) {
    case risk::RollAlertLevel::kNone:
      break;
    case risk::RollAlertLevel::kCaution:
      level = RiskAlertLevel::kCaution;
      break;
    case risk::RollAlertLevel::kWarning:
      level = RiskAlertLevel::kWarning;
      break;
    case risk::RollAlertLevel::kAlarm:
      level = RiskAlertLevel::kAlarm;
      break;
  }
  RiskAlertRule rule = RiskAlertRule::kNone;
  switch (policy_.reason()) {
    case risk::RollAlertReason::kNone:
      break;
    case risk::RollAlertReason::kScreeningOnly:
      rule = RiskAlertRule::kScreeningOnly;
      break;
    case risk::RollAlertReason::kRollOverWarning:
      rule = RiskAlertRule::kPredictedOverWarning;
      break;
    case risk::RollAlertReason::kRollOverAlarm:
      rule = RiskAlertRule::kPredictedOverAlarm;
      break;
    case risk::RollAlertReason::kAlarmExceedance:
      rule = RiskAlertRule::kExceedanceOverAlarm;
      break;
  }
  // A level lowered to none keeps no rule (the policy's reason is for a rectified text).
  if (level == RiskAlertLevel::kNone) rule = RiskAlertRule::kNone;
  return {level, rule};
}

void RiskAlertLogic::on_advice(const RollRisk& risk, TimeNs now, AlertSink& sink) {
  now = monotonic(now);
  if (policy_.level() == risk::RollAlertLevel::kNone) return;  // no alert to carry the advice
  risk::apply_roll_alert(manager_, policy_.level(), roll_text(risk, policy_.reason()), now);
  publish_changes(now, sink, false);
}

void RiskAlertLogic::on_system_conditions(const std::vector<SystemCondition>& conditions,
                                          TimeNs now, AlertSink& sink) {
  now = monotonic(now);
  // Several service conditions share one catalogue alert (stale and missing): active if any is.
  struct Entry {
    bool active = false;
    std::string text;
  };
  std::map<std::pair<int, std::uint32_t>, Entry> alerts;
  for (const SystemCondition& condition : conditions) {
    risk::SystemCondition kind = risk::SystemCondition::kStaleInput;
    std::uint32_t instance = condition.instance;
    switch (condition.kind) {
      case SystemConditionKind::kStaleInput:
      case SystemConditionKind::kMissingInput:
        kind = risk::SystemCondition::kStaleInput;
        break;
      case SystemConditionKind::kInvalidInput:
        kind = risk::SystemCondition::kInvalidInput;
        break;
      case SystemConditionKind::kFloodingInput:  // more input than the service should get
        kind = risk::SystemCondition::kOverload;
        break;
      case SystemConditionKind::kSlowEvaluation:
        kind = risk::SystemCondition::kMissedDeadline;
        instance = 1;
        break;
      case SystemConditionKind::kEvaluationFailed:
        kind = risk::SystemCondition::kMissedDeadline;
        instance = 2;
        break;
    }
    Entry& entry = alerts[{static_cast<int>(kind), instance}];
    if (condition.active && !entry.active) {
      entry.active = true;
      entry.text = condition.text.substr(0, 64);
    }
  }
  for (const auto& [key, entry] : alerts) {
    const auto kind = static_cast<risk::SystemCondition>(key.first);
    if (entry.active) {
      manager_.raise(risk::system_alert(kind, key.second, entry.text), now);
    } else {
      manager_.rectify({risk::system_alert_id(kind), key.second}, now);
    }
  }
  publish_changes(now, sink, false);
}

void RiskAlertLogic::on_command(const AlertCommand& command, TimeNs now, AlertSink& sink) {
  now = monotonic(now);
  if (command.type == AlertCommandType::kRequestRepeat) {
    publish_changes(now, sink, true);
    return;
  }
  risk::AlertCommandKind kind = risk::AlertCommandKind::kAcknowledge;
  if (command.type == AlertCommandType::kSilence) kind = risk::AlertCommandKind::kSilence;
  if (command.type == AlertCommandType::kTransferResponsibility) {
    kind = risk::AlertCommandKind::kTransferResponsibility;
  }
  // Instance 0 applies to every instance of the id.
  std::vector<risk::AlertKey> keys;
  if (command.instance != 0) {
    keys.push_back({command.id, command.instance});
  } else {
    for (const risk::Alert& alert : manager_.alerts()) {
      if (alert.key.id == command.id) keys.push_back(alert.key);
    }
    if (keys.empty()) keys.push_back({command.id, 0});
  }
  for (const risk::AlertKey& key : keys) {
    const risk::CommandOutcome outcome =
        manager_.command({key, kind, command_source(command.source)}, now);
    if (!outcome.accepted) {
      ++refused_commands_;
      last_refusal_ = outcome.reason;
      spdlog::warn("alert command from {} on {}/{} refused: {}", command.source, key.id,
                   key.instance, outcome.reason);
    }
  }
  publish_changes(now, sink, false);
}

void RiskAlertLogic::on_detection(const MotionDetection& detection, TimeNs now, AlertSink& sink) {
  now = monotonic(now);
  if (detection.parametric_roll()) {
    char text[96];
    std::snprintf(text, sizeof text, "Parametric roll developing: roll %.0f deg, period %.0f s",
                  sas::rad_to_deg(detection.roll_amplitude_rad), detection.roll_period_s);
    manager_.raise(risk::measured_parametric_roll_alert(text), now);
  } else {
    manager_.rectify({risk::kMeasuredParametricRollAlertId, 1}, now);
  }
  publish_changes(now, sink, false);
}

void RiskAlertLogic::on_tick(TimeNs now, AlertSink& sink) {
  now = monotonic(now);
  manager_.advance(now);
  publish_changes(now, sink, false);
}

Alert RiskAlertLogic::to_published(const risk::Alert& alert, TimeNs now) const {
  Alert out;
  out.id = alert.key.id;
  out.instance = alert.key.instance;
  out.stamp_ns = now;
  out.priority = to_priority(alert.priority);
  out.category = to_category(alert.category);
  out.state = to_state(alert.state);
  out.origin = alert.group == risk::AlertGroup::kRoll ? AlertOrigin::kRoll : AlertOrigin::kSystem;
  out.revision = alert.revision;
  out.escalation_count = alert.escalation_count;
  out.last_change_ns = alert.last_change_ns;
  out.source = source_;
  out.text = alert.text;
  return out;
}

void RiskAlertLogic::publish_changes(TimeNs now, AlertSink& sink, bool all) {
  for (const risk::Alert& alert : manager_.alerts()) {
    auto known = std::find_if(published_.begin(), published_.end(),
                              [&](const auto& entry) { return entry.first == alert.key; });
    if (known != published_.end() && known->second == alert.revision && !all) continue;
    if (known == published_.end()) {
      published_.emplace_back(alert.key, alert.revision);
    } else {
      known->second = alert.revision;
    }
    sink.publish(to_published(alert, now));
  }
}

}  // namespace sas::roll_advisor
