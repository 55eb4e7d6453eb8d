// ISO 8601 UTC times against epoch seconds computed independently (Python's calendar.timegm).
#include <gtest/gtest.h>

#include "sas/core/check.h"
#include "sas/voyage_tools/utc_time.h"

namespace {

using sas::voyage_tools::format_utc;
using sas::voyage_tools::parse_utc_ns;

TEST(UtcTime, ParsesAndFormats) {
  // calendar.timegm((2026, 1, 15, 6, 0, 0)) = 1768456800.
  EXPECT_EQ(parse_utc_ns("2026-01-15T06:00:00Z", "t"), 1768456800ULL * 1000000000ULL);
  EXPECT_EQ(parse_utc_ns("2024-02-29T23:59:59.25Z", "t"),
            1709251199ULL * 1000000000ULL + 250000000ULL);
  EXPECT_EQ(format_utc(1768456800ULL * 1000000000ULL + 5000000ULL), "2026-01-15T06:00:00.005Z");
}

TEST(UtcTime, RejectsWhatIsNotAUtcTime) {
  for (const char* bad :
       {"2026-02-30T00:00:00Z", "2026-01-15T06:00:00", "2026-01-15 06:00Z", "1969-12-31T23:59:59Z",
        "2026-13-01T00:00:00Z", "2026-01-15T06:00:00.Z"}) {
    try {
      parse_utc_ns(bad, "script: start_utc");
      ADD_FAILURE() << bad;
    } catch (const sas::InputError& error) {
      EXPECT_NE(std::string(error.what()).find(std::string("script: start_utc: \"") + bad),
                std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
