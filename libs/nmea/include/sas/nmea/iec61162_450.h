// IEC 61162-450 datagrams (NMEA 0183 over UDP) and NMEA 0183 4.x TAG blocks.
//
// A datagram is the 6-byte header "UdPbC\0" and then lines, each a TAG block and a sentence,
// each ended by CR LF:
//   UdPbC\0\s:GP0001,n:123*hh\$GPVTG,...*hh<CR><LF>\s:HE0001,n:124*hh\$HEHDT,...*hh<CR><LF>
// A TAG block is '\', comma-separated parameters "c:value", '*hh' and '\'; hh is the XOR of the
// characters between the opening '\' and '*'. Parameters: s source identifier (talker and
// instance, e.g. "GP0001"), n line count 1..999, c UNIX time [s] (13 digits are read as ms, as
// some equipment sends), d destination, g sentence grouping "x-y-id", r relative time, t text.
// IEC 61162-450 requires s and n on every line of a datagram. Other header types ("RaUdP" binary
// image, "RrUdP" retransmittable) are rejected as unsupported.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sas::nmea {

/// The header of a sentence datagram.
inline constexpr std::string_view kSentenceDatagramHeader{"UdPbC\0", 6};

struct TagBlock {
  bool present = false;
  std::string source;                         ///< s: e.g. "GP0001", "" if absent
  std::optional<std::uint32_t> line_count;    ///< n: 1..999
  std::optional<std::int64_t> unix_time_ms;   ///< c: [ms since 1970]
  std::string destination;                    ///< d:
  std::string grouping;                       ///< g:
  std::optional<std::int64_t> relative_time;  ///< r:
  std::string text;                           ///< t:
};

struct TaggedLine {
  TagBlock tag;
  std::string sentence;  ///< the sentence after the TAG block, without CR LF
};

/// The lines of a sentence datagram (header checked, split at CR LF; a last line without CR LF
/// is kept; empty lines dropped). Throws NmeaError kFraming when the header is not
/// "UdPbC\0" (naming what it is), kUnsupported for the other 450 headers.
std::vector<std::string_view> split_datagram(std::string_view datagram);

/// A line's TAG block (if any) checked and parsed, and the sentence after it. With
/// `require_450_tags` the block and its s: and n: parameters are required. Throws NmeaError:
/// kFraming (no closing '\', malformed parameter), kChecksum (missing or wrong *hh), kField
/// (a bad value: "TAG block n: must be 1..999, got \"0\"").
TaggedLine parse_tagged_line(std::string_view line, bool require_450_tags);

/// A datagram line ("\s:SSnnnn,n:N*hh\" + sentence + CR LF) for tests and simulators.
std::string tagged_line(std::string_view source, std::uint32_t line_count,
                        std::string_view sentence);

}  // namespace sas::nmea
