// Merging heading and speed sentences of several sensors into one navigation state: the newest
// fresh valid reading wins, an invalid status from the only fresh source makes the quantity
// invalid, silence beyond stale_after_s makes it stale, and all stale gives nothing to publish.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sas/core/check.h"
#include "sas/nmea/decode.h"
#include "sas/nmea/nav_merger.h"

namespace {

using namespace sas::nmea;

constexpr double kKn = 1852.0 / 3600.0;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr TimeNs kT0 = 1'700'000'000'000'000'000;
constexpr TimeNs kMs = 1'000'000;

void feed(NavMerger& merger, const std::string& body, TimeNs time) {
  const Sentence sentence = parse_sentence(frame_sentence(body));
  merger.add(*decode(sentence), sentence.address(), time);
}

TEST(NmeaNavMerger, HeadingAndSpeedsFromThreeSentencesMakeOneState) {
  NavMerger merger;
  EXPECT_FALSE(merger.has_news());
  EXPECT_FALSE(merger.take(kT0));
  feed(merger, "HEHDT,123.4,T", kT0);
  feed(merger, "VWVBW,12.3,0.4,A,12.1,0.5,A", kT0 + 10 * kMs);
  feed(merger, "GPVTG,120.0,T,,M,11.8,N,,K,A", kT0 + 20 * kMs);
  EXPECT_TRUE(merger.has_news());
  const auto nav = merger.take(kT0 + 30 * kMs);
  ASSERT_TRUE(nav);
  EXPECT_FALSE(merger.has_news());
  EXPECT_TRUE(nav->heading_valid);
  EXPECT_NEAR(nav->heading_rad, 123.4 * kDeg, 1e-12);
  EXPECT_TRUE(nav->speed_through_water_valid);
  EXPECT_NEAR(nav->speed_through_water_m_s, 12.3 * kKn, 1e-12);
  EXPECT_TRUE(nav->over_ground_valid);
  EXPECT_NEAR(nav->speed_over_ground_m_s, 11.8 * kKn, 1e-12);
  EXPECT_NEAR(nav->course_over_ground_rad, 120.0 * kDeg, 1e-12);
  EXPECT_EQ(nav->stamp_ns, kT0 + 20 * kMs);
  EXPECT_EQ(nav->source, "HEHDT+VWVBW+GPVTG");
}

TEST(NmeaNavMerger, StatusFieldsMakeQuantitiesInvalid) {
  NavMerger merger;
  feed(merger, "HETHS,123.4,V", kT0);
  feed(merger, "VWVBW,12.3,0.4,V,12.1,0.5,A", kT0);
  feed(merger, "GPVTG,120.0,T,,M,11.8,N,,K,N", kT0);
  const auto nav = merger.take(kT0);
  ASSERT_TRUE(nav);
  EXPECT_FALSE(nav->heading_valid);
  EXPECT_TRUE(std::isnan(nav->heading_rad));
  EXPECT_FALSE(nav->speed_through_water_valid);
  EXPECT_FALSE(nav->over_ground_valid);
  EXPECT_EQ(nav->source, "HETHS+VWVBW+GPVTG");
  // Astern through the water is not a NavStateV1 speed; VHW without a speed neither.
  feed(merger, "VWVBW,-2.0,0.4,A,12.1,0.5,A", kT0 + kMs);
  EXPECT_FALSE(merger.take(kT0 + kMs)->speed_through_water_valid);
  feed(merger, "VWVHW,,T,,M,,N,,K", kT0 + 2 * kMs);
  EXPECT_FALSE(merger.take(kT0 + 2 * kMs)->speed_through_water_valid);
}

TEST(NmeaNavMerger, AFreshValidSourceBeatsAnInvalidOneAndStaleSourcesDropOut) {
  NavMerger merger(NavMergerSettings{.stale_after_s = 1.0});
  feed(merger, "HEHDT,100.0,T", kT0);
  feed(merger, "GPTHS,102.0,V", kT0 + 100 * kMs);  // newer, but not valid
  auto nav = merger.take(kT0 + 200 * kMs);
  ASSERT_TRUE(nav);
  EXPECT_TRUE(nav->heading_valid);
  EXPECT_NEAR(nav->heading_rad, 100.0 * kDeg, 1e-12);
  EXPECT_EQ(nav->source, "HEHDT");
  // The newest valid one of two valid sources.
  feed(merger, "GPTHS,102.0,A", kT0 + 300 * kMs);
  EXPECT_NEAR(merger.take(kT0 + 300 * kMs)->heading_rad, 102.0 * kDeg, 1e-12);
  // 1.2 s after HEHDT and 0.9 s after GPTHS: only GPTHS is fresh.
  nav = merger.take(kT0 + 1200 * kMs);
  ASSERT_TRUE(nav);
  EXPECT_EQ(nav->source, "GPTHS");
  // When the gyro's last word is "not valid" and the other source is stale: invalid.
  feed(merger, "HEHDT,,T", kT0 + 1250 * kMs);
  nav = merger.take(kT0 + 1400 * kMs);
  ASSERT_TRUE(nav);
  EXPECT_FALSE(nav->heading_valid);
  EXPECT_EQ(nav->source, "HEHDT");
  // Everything silent for more than 1 s: nothing to publish.
  EXPECT_FALSE(merger.take(kT0 + 2300 * kMs));
}

TEST(NmeaNavMerger, WaveRadarCarriesNoNavigationAndManySourcesStayBounded) {
  NavMerger merger;
  const Sentence pwam =
      parse_sentence(frame_sentence("PWAM,4.5,8.2,275,11.3,197,-9,-9,-9,-9,-9,-9"));
  EXPECT_FALSE(merger.add(*decode(pwam), "PWAM", kT0));
  EXPECT_FALSE(merger.has_news());
  // 40 sources: the newest is used, memory stays bounded (checked by the newest winning).
  for (int i = 0; i < 40; ++i) {
    std::string source = "S";
    source += std::to_string(i);
    merger.add(HdtSentence{static_cast<double>(i) * 0.01}, source, kT0 + i);
  }
  const auto nav = merger.take(kT0 + 40);
  ASSERT_TRUE(nav);
  EXPECT_EQ(nav->source, "S39");
  EXPECT_THROW(NavMerger(NavMergerSettings{.stale_after_s = 0.0}), sas::InputError);
}

}  // namespace
