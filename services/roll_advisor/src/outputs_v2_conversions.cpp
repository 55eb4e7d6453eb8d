#include "sas/roll_advisor/outputs_v2_conversions.h"

#include <algorithm>
#include <cstddef>

#include "dds_units.h"
#include "sas/core/check.h"
#include "sas/roll_advisor/conversions.h"

namespace sas::roll_advisor {

namespace sd = sas::dds;

namespace {

constexpr std::size_t kMaxAlternatives = 64;  // RollRiskV2::alternatives bound

// AdviceStatus and the V2 enum list their values in different orders.
sd::AdviceStatusV2 advice_out(AdviceStatus status) {
  switch (status) {
    case AdviceStatus::kNotNeeded:
      return sd::ADVICE_NOT_NEEDED;
    case AdviceStatus::kAdvised:
      return sd::ADVICE_ADVISED;
    case AdviceStatus::kNothingSafe:
      return sd::ADVICE_NOTHING_SAFE;
    case AdviceStatus::kNothingImproves:
      return sd::ADVICE_NOTHING_IMPROVES;
    case AdviceStatus::kPending:
      break;
  }
  return sd::ADVICE_PENDING;
}

AdviceStatus advice_in(sd::AdviceStatusV2 status) {
  switch (status) {
    case sd::ADVICE_NOT_NEEDED:
      return AdviceStatus::kNotNeeded;
    case sd::ADVICE_ADVISED:
      return AdviceStatus::kAdvised;
    case sd::ADVICE_NOTHING_SAFE:
      return AdviceStatus::kNothingSafe;
    case sd::ADVICE_NOTHING_IMPROVES:
      return AdviceStatus::kNothingImproves;
    case sd::ADVICE_PENDING:
      break;
  }
  return AdviceStatus::kPending;
}

}  // namespace

sd::RollRiskV2 to_dds_v2(const RollRisk& risk) {
  using namespace dds_units;  // NOLINT(google-build-using-namespace): the edge's units
  // V1's fields converted once, in one place.
  const sd::RollRiskV1 v1 = to_dds(risk);
  sd::RollRiskV2 out;
  out.stamp_utc_ns(v1.stamp_utc_ns());
  out.evaluation_id(risk.assessment_id);
  out.revision(risk.revision);
  out.stage(enum_cast<sd::RiskStageV2>(risk.stage));
  out.alternatives_planned(risk.alternatives_planned);
  out.alternatives_evaluated(risk.alternatives_evaluated);
  out.condition(v1.condition());
  out.horizon_s(v1.horizon_s());
  out.expected_max_roll_deg(v1.expected_max_roll_deg());
  out.p95_max_roll_deg(v1.p95_max_roll_deg());
  out.exceedance(v1.exceedance());
  out.time_to_onset_s(v1.time_to_onset_s());
  out.screening(v1.screening());
  out.advice_status(advice_out(risk.advice));
  out.recommendation_valid(v1.recommendation_valid());
  out.recommended_heading_deg(v1.recommended_heading_deg());
  out.recommended_speed_kn(v1.recommended_speed_kn());
  out.recommended_p95_max_roll_deg(v1.recommended_p95_max_roll_deg());
  out.roll_alert_level(enum_cast<sd::RollAlertLevelV2>(risk.alert_level));
  out.roll_alert_rule(enum_cast<sd::RollAlertRuleV2>(risk.alert_rule));
  out.forecast_start(risk.from_measured_roll ? sd::START_MEASURED_ROLL : sd::START_CONFIGURED_SEED);
  out.start_roll_deg(risk.from_measured_roll ? deg_out(risk.start_roll_rad) : kNaN);
  out.start_roll_rate_deg_s(risk.from_measured_roll ? deg_out(risk.start_roll_rate_rad_s) : kNaN);
  const std::size_t listed = std::min(risk.alternatives.size(), kMaxAlternatives);
  for (std::size_t i = 0; i < listed; ++i) {
    const AlternativeRisk& in = risk.alternatives[i];
    SAS_DEMAND(in.exceedance_probability.size() <= 16);
    sd::AlternativeRiskV2 alternative;
    alternative.heading_deg(angle_out(in.heading_rad));
    alternative.speed_kn(speed_out(in.speed_m_s));
    alternative.expected_max_roll_deg(deg_out(in.expected_max_roll_rad));
    alternative.p95_max_roll_deg(deg_out(in.p95_max_roll_rad));
    alternative.exceedance_probability(in.exceedance_probability);
    out.alternatives().push_back(std::move(alternative));
  }
  out.ensemble_size(v1.ensemble_size());
  out.computation_time_s(v1.computation_time_s());
  out.nav_stamp_utc_ns(v1.nav_stamp_utc_ns());
  out.spectrum_stamp_utc_ns(v1.spectrum_stamp_utc_ns());
  out.loading_stamp_utc_ns(v1.loading_stamp_utc_ns());
  return out;
}

RollRisk risk_from_dds(const sd::RollRiskV2& in) {
  using namespace dds_units;  // NOLINT(google-build-using-namespace): the edge's units
  // The fields V1 has, read as V1.
  sd::RollRiskV1 v1;
  v1.stamp_utc_ns(in.stamp_utc_ns());
  v1.condition(in.condition());
  v1.horizon_s(in.horizon_s());
  v1.expected_max_roll_deg(in.expected_max_roll_deg());
  v1.p95_max_roll_deg(in.p95_max_roll_deg());
  v1.exceedance(in.exceedance());
  v1.time_to_onset_s(in.time_to_onset_s());
  v1.screening(in.screening());
  v1.recommendation_valid(in.recommendation_valid());
  v1.recommended_heading_deg(in.recommended_heading_deg());
  v1.recommended_speed_kn(in.recommended_speed_kn());
  v1.recommended_p95_max_roll_deg(in.recommended_p95_max_roll_deg());
  v1.ensemble_size(in.ensemble_size());
  v1.alternatives_evaluated(in.alternatives_evaluated());
  v1.computation_time_s(in.computation_time_s());
  v1.nav_stamp_utc_ns(in.nav_stamp_utc_ns());
  v1.spectrum_stamp_utc_ns(in.spectrum_stamp_utc_ns());
  v1.loading_stamp_utc_ns(in.loading_stamp_utc_ns());
  RollRisk risk = risk_from_dds(v1);
  risk.evaluation_id = 0;  // V1's numbering is not carried
  risk.assessment_id = in.evaluation_id();
  risk.revision = in.revision();
  risk.stage = enum_cast<RiskStage>(in.stage());
  risk.alternatives_planned = in.alternatives_planned();
  risk.advice = advice_in(in.advice_status());
  risk.alert_level = enum_cast<RiskAlertLevel>(in.roll_alert_level());
  risk.alert_rule = enum_cast<RiskAlertRule>(in.roll_alert_rule());
  risk.from_measured_roll = in.forecast_start() == sd::START_MEASURED_ROLL;
  risk.start_roll_rad = sas::deg_to_rad(in.start_roll_deg());
  risk.start_roll_rate_rad_s = sas::deg_to_rad(in.start_roll_rate_deg_s());
  for (const sd::AlternativeRiskV2& a : in.alternatives()) {
    risk.alternatives.push_back({angle_in(a.heading_deg()), speed_in(a.speed_kn()),
                                 sas::deg_to_rad(a.expected_max_roll_deg()),
                                 sas::deg_to_rad(a.p95_max_roll_deg()),
                                 a.exceedance_probability()});
  }
  return risk;
}

sd::PolarLookupV2 to_dds_v2(const PolarLookup& polar) {
  sd::PolarLookupV2 out;
  out.lookup(to_dds(polar));
  out.database_reason(polar.database_reason);
  return out;
}

PolarLookup polar_from_dds(const sd::PolarLookupV2& in) {
  PolarLookup polar = polar_from_dds(in.lookup());
  polar.database_reason = in.database_reason();
  return polar;
}

}  // namespace sas::roll_advisor
