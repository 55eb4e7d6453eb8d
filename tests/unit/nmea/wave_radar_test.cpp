// The PWAM wave radar sentence in the field order of libs/nmea/README.md: every value, -9 as
// missing, and the rejections. Values are exact decimals (tolerance 1e-12).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "nmea_test_support.h"
#include "sas/nmea/decode.h"

namespace {

using namespace sas::nmea;
using sas::nmea::test::rejection;
using testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(NmeaPwam, AllFieldsInTheAdoptedOrder) {
  const auto decoded = decode("$PWAM,4.5,8.2,275,11.3,197,3.1,8.5,280,3.4,12.0,265*0E");
  ASSERT_TRUE(decoded);
  const auto& pwam = std::get<PwamSentence>(*decoded);
  EXPECT_DOUBLE_EQ(pwam.hs_m, 4.5);
  EXPECT_DOUBLE_EQ(pwam.tm02_s, 8.2);
  EXPECT_NEAR(pwam.peak_direction_from_rad, 275 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(pwam.tp_s, 11.3);
  EXPECT_DOUBLE_EQ(pwam.peak_wavelength_m, 197);
  EXPECT_DOUBLE_EQ(pwam.partitions[0].hs_m, 3.1);
  EXPECT_DOUBLE_EQ(pwam.partitions[0].tp_s, 8.5);
  EXPECT_NEAR(pwam.partitions[0].direction_from_rad, 280 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(pwam.partitions[1].hs_m, 3.4);
  EXPECT_DOUBLE_EQ(pwam.partitions[1].tp_s, 12.0);
  EXPECT_NEAR(pwam.partitions[1].direction_from_rad, 265 * kDeg, 1e-12);
  EXPECT_TRUE(pwam.total_complete());
  EXPECT_TRUE(pwam.partitions[0].complete());
  EXPECT_TRUE(pwam.partitions[1].complete());
}

TEST(NmeaPwam, MinusNineAndNullFieldsAreMissing) {
  const auto decoded = decode("$PWAM,4.5,8.2,275,11.3,197,-9,-9,-9,-9.0,-9,-9*20");
  ASSERT_TRUE(decoded);
  const auto& pwam = std::get<PwamSentence>(*decoded);
  EXPECT_TRUE(pwam.total_complete());
  for (const PwamPartition& partition : pwam.partitions) {
    EXPECT_TRUE(std::isnan(partition.hs_m));
    EXPECT_TRUE(std::isnan(partition.tp_s));
    EXPECT_TRUE(std::isnan(partition.direction_from_rad));
    EXPECT_FALSE(partition.complete());
  }
  const auto partial =
      std::get<PwamSentence>(*decode(frame_sentence("PWAM,-9.00,,-9,,-9,2,9,,1,14,90")));
  EXPECT_FALSE(partial.total_complete());
  EXPECT_TRUE(std::isnan(partial.tm02_s));
  EXPECT_TRUE(std::isnan(partial.peak_wavelength_m));
  EXPECT_FALSE(partial.partitions[0].complete());
  EXPECT_TRUE(partial.partitions[1].complete());
}

TEST(NmeaPwam, RejectionsNameTheField) {
  EXPECT_THAT(
      rejection([] { decode(frame_sentence("PWAM,-1,8.2,275,11.3,197,3.1,8.5,280,3.4,12.0,265")); },
                RejectionKind::kField),
      HasSubstr("NMEA PWAM field 1 (hs_m): must be in [0, 30] m or -9 (missing), got \"-1\""));
  EXPECT_THAT(
      rejection(
          [] { decode(frame_sentence("PWAM,4.5,8.2,275,11.3,197,3.1,8.5,380,3.4,12.0,265")); },
          RejectionKind::kField),
      HasSubstr("field 8 (wind_sea_direction_deg): must be in [0, 360] deg"));
  EXPECT_THAT(
      rejection([] { decode(frame_sentence("PWAM,4.5,8.2,275,11.3,197,3.1,8.5,280,3.4,abc,265")); },
                RejectionKind::kField),
      HasSubstr("field 10 (swell_tp_s): not a decimal number, got \"abc\""));
  EXPECT_THAT(
      rejection([] { decode(frame_sentence("PWAM,4.5,8.2,275,11.3,197,3.1,8.5,280,3.4,12.0")); },
                RejectionKind::kField),
      HasSubstr("NMEA PWAM: expected 11 fields, got 10"));
  // -9.5 is not the missing marker.
  EXPECT_THAT(
      rejection(
          [] { decode(frame_sentence("PWAM,4.5,-9.5,275,11.3,197,3.1,8.5,280,3.4,12.0,265")); },
          RejectionKind::kField),
      HasSubstr("field 2 (tm02_s)"));
}

}  // namespace
