// RollRiskV2 (idl/roll_risk.idl, rt/prr/risk_v2) from and to the service's RollRisk: V1's
// fields, plus the stage and completeness of the evaluation, the advice status, the roll
// alert's level and rule, the forecast's start and the alternatives assessed so far.
#pragma once

#include "roll_risk.h"
#include "sas/roll_advisor/outputs.h"

namespace sas::roll_advisor {

/// At most 64 alternatives (the IDL bound), the nearest first; alternatives_evaluated still
/// counts them all.
sas::dds::RollRiskV2 to_dds_v2(const RollRisk& risk);
RollRisk risk_from_dds(const sas::dds::RollRiskV2& sample);

}  // namespace sas::roll_advisor
