// The version-2 outputs from and to the service's structs. RollRiskV2 (idl/roll_risk.idl,
// rt/prr/risk_v2): V1's fields, plus the stage and completeness of the evaluation, the advice
// status, the roll alert's level and rule, the forecast's start and the alternatives assessed
// so far. PolarLookupV2 (idl/polar_lookup.idl, rt/prr/polar_v2): V1 and why its database cells
// are flagged.
#pragma once

#include "polar_lookup.h"
#include "roll_risk.h"
#include "sas/roll_advisor/outputs.h"

namespace sas::roll_advisor {

/// At most 64 alternatives (the IDL bound), the nearest first; alternatives_evaluated still
/// counts them all.
sas::dds::RollRiskV2 to_dds_v2(const RollRisk& risk);
RollRisk risk_from_dds(const sas::dds::RollRiskV2& sample);

sas::dds::PolarLookupV2 to_dds_v2(const PolarLookup& polar);
PolarLookup polar_from_dds(const sas::dds::PolarLookupV2& sample);

}  // namespace sas::roll_advisor
