// What the page receives: the roll advisor's outputs (sas/roll_advisor/outputs.h) as JSON, in
// the units of the bridge (degrees, knots, UTC milliseconds: a double holds them exactly, unlike
// nanoseconds). One file on purpose: a new message (RollRiskV2) or field is added here only.
// Keys carry their unit; a figure that is not available (NaN) is null.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sas/bridge_display/bridge_state.h"
#include "sas/io/json_object.h"

namespace sas::bridge_web {

using bridge_display::Alert;
using bridge_display::HealthReport;
using bridge_display::PolarLookup;
using bridge_display::RollRisk;
using bridge_display::TimeNs;

/// UTC [ms since 1970] of a UTC time [ns]; null (empty) for 0 = none.
std::optional<double> utc_ms(TimeNs stamp_ns);

/// One point of the trend of predicted maximum roll.
struct TrendPoint {
  TimeNs stamp_ns = 0;
  double expected_max_roll_rad = 0.0;
  double p95_max_roll_rad = 0.0;
};

/// The binomial standard error sqrt(p (1 - p) / n) of a probability `p` estimated from `n`
/// ensemble members (how far P(>x) may be off); NaN for n = 0 or p outside 0..1.
double exceedance_standard_error(double probability, unsigned ensemble_size);

/// The advice in words, e.g. "Alter course to 090 deg at 5.6 kn: p95 max roll 7.4 deg".
std::string advice_text(const RollRisk& risk);

/// True when the bridge may acknowledge `alert` (IEC 62923 / BAM): active-unacknowledged,
/// active-silenced or rectified-unacknowledged, and not a caution (cautions are not
/// acknowledged).
bool can_acknowledge(const Alert& alert);
/// True when the bridge may silence `alert`: an active-unacknowledged alarm or warning (a
/// caution has no audible signal to silence).
bool can_silence(const Alert& alert);

io::JsonObject risk_json(const RollRisk& risk, TimeNs arrival_ns);
io::JsonObject alert_json(const Alert& alert, TimeNs arrival_ns);
io::JsonObject polar_json(const PolarLookup& polar);
io::JsonObject health_json(const HealthReport& health);
io::JsonObject trend_json(const TrendPoint& point);

/// "alarm", "warning", "caution", "emergency_alarm".
const char* priority_key(roll_advisor::AlertPriority priority);
/// "active_unacknowledged", "active_silenced", "active_acknowledged",
/// "active_responsibility_transferred", "rectified_unacknowledged", "normal".
const char* state_key(roll_advisor::AlertState state);

}  // namespace sas::bridge_web
