// The drifting-roll-offset watch (issue 24's drifting roll offset) against what a ship does and
// what a drift does, sampled at 10 Hz:
//  - a ship rolling 15 deg at 22 s about a 1 deg heel, a parametric roll growing from 1 to
//    20 deg, and a heel that changes by 2 deg over 5 minutes (wind, ballast) are never flagged
//    (the two-minute means differ by at most A T / (pi W) per window: 0.9 deg for 15 deg);
//  - a drift of 0.2 deg/s starting under a 10 deg roll is flagged once the recent mean has
//    moved 3 deg: for a ramp r the recent 120 s mean rises r tau^2 / (2 W), so after
//    tau = sqrt(2 W 3 / r) = 60 s; the oscillation's share of the means (up to +-0.6 deg for
//    10 deg) moves it within 50-72 s, asserted as 45-80 s.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "sas/core/constants.h"
#include "sas/core/units.h"
#include "sas/roll_advisor/attitude_monitor.h"
#include "sas/roll_advisor/roll_offset_watch.h"

namespace {

using namespace sas::roll_advisor;

constexpr TimeNs kStart = 1'797'163'200'000'000'000LL;
const double kOmega = 2.0 * sas::kPi / 22.0;

// The first time [s] the watch flags the roll, NaN when it never does.
double first_flag(const std::function<double(double)>& roll_deg, double until_s) {
  RollOffsetWatch watch;
  for (int i = 0; i <= static_cast<int>(until_s * 10.0); ++i) {
    const double t = 0.1 * i;
    if (!watch.add(kStart + static_cast<TimeNs>(t * 1e9), roll_deg(t)).empty()) return t;
  }
  return sas::kNaN;
}

TEST(RollOffsetWatch, WhatAShipDoesIsNeverADrift) {
  EXPECT_TRUE(
      std::isnan(first_flag([](double t) { return 1.0 + 15.0 * std::sin(kOmega * t); }, 900.0)));
  EXPECT_TRUE(std::isnan(first_flag(
      [](double t) { return (1.0 + 19.0 * std::min(1.0, t / 600.0)) * std::sin(kOmega * t); },
      900.0)));
  EXPECT_TRUE(std::isnan(first_flag(
      [](double t) { return 2.0 * std::min(1.0, t / 300.0) + 5.0 * std::sin(kOmega * t); },
      900.0)));
}

TEST(RollOffsetWatch, ADriftIsFlaggedOnceTheMeanHasMoved3Deg) {
  const double flagged = first_flag(
      [](double t) { return 10.0 * std::sin(kOmega * t) + 0.2 * std::max(0.0, t - 300.0); }, 600.0);
  std::printf("a 0.2 deg/s drift from 300 s flagged at %.1f s\n", flagged);
  ASSERT_FALSE(std::isnan(flagged));
  EXPECT_GE(flagged - 300.0, 45.0);
  EXPECT_LE(flagged - 300.0, 80.0);
  RollOffsetWatch watch;
  std::string why;
  for (int i = 0; i <= 4000 && why.empty(); ++i)
    why = watch.add(kStart + i * 100'000'000LL, 0.2 * std::max(0.0, 0.1 * i - 300.0));
  EXPECT_NE(why.find("a drifting offset"), std::string::npos) << why;
}

TEST(RollOffsetWatch, TheAttitudeMonitorRefusesTheDriftingSamplesAndSaysWhy) {
  AttitudeMonitor monitor;
  std::string last;
  for (int i = 0; i <= 4000; ++i) {
    const double t = 0.1 * i;
    sas::dds::AttitudeV1 s;
    const TimeNs stamp = kStart + i * 100'000'000LL;
    s.stamp_utc_ns(static_cast<unsigned long long>(stamp));
    s.receive_utc_ns(static_cast<unsigned long long>(stamp));
    s.source("mru1");
    s.roll_deg(5.0 * std::sin(kOmega * t) + 0.2 * std::max(0.0, t - 300.0));
    s.pitch_deg(std::sin(2.0 * kOmega * t));
    s.heave_m(sas::kNaN);
    s.roll_rate_deg_s(sas::kNaN);
    s.pitch_rate_deg_s(sas::kNaN);
    s.roll_sigma_deg(sas::kNaN);
    s.valid(true);
    const std::string rejection = monitor.add(s, stamp).rejection;
    if (!rejection.empty()) last = rejection;
    if (t < 300.0) {
      ASSERT_TRUE(rejection.empty()) << t << ": " << rejection;
    }
  }
  const InputHealth health = monitor.health(kStart + 4000 * 100'000'000LL);
  EXPECT_GT(health.rejected, 0U);
  EXPECT_NE(health.last_rejection.find("rt/nav/attitude: mean roll_deg moved from"),
            std::string::npos)
      << health.last_rejection;
}

}  // namespace
