#include "sas/bridge_web/page_json.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "sas/bridge_display/bridge_lines.h"
#include "sas/core/units.h"

namespace sas::bridge_web {

namespace ra = sas::roll_advisor;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double heading_deg(double heading_rad) {
  return std::isfinite(heading_rad) ? sas::rad_to_deg(sas::wrap_to_two_pi(heading_rad)) : kNaN;
}
double count(std::uint64_t value) { return static_cast<double>(value); }

std::string figure(const char* format, double value) {
  if (!std::isfinite(value)) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

const char* screening_key(ra::Screening screening) {
  switch (screening) {
    case ra::Screening::kClear:
      return "clear";
    case ra::Screening::kMarginal:
      return "marginal";
    case ra::Screening::kSusceptible:
      return "susceptible";
    case ra::Screening::kNotEvaluated:
      break;
  }
  return "not_evaluated";
}

const char* advice_key(ra::AdviceStatus advice) {
  switch (advice) {
    case ra::AdviceStatus::kAdvised:
      return "advised";
    case ra::AdviceStatus::kNothingSafe:
      return "nothing_safe";
    case ra::AdviceStatus::kNothingImproves:
      return "nothing_improves";
    case ra::AdviceStatus::kPending:
      return "pending";
    case ra::AdviceStatus::kNotNeeded:
      break;
  }
  return "not_needed";
}

const char* service_state_key(ra::ServiceState state) {
  switch (state) {
    case ra::ServiceState::kOk:
      return "ok";
    case ra::ServiceState::kDegraded:
      return "degraded";
    case ra::ServiceState::kFailed:
      return "failed";
    case ra::ServiceState::kStopping:
      return "stopping";
    case ra::ServiceState::kStarting:
      break;
  }
  return "starting";
}

const char* input_state_key(ra::InputState state) {
  switch (state) {
    case ra::InputState::kOk:
      return "ok";
    case ra::InputState::kStale:
      return "stale";
    case ra::InputState::kMissing:
      break;
  }
  return "missing";
}

}  // namespace

std::optional<double> utc_ms(TimeNs stamp_ns) {
  if (stamp_ns == 0) return std::nullopt;
  // Whole milliseconds by integer division (exact), the rest as a fraction.
  return static_cast<double>(stamp_ns / 1'000'000) +
         static_cast<double>(stamp_ns % 1'000'000) * 1e-6;
}

double exceedance_standard_error(double probability, unsigned ensemble_size) {
  if (ensemble_size == 0 || !(probability >= 0.0 && probability <= 1.0)) return kNaN;
  return std::sqrt(probability * (1.0 - probability) / ensemble_size);
}

std::string advice_text(const RollRisk& risk) {
  switch (risk.advice) {
    case ra::AdviceStatus::kAdvised:
      if (risk.recommendation) {
        return "Alter course to " +
               figure("%03.0f deg", heading_deg(risk.recommendation->heading_rad)) + " at " +
               figure("%.1f kn", sas::m_s_to_kn(risk.recommendation->speed_m_s)) +
               ": p95 max roll " +
               figure("%.1f deg", sas::rad_to_deg(risk.recommendation->p95_max_roll_rad));
      }
      return "Alter course (no heading and speed given)";
    case ra::AdviceStatus::kNothingSafe:
      return "No safe course or speed found among the alternatives: keep the sea off the bow and "
             "reduce speed with care";
    case ra::AdviceStatus::kNothingImproves:
      return "Safe alternatives exist, but none rolls less than the present course and speed";
    case ra::AdviceStatus::kPending:
      return "Alternatives being assessed";
    case ra::AdviceStatus::kNotNeeded:
      break;
  }
  return "No change needed: the present course and speed are clear";
}

bool can_acknowledge(const Alert& alert) {
  if (alert.priority == ra::AlertPriority::kCaution) return false;
  return alert.state == ra::AlertState::kActiveUnacknowledged ||
         alert.state == ra::AlertState::kActiveSilenced ||
         alert.state == ra::AlertState::kRectifiedUnacknowledged;
}

bool can_silence(const Alert& alert) {
  return alert.priority != ra::AlertPriority::kCaution &&
         alert.state == ra::AlertState::kActiveUnacknowledged;
}

const char* priority_key(ra::AlertPriority priority) {
  switch (priority) {
    case ra::AlertPriority::kEmergencyAlarm:
      return "emergency_alarm";
    case ra::AlertPriority::kAlarm:
      return "alarm";
    case ra::AlertPriority::kCaution:
      return "caution";
    case ra::AlertPriority::kWarning:
      break;
  }
  return "warning";
}

const char* state_key(ra::AlertState state) {
  switch (state) {
    case ra::AlertState::kActiveUnacknowledged:
      return "active_unacknowledged";
    case ra::AlertState::kActiveSilenced:
      return "active_silenced";
    case ra::AlertState::kActiveAcknowledged:
      return "active_acknowledged";
    case ra::AlertState::kActiveResponsibilityTransferred:
      return "active_responsibility_transferred";
    case ra::AlertState::kRectifiedUnacknowledged:
      return "rectified_unacknowledged";
    case ra::AlertState::kNormal:
      break;
  }
  return "normal";
}

io::JsonObject risk_json(const RollRisk& risk, TimeNs arrival_ns) {
  const ra::EvaluatedCondition& c = risk.condition;
  std::vector<io::JsonObject> exceedance;
  for (const ra::RollExceedance& e : risk.exceedance) {
    exceedance.push_back(
        io::JsonObject()
            .set("threshold_deg", sas::rad_to_deg(e.threshold_rad))
            .set("probability", e.probability)
            .set("standard_error", exceedance_standard_error(e.probability, risk.ensemble_size)));
  }
  io::JsonObject json;
  json.set("stamp_utc_ms", utc_ms(risk.stamp_ns))
      .set("arrival_utc_ms", utc_ms(arrival_ns))
      .set("evaluation_id", count(risk.evaluation_id))
      .set("heading_deg", heading_deg(c.heading_rad))
      .set("speed_kn", sas::m_s_to_kn(c.speed_m_s))
      .set("loading_name", c.loading_name)
      .set("gm_m", c.gm_m)
      .set("natural_roll_period_s", c.natural_roll_period_s)
      .set("hs_m", c.hs_m)
      .set("tp_s", c.tp_s)
      .set("wave_from_deg", heading_deg(c.wave_direction_from_rad))
      .set("relative_wave_heading_deg", sas::rad_to_deg(c.relative_wave_heading_rad))
      .set("encounter_period_s", c.encounter_period_s)
      .set("horizon_s", risk.horizon_s)
      .set("expected_max_roll_deg", sas::rad_to_deg(risk.expected_max_roll_rad))
      .set("p95_max_roll_deg", sas::rad_to_deg(risk.p95_max_roll_rad))
      .set("exceedance", exceedance)
      .set("time_to_onset_s", risk.time_to_onset_s)
      .set("screening", screening_key(risk.screening))
      .set("screening_text", bridge_display::screening_text(risk.screening))
      .set("advice", advice_key(risk.advice))
      .set("advice_text", advice_text(risk))
      .set("ensemble_size", static_cast<int>(risk.ensemble_size))
      .set("alternatives_evaluated", static_cast<int>(risk.alternatives_evaluated))
      .set("computation_time_s", risk.computation_time_s);
  if (risk.recommendation) {
    json.set("recommendation",
             io::JsonObject()
                 .set("heading_deg", heading_deg(risk.recommendation->heading_rad))
                 .set("speed_kn", sas::m_s_to_kn(risk.recommendation->speed_m_s))
                 .set("p95_max_roll_deg", sas::rad_to_deg(risk.recommendation->p95_max_roll_rad)));
  }
  return json;
}

io::JsonObject alert_json(const Alert& alert, TimeNs arrival_ns) {
  const char* category = alert.category == ra::AlertCategory::kA   ? "A"
                         : alert.category == ra::AlertCategory::kB ? "B"
                                                                   : "C";
  return io::JsonObject()
      .set("key", std::to_string(alert.id) + "." + std::to_string(alert.instance))
      .set("id", static_cast<double>(alert.id))
      .set("instance", static_cast<double>(alert.instance))
      .set("stamp_utc_ms", utc_ms(alert.stamp_ns))
      .set("arrival_utc_ms", utc_ms(arrival_ns))
      .set("priority", priority_key(alert.priority))
      .set("priority_text", bridge_display::priority_text(alert.priority))
      .set("category", category)
      .set("state", state_key(alert.state))
      .set("state_text", bridge_display::state_text(alert.state))
      .set("origin", alert.origin == ra::AlertOrigin::kRoll ? "roll" : "system")
      .set("revision", static_cast<double>(alert.revision))
      .set("escalation_count", static_cast<double>(alert.escalation_count))
      .set("last_change_utc_ms", utc_ms(alert.last_change_ns))
      .set("source", alert.source)
      .set("text", alert.text)
      .set("can_acknowledge", can_acknowledge(alert))
      .set("can_silence", can_silence(alert));
}

io::JsonObject polar_json(const PolarLookup& polar) {
  std::vector<double> speeds_kn, headings_deg, max_roll_deg, not_recommended;
  for (double speed : polar.speeds_m_s) speeds_kn.push_back(sas::m_s_to_kn(speed));
  for (double heading : polar.headings_rad) headings_deg.push_back(heading_deg(heading));
  // Row-major [speed][heading], as in PolarLookup; not_recommended as 0/1.
  for (const ra::PolarCell& cell : polar.cells) {
    max_roll_deg.push_back(sas::rad_to_deg(cell.max_roll_rad));
    not_recommended.push_back(cell.not_recommended ? 1.0 : 0.0);
  }
  return io::JsonObject()
      .set("stamp_utc_ms", utc_ms(polar.stamp_ns))
      .set("loading_name", polar.loading_name)
      .set("gm_m", polar.gm_m)
      .set("hs_m", polar.hs_m)
      .set("tp_s", polar.tp_s)
      .set("wave_from_deg", heading_deg(polar.wave_direction_from_rad))
      .set("roll_threshold_deg", sas::rad_to_deg(polar.roll_threshold_rad))
      .set("speeds_kn", speeds_kn)
      .set("headings_deg", headings_deg)
      .set("max_roll_deg", max_roll_deg)
      .set("not_recommended", not_recommended)
      .set("database_name", polar.database_name)
      .set("source_risk_evaluation_id", count(polar.source_risk_evaluation_id));
}

io::JsonObject health_json(const HealthReport& health) {
  std::vector<io::JsonObject> inputs;
  for (const ra::InputHealth& input : health.inputs) {
    // The service names a flooding input in its reason ("<topic> flooding: N samples/s").
    const bool flooding = health.state_reason.find(input.topic + " flooding") != std::string::npos;
    inputs.push_back(io::JsonObject()
                         .set("topic", input.topic)
                         .set("state", input_state_key(input.state))
                         .set("age_s", input.age_s)
                         .set("accepted", count(input.accepted))
                         .set("rejected", count(input.rejected))
                         .set("last_rejection", input.last_rejection)
                         .set("last_rejection_utc_ms", utc_ms(input.last_rejection_ns))
                         .set("deadline_misses", count(input.deadline_misses))
                         .set("flooding", flooding));
  }
  return io::JsonObject()
      .set("service", health.service)
      .set("stamp_utc_ms", utc_ms(health.stamp_ns))
      .set("state", service_state_key(health.state))
      .set("state_reason", health.state_reason)
      .set("inputs", inputs)
      .set("queue_depth", static_cast<double>(health.queue_depth))
      .set("evaluations_completed", count(health.evaluations_completed))
      .set("evaluations_failed", count(health.evaluations_failed))
      .set("deadline_misses", count(health.deadline_misses))
      .set("last_computation_time_s", health.last_computation_time_s)
      .set("worker_load", health.worker_load)
      .set("resident_memory_mb", count(health.resident_memory_bytes) / (1024.0 * 1024.0));
}

io::JsonObject trend_json(const TrendPoint& point) {
  return io::JsonObject()
      .set("stamp_utc_ms", utc_ms(point.stamp_ns))
      .set("expected_max_roll_deg", sas::rad_to_deg(point.expected_max_roll_rad))
      .set("p95_max_roll_deg", sas::rad_to_deg(point.p95_max_roll_rad));
}

}  // namespace sas::bridge_web
