// NMEA 0183 (IEC 61162-1) sentence framing:
//   $TTFFF,f1,f2,...*hh<CR><LF>     talker TT (2 letters), formatter FFF (3 letters)
//   $PMMM...,f1,...*hh<CR><LF>      proprietary: "P" then the manufacturer's mnemonic
// The checksum hh (two hex digits, either case) is the XOR of every character between '$' (or
// '!') and '*'; it is required. At most 82 characters from '$' to <LF> inclusive. Characters are
// printable ASCII; the reserved '$' '!' '*' '\' and <CR> <LF> may not appear inside. CR LF is
// optional at the end (a serial reader or a datagram splitter may have taken it off); a lone CR
// or LF is accepted as the end too. Query sentences (a 'Q' formatter "TTLLQ") are framed but
// decoded by nobody.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sas::nmea {

/// Maximum sentence length, '$' to <LF> inclusive (IEC 61162-1).
inline constexpr std::size_t kMaxSentenceLength = 82;

struct Sentence {
  char start = '$';  ///< '$' (parametric) or '!' (encapsulated, e.g. AIS)
  bool proprietary = false;
  std::string talker;     ///< e.g. "HE", "GP"; empty for a proprietary sentence
  std::string formatter;  ///< e.g. "HDT"; for a proprietary sentence the whole address, "PWAM"
  std::vector<std::string> fields;  ///< the comma-separated data fields after the address

  /// "HEHDT", or "PWAM" for a proprietary sentence.
  std::string address() const { return talker + formatter; }
};

/// XOR of the bytes of `text` (the part between '$' and '*').
std::uint8_t nmea_checksum(std::string_view text);

/// `body` (without '$' and '*hh') framed as "$body*HH" (upper-case hex, no CR LF): for tests
/// and simulators.
std::string frame_sentence(std::string_view body, char start = '$');

/// Parses and checks one sentence (see the file comment). The talker of a standard sentence must
/// be a known one (talkers.h). Throws NmeaError naming the sentence and what is wrong:
/// kFraming, kChecksum ("HEHDT: checksum *3A does not match the computed *2B"), kTalker.
Sentence parse_sentence(std::string_view text);

}  // namespace sas::nmea
