// The service's plain output structs, converted to DDS (RollRiskV1 and RollRiskV2,
// PolarLookupV1 and PolarLookupV2, AlertV1, ServiceHealthV1) on publication. SI units and radians
// inside; angles true, clockwise from north; roll is an amplitude. NaN marks a number as not
// available.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sas/core/constants.h"
#include "sas/monitor/parametric_roll_detector.h"
#include "sas/roll_advisor/clock.h"
#include "sas/roll_advisor/inputs.h"

namespace sas::roll_advisor {

enum class Screening { kNotEvaluated, kClear, kMarginal, kSusceptible };

struct EvaluatedCondition {
  double heading_rad = 0.0;
  double speed_m_s = 0.0;  // through water
  std::string loading_name;
  double gm_m = 0.0;
  double natural_roll_period_s = 0.0;  // NaN = unknown
  double hs_m = 0.0;
  double tp_s = 0.0;
  double wave_direction_from_rad = 0.0;
  double relative_wave_heading_rad = 0.0;  // pi = head seas, 0 = following seas
  double encounter_period_s = 0.0;         // NaN = undefined
};

struct RollExceedance {
  double threshold_rad = 0.0;
  double probability = 0.0;  // 0..1
};

struct Recommendation {
  double heading_rad = 0.0;
  double speed_m_s = 0.0;
  double p95_max_roll_rad = 0.0;  // NaN = unknown
};

/// Why the risk carries a recommendation or not (the alert's text says it).
enum class AdviceStatus {
  kNotNeeded,        ///< the current track is safe and the screening clear
  kAdvised,          ///< `recommendation` lowers the risk
  kNothingSafe,      ///< no alternative is safe
  kNothingImproves,  ///< safe alternatives, but none rolls less than the current track
  kPending           ///< the current condition's risk, published before the alternatives
};

/// Which stage of one evaluation a risk is: the current track alone (published first), the
/// alternatives finished so far (RollRiskV2 only), or all of them with the advice.
enum class RiskStage { kCurrentCondition, kAlternativesPartial, kComplete };

/// The roll alert after an assessment, and the rule that raised or holds it (the alert
/// logic's, with its hysteresis; risk::RollAlertPolicy).
enum class RiskAlertLevel { kNone, kCaution, kWarning, kAlarm };
enum class RiskAlertRule {
  kNone,
  kScreeningOnly,         ///< caution: the screening alone, predicted roll below warning
  kPredictedOverWarning,  ///< warning: p95 above the warning angle
  kPredictedOverAlarm,    ///< alarm: p95 above the alarm angle
  kExceedanceOverAlarm    ///< alarm: P(max roll > alarm angle) above its limit
};

/// One alternative track the live ensemble assessed.
struct AlternativeRisk {
  double heading_rad = 0.0;  // true
  double speed_m_s = 0.0;    // through water
  double expected_max_roll_rad = 0.0;
  double p95_max_roll_rad = 0.0;
  std::vector<double> exceedance_probability;  // per threshold of RollRisk::exceedance
};

struct RollRisk {
  TimeNs stamp_ns = 0;
  /// RollRiskV1's: one per publication on rt/prr/risk (the current condition's, then the
  /// complete risk's), set by the service; partial stages take none.
  std::uint64_t evaluation_id = 0;
  /// RollRiskV2's: one per evaluation, the same in all its stages, and the stage's number
  /// within it (set by the service).
  std::uint64_t assessment_id = 0;
  std::uint32_t revision = 0;
  RiskStage stage = RiskStage::kComplete;
  /// The members started from the measured roll (rt/nav/attitude), not the configured seed,
  /// at this angle and rate (set by the service; NaN with the seed).
  bool from_measured_roll = false;
  double start_roll_rad = kNaN;
  double start_roll_rate_rad_s = kNaN;
  EvaluatedCondition condition;
  double horizon_s = 0.0;
  double expected_max_roll_rad = 0.0;
  double p95_max_roll_rad = 0.0;
  std::vector<RollExceedance> exceedance;
  double time_to_onset_s = 0.0;  // NaN = no onset within the horizon
  Screening screening = Screening::kNotEvaluated;
  std::optional<Recommendation> recommendation;
  AdviceStatus advice = AdviceStatus::kNotNeeded;
  unsigned ensemble_size = 0;
  unsigned alternatives_planned = 0;          // the evaluation's live alternatives
  unsigned alternatives_evaluated = 0;        // of those, finished (listed in `alternatives`)
  std::vector<AlternativeRisk> alternatives;  // nearest first
  RiskAlertLevel alert_level = RiskAlertLevel::kNone;  // set by the service from its alert logic
  RiskAlertRule alert_rule = RiskAlertRule::kNone;
  double computation_time_s = 0.0;  // set by the service when 0
  TimeNs nav_stamp_ns = 0;          // the input stamps the evaluation used (set by the service)
  TimeNs spectrum_stamp_ns = 0;
  TimeNs loading_stamp_ns = 0;
  // Set by the evaluator when its ship is the configuration's initial loading, not a sample's
  // (so the service names that loading's stamp, not a newer sample it may have refused); not
  // on DDS.
  bool initial_loading_assessed = false;
};

enum class PolarProvenance { kNone, kDatabase, kLiveEnsemble, kDatabaseAndLive };

struct PolarCell {
  double max_roll_rad = 0.0;            // NaN = no data
  double exceedance_probability = 0.0;  // NaN = no data
  bool not_recommended = false;
  PolarProvenance provenance = PolarProvenance::kNone;
  bool live_disagrees = false;
};

/// Cells row-major [speed][heading].
struct PolarLookup {
  TimeNs stamp_ns = 0;
  std::string loading_name;
  double gm_m = 0.0;
  double natural_roll_period_s = 0.0;
  double hs_m = 0.0;
  double tp_s = 0.0;
  SpectrumType spectrum_type = SpectrumType::kJonswap;
  double wave_direction_from_rad = 0.0;
  double roll_threshold_rad = 0.0;
  double disagreement_tolerance_rad = 0.0;
  std::vector<double> speeds_m_s;
  std::vector<double> headings_rad;
  std::vector<PolarCell> cells;
  std::string database_name;
  std::uint64_t source_risk_evaluation_id = 0;
  /// Why the database cells are flagged ("" = they are not), for PolarLookupV2.
  std::string database_reason;
};

enum class AlertPriority { kEmergencyAlarm, kAlarm, kWarning, kCaution };
enum class AlertCategory { kA, kB, kC };
enum class AlertState {
  kNormal,
  kActiveUnacknowledged,
  kActiveSilenced,
  kActiveAcknowledged,
  kActiveResponsibilityTransferred,
  kRectifiedUnacknowledged
};
enum class AlertOrigin { kRoll, kSystem };

struct Alert {
  std::uint32_t id = 0;
  std::uint32_t instance = 0;
  TimeNs stamp_ns = 0;
  AlertPriority priority = AlertPriority::kWarning;
  AlertCategory category = AlertCategory::kA;
  AlertState state = AlertState::kNormal;
  AlertOrigin origin = AlertOrigin::kRoll;
  std::uint32_t revision = 0;
  std::uint32_t escalation_count = 0;
  TimeNs last_change_ns = 0;
  std::string source;
  std::string text;
};

enum class AlertCommandType { kAcknowledge, kSilence, kTransferResponsibility, kRequestRepeat };

struct AlertCommand {
  TimeNs stamp_ns = 0;
  AlertCommandType type = AlertCommandType::kAcknowledge;
  std::uint32_t id = 0;
  std::uint32_t instance = 0;  // 0 = all instances
  std::string source;
};

enum class ServiceState { kStarting, kOk, kDegraded, kFailed, kStopping };
enum class InputState { kMissing, kOk, kStale };

struct InputHealth {
  std::string topic;
  InputState state = InputState::kMissing;
  TimeNs last_valid_stamp_ns = 0;  // 0 = none
  double age_s = 0.0;              // NaN = none
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;
  std::string last_rejection;  // "" = none
  TimeNs last_rejection_ns = 0;
  std::uint64_t deadline_misses = 0;
  /// Repeats of the latest accepted sample (its stamp and source): normal on a redundant
  /// network, so counted, neither used again nor rejected. Published as an entry of its own,
  /// duplicates_entry_of(topic), whose `accepted` is this count (ServiceHealthV1 has no field).
  std::uint64_t duplicates = 0;
};

/// The health entry that carries an input's duplicate count.
inline std::string duplicates_entry_of(const std::string& topic) { return topic + ": duplicates"; }

/// The measured motions' parametric-roll detection (libs/monitor), for rt/prr/detection.
struct MotionDetection {
  TimeNs stamp_ns = 0;  // of the newest attitude sample analysed
  monitor::DetectionState state = monitor::DetectionState::kInsufficientData;
  double confidence = 0.0;      // 0..1
  double roll_period_s = 0.0;   // NaN = none
  double pitch_period_s = 0.0;  // NaN = none
  double period_ratio = 0.0;    // NaN = none
  double roll_amplitude_rad = 0.0;
  double growth_rate_per_s = 0.0;
  double phase_locking = 0.0;  // 0..1
  std::string attitude_source;
  std::uint64_t samples_refused = 0;
  bool parametric_roll() const { return monitor::is_parametric_roll(state); }
};

struct HealthReport {
  std::string service;
  TimeNs stamp_ns = 0;
  ServiceState state = ServiceState::kStarting;
  std::string state_reason;
  std::vector<InputHealth> inputs;
  std::uint32_t queue_depth = 0;
  std::uint64_t evaluations_started = 0;
  std::uint64_t evaluations_completed = 0;
  std::uint64_t evaluations_cancelled = 0;
  std::uint64_t evaluations_failed = 0;
  std::uint64_t deadline_misses = 0;
  double last_computation_time_s = 0.0;  // NaN = none
  double worker_load = 0.0;              // 0..1
  std::uint64_t resident_memory_bytes = 0;
};

}  // namespace sas::roll_advisor
