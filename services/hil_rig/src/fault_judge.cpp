#include "sas/hil_rig/fault_judge.h"

#include <cmath>
#include <limits>

#include "sas/core/check.h"
#include "sas/dds_common/topics.h"

namespace sas::hil_rig {

namespace {

using roll_advisor::AlertOrigin;
using roll_advisor::AlertState;
using roll_advisor::InputHealth;
using roll_advisor::InputState;

const InputHealth* input_of(const roll_advisor::HealthReport& health, const char* topic) {
  for (const InputHealth& input : health.inputs) {
    if (input.topic == topic) return &input;
  }
  return nullptr;
}

bool contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

void detected(FaultOutcome& outcome, double t_s) {
  const double after = t_s - outcome.fault.start_s;
  if (!outcome.reported || after < outcome.detected_after_s) outcome.detected_after_s = after;
  outcome.reported = true;
}

}  // namespace

FaultJudge::FaultJudge(std::vector<Fault> schedule, double grace_s) : grace_s_(grace_s) {
  SAS_THROW_UNLESS(std::isfinite(grace_s) && grace_s >= 0.0,
                   "fault judge: grace must be >= 0 s, got ", grace_s);
  for (const Fault& fault : schedule) {
    outcomes_.push_back(
        FaultOutcome{fault, false, std::numeric_limits<double>::quiet_NaN(), "", ""});
  }
  baselines_.resize(outcomes_.size());
}

void FaultJudge::on_health(const roll_advisor::HealthReport& health, double t_s) {
  const InputHealth* nav = input_of(health, dds_common::kNavStateTopic);
  const InputHealth* spectrum = input_of(health, dds_common::kWaveSpectrumTopic);
  const InputHealth* attitude = input_of(health, dds_common::kAttitudeTopic);
  const std::string duplicates_topic =
      roll_advisor::duplicates_entry_of(dds_common::kNavStateTopic);
  const InputHealth* nav_duplicates = input_of(health, duplicates_topic.c_str());
  for (std::size_t i = 0; i < outcomes_.size(); ++i) {
    FaultOutcome& outcome = outcomes_[i];
    Baseline& baseline = baselines_[i];
    if (t_s < outcome.fault.start_s) {
      // The counts just before the fault are what it must raise.
      if (nav != nullptr) baseline = {nav->rejected, nav->deadline_misses, 0, 0};
      if (attitude != nullptr) baseline.attitude_rejected = attitude->rejected;
      if (nav_duplicates != nullptr) baseline.nav_duplicates = nav_duplicates->accepted;
      continue;
    }
    if (t_s > outcome.fault.end_s() + grace_s_ || !outcome.health_evidence.empty()) continue;
    std::string evidence;
    switch (outcome.fault.kind) {
      case FaultKind::kStaleRadar:
        if (spectrum != nullptr && spectrum->state == InputState::kStale) {
          evidence = sas::detail::concat(spectrum->topic, " stale (",
                                         std::round(spectrum->age_s * 1e3) / 1e3, " s old)");
        }
        break;
      case FaultKind::kDuplicateMessages:
        // Repeats are normal on a redundant network: counted, not rejected (issue 25).
        if (nav_duplicates != nullptr && nav_duplicates->accepted > baseline.nav_duplicates) {
          evidence = sas::detail::concat(duplicates_topic, " +",
                                         nav_duplicates->accepted - baseline.nav_duplicates);
        }
        break;
      case FaultKind::kInvalidHeading:
      case FaultKind::kOutOfOrderMessages: {
        const char* wanted =
            outcome.fault.kind == FaultKind::kInvalidHeading ? "heading_deg" : "out of order";
        if (nav != nullptr && nav->rejected > baseline.nav_rejected &&
            contains(nav->last_rejection, wanted)) {
          evidence =
              sas::detail::concat(nav->topic, " rejected +", nav->rejected - baseline.nav_rejected,
                                  ", last: ", nav->last_rejection);
        }
        break;
      }
      case FaultKind::kPublisherRestart:
        if (nav != nullptr && nav->state == InputState::kStale) {
          evidence = sas::detail::concat(nav->topic, " stale (", std::round(nav->age_s * 1e3) / 1e3,
                                         " s old)");
        } else if (nav != nullptr && nav->deadline_misses > baseline.nav_deadline_misses) {
          evidence = sas::detail::concat(nav->topic, " deadline missed +",
                                         nav->deadline_misses - baseline.nav_deadline_misses);
        }
        break;
      case FaultKind::kFrozenAttitude:
      case FaultKind::kAttitudeSpike:
      case FaultKind::kRollDrift: {
        const char* wanted = outcome.fault.kind == FaultKind::kFrozenAttitude  ? "frozen"
                             : outcome.fault.kind == FaultKind::kAttitudeSpike ? "spike"
                                                                               : "drifting offset";
        if (attitude != nullptr && attitude->rejected > baseline.attitude_rejected &&
            contains(attitude->last_rejection, wanted)) {
          evidence = sas::detail::concat(attitude->topic, " rejected +",
                                         attitude->rejected - baseline.attitude_rejected,
                                         ", last: ", attitude->last_rejection);
        }
        break;
      }
    }
    if (!evidence.empty()) {
      outcome.health_evidence = evidence;
      detected(outcome, t_s);
    }
  }
}

void FaultJudge::on_alert(const roll_advisor::Alert& alert, double t_s) {
  if (alert.origin != AlertOrigin::kSystem || alert.state == AlertState::kNormal ||
      alert.state == AlertState::kRectifiedUnacknowledged) {
    return;
  }
  for (FaultOutcome& outcome : outcomes_) {
    if (t_s < outcome.fault.start_s || t_s > outcome.fault.end_s() + grace_s_ ||
        !outcome.alert_evidence.empty()) {
      continue;
    }
    bool matches = false;
    switch (outcome.fault.kind) {
      case FaultKind::kStaleRadar:
        matches =
            contains(alert.text, dds_common::kWaveSpectrumTopic) && contains(alert.text, "stale");
        break;
      case FaultKind::kDuplicateMessages:  // no alert: counted in health only
        break;
      case FaultKind::kInvalidHeading:
      case FaultKind::kOutOfOrderMessages:
        matches =
            contains(alert.text, dds_common::kNavStateTopic) && contains(alert.text, "invalid");
        break;
      case FaultKind::kPublisherRestart:
        matches = contains(alert.text, dds_common::kNavStateTopic) && contains(alert.text, "stale");
        break;
      case FaultKind::kFrozenAttitude:
      case FaultKind::kAttitudeSpike:
      case FaultKind::kRollDrift:
        matches = contains(alert.text, dds_common::kAttitudeTopic);
        break;
    }
    if (matches) {
      outcome.alert_evidence =
          sas::detail::concat("alert ", alert.id, ".", alert.instance, ": ", alert.text);
      detected(outcome, t_s);
    }
  }
}

}  // namespace sas::hil_rig
