// The voyage generator against the script's own numbers: sample counts from the durations and
// periods, the turn as a linear interpolation the short way round, the storm's raised cosine
// (exactly half way at half the build), and errors that name the field and the value.
#include <gtest/gtest.h>

#include <cmath>

#include "sas/core/check.h"
#include "sas/voyage_tools/cdr_codec.h"
#include "sas/voyage_tools/voyage_generator.h"
#include "voyage_test_support.h"

namespace {

namespace vt = sas::voyage_tools;

TEST(VoyageGenerator, RendersTheScript) {
  const vt::VoyageScript script = vt::parse_voyage_script(vt::test::kSmallVoyage, "small");
  EXPECT_DOUBLE_EQ(script.duration_s(), 600.0);
  const std::vector<vt::TimedSample> samples = vt::render_voyage(script);
  std::map<std::string, int> counts;
  for (const auto& sample : samples) ++counts[sample.topic];
  EXPECT_EQ(counts["rt/nav/state"], 601);         // 0..600 s every 1 s
  EXPECT_EQ(counts["rt/env/wave_spectrum"], 11);  // 0..600 s every 60 s
  EXPECT_EQ(counts["rt/ship/loading"], 1);
  EXPECT_EQ(counts["rt/bam/alert_commands"], 1);
  for (std::size_t i = 1; i < samples.size(); ++i)
    EXPECT_LE(samples[i - 1].log_time_ns, samples[i].log_time_ns);
  EXPECT_EQ(samples.front().topic, "rt/ship/loading");  // first at the start
  const std::uint64_t start = 1768456800ULL * 1000000000ULL;
  EXPECT_EQ(samples.front().log_time_ns, start);

  for (const auto& sample : samples) {
    const double t = 1e-9 * static_cast<double>(sample.log_time_ns - start);
    if (sample.topic == "rt/nav/state") {
      const auto nav = vt::decode<sas::dds::NavStateV1>(sample);
      EXPECT_EQ(nav.stamp_utc_ns(), sample.log_time_ns);
      if (t == 100.0) {
        EXPECT_DOUBLE_EQ(nav.heading_deg(), 0.0);
      }
      if (t == 330.0) {  // half way through the 60 s turn from 000 / 8 kn to 090 / 12 kn
        EXPECT_DOUBLE_EQ(nav.heading_deg(), 45.0);
        EXPECT_DOUBLE_EQ(nav.speed_through_water_kn(), 10.0);
      }
      if (t == 500.0) {
        EXPECT_DOUBLE_EQ(nav.heading_deg(), 90.0);
      }
    }
    if (sample.topic == "rt/env/wave_spectrum") {
      const auto spectrum = vt::decode<sas::dds::WaveSpectrumV1>(sample);
      ASSERT_EQ(spectrum.partitions().size(), 1U);
      const auto& sea = spectrum.partitions()[0];
      EXPECT_EQ(spectrum.window_end_utc_ns() - spectrum.window_start_utc_ns(), 60000000000ULL);
      if (t == 0.0) {
        EXPECT_DOUBLE_EQ(sea.hs_m(), 1.0);
      }
      if (t == 300.0) {
        EXPECT_DOUBLE_EQ(sea.hs_m(), 3.0);
      }
      if (t == 600.0) {
        EXPECT_DOUBLE_EQ(sea.tp_s(), 9.0);
      }
    }
  }
  // Raised cosine: half way at 150 s (build 60..240 s), 1 - cos(pi/3) over 2 = 1/4 at 120 s.
  EXPECT_NEAR(vt::sea_at(script, 150.0).hs_m, 2.0, 1e-12);
  EXPECT_NEAR(vt::sea_at(script, 120.0).hs_m, 1.0 + 2.0 * 0.25, 1e-12);
  EXPECT_NEAR(vt::sea_at(script, 450.0).tp_s, 11.0, 1e-12);  // half way through the fade
}

TEST(VoyageGenerator, TurnsTheShortWayRound) {
  std::string text = vt::test::kSmallVoyage;
  text.replace(text.find("heading_deg: 0 "), 15, "heading_deg: 350 ");
  text.replace(text.find("heading_deg: 90"), 15, "heading_deg: 10");
  const vt::VoyageScript script = vt::parse_voyage_script(text, "wrap");
  EXPECT_NEAR(vt::nav_at(script, 330.0).heading_deg, 0.0, 1e-9);  // 350 -> 10 via north
  EXPECT_NEAR(vt::nav_at(script, 315.0).heading_deg, 355.0, 1e-9);
}

TEST(VoyageGenerator, ErrorsNameTheFieldAndValue) {
  const auto error_of = [](const std::string& text) {
    try {
      vt::parse_voyage_script(text, "v.pbtxt");
    } catch (const sas::InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  std::string text = vt::test::kSmallVoyage;
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    return changed;
  };
  EXPECT_NE(error_of(replaced("nav_period_s: 1", "nav_period_s: 0"))
                .find("v.pbtxt: nav_period_s must be in [0.02, 60] s, got 0"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("schema_version: 1", "schema_version: 2"))
                .find("schema_version must be 1, got 2"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("speed_kn: 12", "speed_kn: -1"))
                .find("legs[1].speed_kn must be in [0, 40] kn, got -1"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("peak_end_s: 360", "peak_end_s: 200"))
                .find("storm.peak_end_s must be in [240, 600] s, got 200"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("gm_m: 1.973 ", "")).find("loading.gm_m is missing"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"acknowledge\"", "\"ack\"")).find("commands[0].command must be"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("name: \"small\"", "name: \"small\" speed: 3")).find("speed"),
            std::string::npos);  // unknown field
}

}  // namespace
