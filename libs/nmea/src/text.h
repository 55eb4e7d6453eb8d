// Small helpers shared by the parsers: printable rendering of untrusted text for messages,
// hexadecimal digits, and throwing an NmeaError from streamed parts.
#pragma once

#include <string>
#include <string_view>

#include "sas/nmea/nmea_error.h"

namespace sas::nmea::detail {

/// `text` quoted, with non-printable bytes as \xHH and at most `limit` characters shown.
std::string quoted(std::string_view text, std::size_t limit = 40);

/// Two upper-case hex digits.
std::string hex_byte(unsigned value);

/// 0..15 for a hex digit (either case), -1 otherwise.
int hex_value(char c);

template <typename... Parts>
[[noreturn]] void reject(RejectionKind kind, const Parts&... parts) {
  throw NmeaError(kind, sas::detail::concat(parts...));
}

}  // namespace sas::nmea::detail
