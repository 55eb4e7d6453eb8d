#include "sas/nmea/talkers.h"

#include <algorithm>
#include <array>

namespace sas::nmea {

namespace {

// Sorted, for a binary search. U0..U9 (user configured) are handled apart.
constexpr std::array<std::string_view, 86> kTalkers = {
    "AB", "AD", "AG", "AI", "AN", "AP", "AR", "AS", "AT", "AU", "AX", "BD", "BI", "BN", "CA",
    "CD", "CR", "CS", "CT", "CV", "CX", "DE", "DF", "DU", "EC", "EI", "EP", "ER", "FD", "FE",
    "FR", "FS", "GA", "GB", "GI", "GL", "GN", "GP", "GQ", "HC", "HD", "HE", "HF", "HN", "HS",
    "II", "IN", "JA", "JB", "JC", "JD", "JE", "JF", "JG", "JH", "JI", "LC", "NL", "NV", "NW",
    "QZ", "RA", "RB", "RC", "RI", "SA", "SD", "SG", "SI", "SN", "SS", "TC", "TI", "UP", "VA",
    "VD", "VM", "VR", "VS", "VW", "WD", "WI", "WL", "YX", "ZA", "ZC"};

}  // namespace

bool is_known_talker(std::string_view talker) {
  if (talker.size() != 2) return false;
  if (talker[0] == 'U' && talker[1] >= '0' && talker[1] <= '9') return true;
  return std::binary_search(kTalkers.begin(), kTalkers.end(), talker);
}

}  // namespace sas::nmea
