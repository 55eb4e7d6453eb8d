// What the service needs from the risk computation (libs/risk): an evaluator of one snapshot of
// inputs, cancellable, and the bridge alert logic. The service owns threads, DDS and health; the
// implementations stay pure logic. Tests use fakes.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include "sas/roll_advisor/alert_logic_state.h"
#include "sas/roll_advisor/inputs.h"
#include "sas/roll_advisor/outputs.h"

namespace sas::roll_advisor {

/// One track the live ensemble evaluated (the current one or an alternative): what the polar
/// lookup compares with its database.
struct LiveTrack {
  double heading_rad = 0.0;  // true
  double speed_m_s = 0.0;    // through water
  double expected_max_roll_rad = 0.0;
  double p95_max_roll_rad = 0.0;
  std::vector<RollExceedance> exceedance;  // per configured threshold
  bool current = false;                    // the ship's own track
};

struct EvaluationResult {
  RollRisk risk;                     // the service sets evaluation_id, input stamps, timing
  std::optional<PolarLookup> polar;  // published on rt/prr/polar when present
  std::vector<LiveTrack> live;       // the current track first, then the alternatives
};

/// Whether the evaluator can evaluate, and what health should say about it.
struct EvaluatorStatus {
  bool ready = true;    // false: the service waits (no evaluation is started)
  std::string reason;   // "" = nothing to report; else reported in health (degraded when ready)
  bool failed = false;  // it will not become ready by itself (health: failed)
};

/// Thrown by evaluate() when the evaluator has no model yet: not a failure, the service waits
/// for the ready callback.
class EvaluatorNotReady : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RiskEvaluator {
 public:
  virtual ~RiskEvaluator() = default;
  /// Evaluates the current condition and its alternatives. Should poll `stop` and return
  /// std::nullopt soon after a stop is requested (newer input made the work stale). May throw:
  /// the service counts the failure and keeps running (EvaluatorNotReady: it waits instead).
  virtual std::optional<EvaluationResult> evaluate(const EvaluationInputs& inputs,
                                                   std::stop_token stop) = 0;
  /// Cheap, from any thread (the service asks under its own lock: must not call back).
  virtual EvaluatorStatus status() const { return {}; }
  /// Every accepted rt/ship/loading sample, from a listener thread; must return quickly (a new
  /// ship model is built elsewhere).
  virtual void on_loading(const LoadingCondition& /*loading*/) {}
  /// `ready` is called (from any thread, never under a lock status() takes) when the evaluator
  /// becomes ready or its model changes; an empty function detaches. The service sets it.
  virtual void set_ready_callback(std::function<void()> /*ready*/) {}
  /// `current` is called at most once per evaluate(), from the worker that finished the current
  /// track's last member, as soon as the current track's ensemble is complete and before the
  /// alternatives are: the current condition's risk alone (no advice yet,
  /// alternatives_evaluated 0), so the bridge has it within a fraction of the evaluation's
  /// time. Not called for a stopped evaluation. An empty function detaches. The service sets it
  /// before its first evaluation; an evaluator that assesses everything at once ignores it.
  virtual void set_current_risk_callback(std::function<void(const RollRisk&)> /*current*/) {}
  /// `partial` is called after the current risk, from the worker that finished an
  /// alternative's last member, with the current condition's risk and every alternative
  /// finished so far (stage kAlternativesPartial, advice pending, alternatives_evaluated of
  /// alternatives_planned, more each call); not for the last alternative (the complete result
  /// follows) nor for a stopped evaluation. Calls of one evaluation never overlap. An empty
  /// function detaches.
  virtual void set_partial_risk_callback(std::function<void(const RollRisk&)> /*partial*/) {}
};

/// Receives alerts for publication on rt/bam/alerts.
class AlertSink {
 public:
  virtual ~AlertSink() = default;
  virtual void publish(const Alert& alert) = 0;
};

enum class SystemConditionKind {
  kStaleInput,        // an input's latest valid sample is older than its limit
  kMissingInput,      // no valid sample of an input yet
  kInvalidInput,      // samples of an input were rejected within the health period
  kFloodingInput,     // an input arrived faster than its flood rate within the period
  kSlowEvaluation,    // an evaluation took longer than its budget within the period
  kEvaluationFailed,  // evaluations failed and none completed within the period
};

/// A condition of the service itself that should be a system alert (stale or invalid input,
/// missed deadlines, overload), as the service sees it at each health period. Every condition
/// is reported every period, active or not, so the alert logic can rectify.
struct SystemCondition {
  std::string key;  // stable, e.g. "rt/nav/state stale"
  bool active = false;
  std::string text;
  SystemConditionKind kind = SystemConditionKind::kStaleInput;
  std::uint32_t instance = 0;  // the input: 1 nav, 2 wave spectrum, 3 loading; 0 = the service
};

/// The bridge alert state machine (IMO MSC.302(87)): turns risks, system conditions, commands
/// and time into alert messages. Called from one service thread at a time.
class AlertLogic {
 public:
  virtual ~AlertLogic() = default;
  virtual void on_risk(const RollRisk& risk, TimeNs now, AlertSink& sink) = 0;
  /// The complete risk of an evaluation whose current-condition risk went to on_risk() already
  /// (RiskEvaluator::set_current_risk_callback): the same assessment, now with the advice. The
  /// default treats it as an assessment of its own; a logic with hysteresis should only take
  /// up the advice (one evaluation must not count twice).
  virtual void on_advice(const RollRisk& risk, TimeNs now, AlertSink& sink) {
    on_risk(risk, now, sink);
  }
  virtual void on_system_conditions(const std::vector<SystemCondition>& conditions, TimeNs now,
                                    AlertSink& sink) = 0;
  virtual void on_command(const AlertCommand& command, TimeNs now, AlertSink& sink) = 0;
  /// Periodic: silence timeouts, escalation.
  virtual void on_tick(TimeNs now, AlertSink& sink) = 0;
  /// Each analysis of the measured motions (rt/prr/detection). The default raises nothing.
  virtual void on_detection(const MotionDetection& /*detection*/, TimeNs /*now*/,
                            AlertSink& /*sink*/) {}
  /// The roll alert's level and rule after the last on_risk()/on_advice(), for the risk
  /// message (RollRiskV2). The default: none.
  virtual std::pair<RiskAlertLevel, RiskAlertRule> roll_alert() const {
    return {RiskAlertLevel::kNone, RiskAlertRule::kNone};
  }
  /// At start, before any other call: the alerts that were not normal when the service last
  /// wrote its durable state. The logic takes them up and publishes them. The default keeps
  /// nothing across restarts (a logic without alerts of its own).
  virtual void restore(const std::vector<Alert>& /*alerts*/, TimeNs /*now*/, AlertSink& /*sink*/) {}
  /// The logic's complete state for the durable state; std::nullopt = none beyond the alerts it
  /// publishes (then a restart replays those through restore()). Called from any thread, under
  /// the same lock as the other calls.
  virtual std::optional<AlertLogicState> exact_state() const { return std::nullopt; }
  /// At start, before any other call, in place of restore(): takes up a state exact_state()
  /// returned before the restart and publishes its alerts. Throws sas::InputError on a state it
  /// cannot take (left unchanged then; the service falls back to restore()).
  virtual void restore_exact(const AlertLogicState& /*state*/, TimeNs /*now*/,
                             AlertSink& /*sink*/) {
    throw std::runtime_error("this alert logic has no exact restore");
  }
};

}  // namespace sas::roll_advisor
