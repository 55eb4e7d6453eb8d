// The wave radar's proprietary PWAM sentence (summary sea state). Proprietary sentences have no
// public definition; this is the field order the project adopts (libs/nmea/README.md):
//
//   $PWAM,hs,tm02,pdir,tp,plen,hs1,tp1,dir1,hs2,tp2,dir2*hh
//
//   field  name   what                                                       unit  range
//    1     hs     significant wave height of the whole sea (Hm0)              m     0..30
//    2     tm02   mean zero-crossing period Tm02 (the "Tm2" of the radar)     s     0..40
//    3     pdir   peak direction, the waves come FROM, true                   deg   0..360
//    4     tp     peak period                                                 s     0..40
//    5     plen   peak wavelength                                             m     0..2000
//    6-8   hs1, tp1, dir1   partition 1, the wind sea: Hs, Tp, direction from  m, s, deg
//    9-11  hs2, tp2, dir2   partition 2, the swell: Hs, Tp, direction from     m, s, deg
//
// A value of -9 (written "-9", "-9.0", "-9.00", ...) or a null field means "missing" and
// becomes NaN. Any other negative value, a value outside its range or not a number is rejected
// (NmeaError kField naming the field); so is a field count other than 11.
#pragma once

#include <array>

#include "sas/nmea/sentence.h"

namespace sas::nmea {

/// The "missing" marker of PWAM fields.
inline constexpr double kPwamMissing = -9.0;

struct PwamPartition {
  double hs_m;                ///< NaN = missing
  double tp_s;                ///< NaN = missing
  double direction_from_rad;  ///< true, coming from [rad], [0, 2 pi), NaN = missing
  bool complete() const;      ///< all three given
};

struct PwamSentence {
  double hs_m;                              ///< whole sea, NaN = missing
  double tm02_s;                            ///< NaN = missing
  double peak_direction_from_rad;           ///< true, coming from [rad], NaN = missing
  double tp_s;                              ///< NaN = missing
  double peak_wavelength_m;                 ///< NaN = missing
  std::array<PwamPartition, 2> partitions;  ///< [0] wind sea, [1] swell
  bool total_complete() const;              ///< hs, tp and peak direction given
};

PwamSentence parse_pwam(const Sentence& sentence);

}  // namespace sas::nmea
