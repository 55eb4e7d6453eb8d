// Speed sentences (IEC 61162-1), decoded into SI: speeds [m/s] (from knots, or from km/h when
// the knots field is null), angles true or magnetic [rad] in [0, 2 pi); NaN marks a null field.
//   VTG  $--VTG,x.x,T,x.x,M,x.x,N,x.x,K,a*hh    over ground: course true, course magnetic,
//        speed [kn], speed [km/h], mode A autonomous / D differential / P precise (valid),
//        E estimated, M manual, S simulator, N not valid (invalid). The 8-field form of
//        NMEA 0183 before 2.3 has no mode: valid when speed and course are given.
//   VBW  $--VBW,x.x,x.x,A,x.x,x.x,A[,x.x,A,x.x,A]*hh   dual ground/water speed [kn]:
//        longitudinal (+ ahead) and transverse (+ to starboard) water speed, status A valid /
//        V invalid; the same over ground with its status; optionally the stern transverse water
//        and ground speeds with their statuses (NMEA 0183 3.0).
//   VHW  $--VHW,x.x,T,x.x,M,x.x,N,x.x,K*hh    water speed and heading: heading true, heading
//        magnetic, speed [kn], speed [km/h]. VHW has no status field: the speed is valid when
//        given.
// Plausibility ranges (rejections naming the field): |speed| <= 100 kn, angles [0, 360] deg.
#pragma once

#include "sas/nmea/sentence.h"

namespace sas::nmea {

/// Largest speed magnitude accepted in a speed field [kn].
inline constexpr double kMaxSpeedKn = 100.0;

struct VtgSentence {
  double course_true_rad;      ///< over ground, true [rad], NaN = null
  double course_magnetic_rad;  ///< over ground, magnetic [rad], NaN = null
  double speed_m_s;            ///< over ground [m/s], >= 0, NaN = null
  char mode;                   ///< A D P E M S N, or '\0' for the 8-field form
  bool valid() const;          ///< mode valid (or absent) and speed and true course given
};

struct VbwSentence {
  double water_longitudinal_m_s;  ///< through water, + ahead [m/s], NaN = null
  double water_transverse_m_s;    ///< through water, + to starboard [m/s], NaN = null
  bool water_status_valid;        ///< status 'A'
  double ground_longitudinal_m_s;
  double ground_transverse_m_s;
  bool ground_status_valid;
  double stern_water_transverse_m_s;   ///< NaN when null or absent
  bool stern_water_status_valid;       ///< false when absent
  double stern_ground_transverse_m_s;  ///< NaN when null or absent
  bool stern_ground_status_valid;      ///< false when absent
  bool water_valid() const;            ///< status A and longitudinal water speed given
  bool ground_valid() const;           ///< status A and longitudinal ground speed given
};

struct VhwSentence {
  double heading_true_rad;      ///< NaN = null
  double heading_magnetic_rad;  ///< NaN = null
  double speed_m_s;             ///< through water [m/s], NaN = null
  bool valid() const;           ///< speed given
};

VtgSentence parse_vtg(const Sentence& sentence);
VbwSentence parse_vbw(const Sentence& sentence);
VhwSentence parse_vhw(const Sentence& sentence);

}  // namespace sas::nmea
