// A voyage's measured motions (issue 24): a motion record becomes rt/nav/attitude at its own
// rate from the script's offset, cut at the voyage's end; the added sensor noise has the
// standard deviation asked for (0.02 deg, an MRU's; the sample standard deviation of 3 000
// draws is within 5 % of it at better than 99.9 % confidence: its relative standard error is
// 1 / sqrt(2 n) = 1.3 %); a record sampled outside 10-50 Hz, or with an angle outside the
// topic's ranges, is an error naming the row and the value.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "attitude.h"
#include "sas/core/check.h"
#include "sas/voyage_tools/cdr_codec.h"
#include "sas/voyage_tools/voyage_generator.h"
#include "voyage_test_support.h"

namespace {

namespace fs = std::filesystem;
namespace vt = sas::voyage_tools;

// A record of `rows` rows `step_s` apart: roll 5 sin(0.3 t), pitch 1 sin(0.6 t), heave 0.
fs::path write_record(const std::string& name, int rows, double step_s, double roll_scale = 5.0) {
  const fs::path path = fs::temp_directory_path() / (name + std::to_string(::getpid()) + ".csv");
  std::ofstream out(path);
  out << "# a motion record\ntime_s,surge_m,roll_deg,pitch_deg,heave_m\n";
  for (int i = 0; i < rows; ++i) {
    const double t = i * step_s;
    out << t << ",0," << roll_scale * std::sin(0.3 * t) << ',' << std::sin(0.6 * t) << ",0\n";
  }
  return path;
}

std::string with_attitude(const fs::path& record, double start_s, double noise_deg) {
  return std::string(vt::test::kSmallVoyage) + "attitude { record_csv: \"" + record.string() +
         "\" start_s: " + std::to_string(start_s) +
         " roll_noise_deg: " + std::to_string(noise_deg) +
         " pitch_noise_deg: " + std::to_string(noise_deg) + " noise_seed: 7 sensor: \"mru1\" }\n";
}

TEST(VoyageAttitude, TheRecordIsPublishedAtItsRateFromItsOffsetUntilTheVoyageEnds) {
  // 10 Hz for 1000 s from 100 s into a 600 s voyage: 100..600 s, 5001 samples.
  const fs::path record = write_record("attitude_record", 10001, 0.1);
  const vt::VoyageScript script = vt::parse_voyage_script(with_attitude(record, 100.0, 0.0), "v");
  const std::vector<vt::TimedSample> samples = vt::render_voyage(script);
  const std::uint64_t start = 1768456800ULL * 1000000000ULL;
  int count = 0;
  for (const vt::TimedSample& sample : samples) {
    if (sample.topic != "rt/nav/attitude") continue;
    const auto a = vt::decode<sas::dds::AttitudeV1>(sample);
    const double t = 1e-9 * static_cast<double>(a.stamp_utc_ns() - start);
    const double record_t = t - 100.0;
    EXPECT_NEAR(a.roll_deg(), 5.0 * std::sin(0.3 * record_t), 1e-4);
    EXPECT_NEAR(a.pitch_deg(), std::sin(0.6 * record_t), 1e-4);
    EXPECT_EQ(a.source(), "voyage:small:mru1");
    EXPECT_TRUE(a.valid());
    EXPECT_TRUE(std::isnan(a.roll_sigma_deg()));  // no noise given
    if (count == 0) {
      EXPECT_NEAR(t, 100.0, 1e-6);
    }
    ++count;
  }
  EXPECT_EQ(count, 5001);
  fs::remove(record);
}

TEST(VoyageAttitude, TheSensorNoiseHasTheStandardDeviationAskedFor) {
  const fs::path record = write_record("attitude_flat", 3000, 0.1, 0.0);  // roll 0
  const vt::VoyageScript script = vt::parse_voyage_script(with_attitude(record, 0.0, 0.02), "v");
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (const vt::TimedSample& sample : vt::render_voyage(script)) {
    if (sample.topic != "rt/nav/attitude") continue;
    const auto a = vt::decode<sas::dds::AttitudeV1>(sample);
    sum += a.roll_deg();
    sum2 += a.roll_deg() * a.roll_deg();
    ++n;
    EXPECT_DOUBLE_EQ(a.roll_sigma_deg(), 0.02);
  }
  ASSERT_EQ(n, 3000);
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  std::printf("noise: mean %.5f deg, sd %.5f deg (asked 0.02)\n", mean, sd);
  EXPECT_NEAR(sd, 0.02, 0.05 * 0.02);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.02 / std::sqrt(n));
  fs::remove(record);
}

TEST(VoyageAttitude, ARecordOutsideASensorsRatesOrRangesIsNamed) {
  const fs::path slow = write_record("attitude_slow", 100, 0.25);  // 4 Hz
  try {
    vt::parse_voyage_script(with_attitude(slow, 0.0, 0.0), "v");
    FAIL();
  } catch (const sas::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("row 2: time_s steps by 0.25 s, outside a motion "
                                         "sensor's 0.02-0.1 s (10-50 Hz)"),
              std::string::npos)
        << e.what();
  }
  const fs::path wild = write_record("attitude_wild", 100, 0.1, 120.0);  // roll to 120 deg
  try {
    vt::parse_voyage_script(with_attitude(wild, 0.0, 0.0), "v");
    FAIL();
  } catch (const sas::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is outside [-90, 90]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(vt::parse_voyage_script(with_attitude(slow, 0.0, 2.0), "v"), sas::InputError);
  fs::remove(slow);
  fs::remove(wild);
}

}  // namespace
