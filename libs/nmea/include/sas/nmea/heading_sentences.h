// Heading sentences (IEC 61162-1), decoded into SI. Angles are true, clockwise from north, in
// [0, 2 pi) rad; NaN marks a null (empty) field.
//   HDT  $--HDT,x.x,T*hh     heading true [deg], 'T'. No status field: a null heading is the
//                            sensor's way of saying "no valid heading".
//   THS  $--THS,x.x,a*hh     heading true [deg], mode indicator: A autonomous, E estimated
//                            (dead reckoning), M manual input, S simulator, V data not valid.
//                            Only A is a valid heading for the bridge.
// Every parser throws NmeaError (kField) naming the sentence, field and value: a wrong field
// count, a heading that is not a number or not in [0, 360] deg, a wrong unit letter, an unknown
// mode; kUnsupported if the sentence is another formatter.
#pragma once

#include "sas/nmea/sentence.h"

namespace sas::nmea {

struct HdtSentence {
  double heading_rad;  ///< true [rad], [0, 2 pi), NaN = null
  bool valid() const;  ///< heading given
};

struct ThsSentence {
  double heading_rad;  ///< true [rad], [0, 2 pi), NaN = null
  char mode;           ///< 'A', 'E', 'M', 'S' or 'V'
  bool valid() const;  ///< mode A and heading given
};

HdtSentence parse_hdt(const Sentence& sentence);
ThsSentence parse_ths(const Sentence& sentence);

}  // namespace sas::nmea
