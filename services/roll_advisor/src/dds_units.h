// Units and enums at the DDS edge, shared by the conversion files: degrees and knots in the
// messages, radians and m/s inside; NaN stays NaN.
#pragma once

#include <cmath>
#include <cstdint>

#include "sas/core/constants.h"
#include "sas/core/units.h"
#include "sas/roll_advisor/clock.h"

namespace sas::roll_advisor::dds_units {

// Degrees from a message (0..360, 360 = 0) to radians in [0, 2 pi).
inline double angle_in(double angle_deg) { return sas::wrap_to_two_pi(sas::deg_to_rad(angle_deg)); }
inline double angle_out(double angle_rad) {
  return std::isnan(angle_rad) ? kNaN : sas::rad_to_deg(sas::wrap_to_two_pi(angle_rad));
}
inline double speed_in(double speed_kn) {
  return std::isnan(speed_kn) ? kNaN : sas::kn_to_m_s(speed_kn);
}
inline double speed_out(double speed_m_s) {
  return std::isnan(speed_m_s) ? kNaN : sas::m_s_to_kn(speed_m_s);
}
inline double deg_out(double angle_rad) { return sas::rad_to_deg(angle_rad); }
inline TimeNs stamp_in(unsigned long long stamp) { return static_cast<TimeNs>(stamp); }
inline unsigned long long stamp_out(TimeNs stamp) {
  return stamp < 0 ? 0ULL : static_cast<unsigned long long>(stamp);
}
template <typename To, typename From>
To enum_cast(From value) {
  return static_cast<To>(static_cast<std::uint32_t>(value));
}

}  // namespace sas::roll_advisor::dds_units
