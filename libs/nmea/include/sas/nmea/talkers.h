// Talker identifiers of IEC 61162-1 / NMEA 0183 (the two letters after '$'). The table is the
// standard's list as of NMEA 0183 4.10, written from memory of the published table; a talker
// missing from it is rejected by parse_sentence, so an addition is a one-line change.
#pragma once

#include <string_view>

namespace sas::nmea {

/// True if `talker` is two characters and one of the standard talker identifiers
/// (e.g. "HE" north-seeking gyro, "GP" GPS, "VW" mechanical speed log, "II" integrated
/// instrumentation, "U0".."U9" user-configured).
bool is_known_talker(std::string_view talker);

}  // namespace sas::nmea
