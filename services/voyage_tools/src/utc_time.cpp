#include "sas/voyage_tools/utc_time.h"

#include <cctype>
#include <cstdio>
#include <ctime>

#include "sas/core/check.h"

namespace sas::voyage_tools {

namespace {

// Reads `count` digits at `pos`; false if any is not a digit.
bool digits(std::string_view text, std::size_t pos, std::size_t count, int& value) {
  if (pos + count > text.size()) return false;
  value = 0;
  for (std::size_t i = pos; i < pos + count; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) return false;
    value = value * 10 + (text[i] - '0');
  }
  return true;
}

}  // namespace

std::uint64_t parse_utc_ns(std::string_view text, std::string_view what) {
  auto fail = [&] {
    throw InputError(
        detail::concat(what, ": \"", text, "\" is not a UTC time YYYY-MM-DDTHH:MM:SS[.fraction]Z"));
  };
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  if (!digits(text, 0, 4, year) || text.size() < 20 || text[4] != '-' ||
      !digits(text, 5, 2, month) || text[7] != '-' || !digits(text, 8, 2, day) ||
      (text[10] != 'T' && text[10] != ' ') || !digits(text, 11, 2, hour) || text[13] != ':' ||
      !digits(text, 14, 2, minute) || text[16] != ':' || !digits(text, 17, 2, second))
    fail();
  std::size_t pos = 19;
  std::uint64_t fraction_ns = 0;
  if (text[pos] == '.') {
    std::uint64_t scale = 100000000;
    ++pos;
    const std::size_t first = pos;
    while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) {
      fraction_ns += static_cast<std::uint64_t>(text[pos] - '0') * scale;
      scale /= 10;
      ++pos;
    }
    if (pos == first) fail();
  }
  if (pos + 1 != text.size() || text[pos] != 'Z') fail();
  if (year < 1970 || month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 ||
      second > 60)
    fail();
  std::tm fields{};
  fields.tm_year = year - 1900;
  fields.tm_mon = month - 1;
  fields.tm_mday = day;
  fields.tm_hour = hour;
  fields.tm_min = minute;
  fields.tm_sec = second;
  const std::time_t seconds = timegm(&fields);
  // timegm normalises 31 February into March: refuse dates that moved.
  if (seconds < 0 || fields.tm_mday != day || fields.tm_mon != month - 1) fail();
  return static_cast<std::uint64_t>(seconds) * 1000000000ULL + fraction_ns;
}

std::string format_utc(std::uint64_t utc_ns) {
  const auto seconds = static_cast<std::time_t>(utc_ns / 1000000000ULL);
  const auto millis = static_cast<int>((utc_ns % 1000000000ULL) / 1000000ULL);
  std::tm fields{};
  gmtime_r(&seconds, &fields);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", fields.tm_year + 1900,
                fields.tm_mon + 1, fields.tm_mday, fields.tm_hour, fields.tm_min, fields.tm_sec,
                millis);
  return text;
}

}  // namespace sas::voyage_tools
