// The service's AlertLogic on libs/risk's bridge alert management: sas::risk::AlertManager
// (states, silence, escalation, refusals) fed by sas::risk::RollAlertPolicy (alarm / warning
// with hysteresis) for the parametric-roll alert and by the service's system conditions for
// the system alerts (sas/risk/alert_catalogue.h). Every change of an alert is published once,
// with its revision. Built only when libs/risk is (SAS_HAVE_RISK).
//
// Mapping of the service's system conditions onto the catalogue (instance = the input:
// 1 rt/nav/state, 2 rt/env/wave_spectrum, 3 rt/ship/loading):
//   stale or missing input -> kStaleInput;  rejected input -> kInvalidInput;
//   evaluation slower than its budget -> kMissedDeadline instance 1;
//   evaluations failing (no risk delivered) -> kMissedDeadline instance 2.
// Command sources: "bridge..." is the bridge task station, "cam..." central alert management,
// anything else remote (category A alerts are acknowledged at the task station only).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sas/risk/alert_manager.h"
#include "sas/risk/roll_alert_policy.h"
#include "sas/roll_advisor/risk_evaluator.h"

namespace sas::roll_advisor {

struct RiskAlertLogicSettings {
  risk::AlertManagerSettings manager;
  risk::RollAlertPolicySettings policy;
  std::string source = "SAS-PRR";  // the alerts' source field
};

class RiskAlertLogic final : public AlertLogic {
 public:
  /// Throws sas::InputError on bad settings.
  explicit RiskAlertLogic(const RiskAlertLogicSettings& settings = {});

  void on_risk(const RollRisk& risk, TimeNs now, AlertSink& sink) override;
  /// Only the alert's text takes up the advice: the level and the hysteresis counted the
  /// assessment when on_risk() saw its current-condition risk.
  void on_advice(const RollRisk& risk, TimeNs now, AlertSink& sink) override;
  void on_system_conditions(const std::vector<SystemCondition>& conditions, TimeNs now,
                            AlertSink& sink) override;
  void on_command(const AlertCommand& command, TimeNs now, AlertSink& sink) override;
  void on_tick(TimeNs now, AlertSink& sink) override;
  /// Raises "parametric roll developing" (risk::measured_parametric_roll_alert) with the
  /// measured roll and period while the detection says so, and rectifies it when it no longer
  /// does; the text changes only with the whole degree and second, so the revision does not
  /// count every analysis.
  void on_detection(const MotionDetection& detection, TimeNs now, AlertSink& sink) override;
  /// The policy's level and reason.
  std::pair<RiskAlertLevel, RiskAlertRule> roll_alert() const override;
  /// Replays the restored alerts into the alert manager (risk_alert_logic_restore.cpp).
  void restore(const std::vector<Alert>& alerts, TimeNs now, AlertSink& sink) override;
  /// The manager's alerts exactly and the policy's hysteresis (risk_alert_logic_restore.cpp).
  std::optional<AlertLogicState> exact_state() const override;
  /// Re-installs them (AlertManager::restore, RollAlertPolicy::restore), then lets the time
  /// since pass (silences run out, escalations fall due) and publishes every alert.
  void restore_exact(const AlertLogicState& state, TimeNs now, AlertSink& sink) override;

  const risk::AlertManager& manager() const { return manager_; }
  /// Commands the alert manager refused (the reason is logged; ARC on NMEA).
  std::uint64_t refused_commands() const { return refused_commands_; }
  const std::string& last_refusal() const { return last_refusal_; }

 private:
  TimeNs monotonic(TimeNs now);
  void publish_changes(TimeNs now, AlertSink& sink, bool all);
  Alert to_published(const risk::Alert& alert, TimeNs now) const;

  risk::AlertManager manager_;
  risk::RollAlertPolicySettings policy_settings_;
  risk::RollAlertPolicy policy_;
  std::string source_;
  TimeNs last_now_ = 0;
  std::vector<std::pair<risk::AlertKey, std::uint32_t>> published_;  // key, revision
  std::uint64_t refused_commands_ = 0;
  std::string last_refusal_;
};

}  // namespace sas::roll_advisor
