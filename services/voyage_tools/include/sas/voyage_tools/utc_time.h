// UTC times as the scripts and CSV files write them: ISO 8601 "2026-01-15T06:00:00Z", optional
// fractional seconds, always UTC ("Z").
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace sas::voyage_tools {

/// Nanoseconds since 1970-01-01T00:00:00Z of `text`. Throws sas::InputError naming `what` and
/// the text when it is not "YYYY-MM-DDTHH:MM:SS[.fraction]Z" with valid fields, or before 1970.
std::uint64_t parse_utc_ns(std::string_view text, std::string_view what);

/// "YYYY-MM-DDTHH:MM:SS.mmmZ" of `utc_ns`.
std::string format_utc(std::uint64_t utc_ns);

}  // namespace sas::voyage_tools
