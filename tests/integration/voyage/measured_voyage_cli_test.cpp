// The bundled voyage with the ship's motions (config/voyages/c11_head_sea_measured.mcap, issue
// 24): its recording is what its script renders (the generator is deterministic: same file,
// byte for byte), and the detector run over it finds parametric roll developing before the
// simulated roll passes 10 deg (at 314.7 s, from the motion record), with the roll period near
// the C11's 22.8 s natural period shortened by the large roll (20-23 s) and the pitch at the
// 10.8 s encounter period (9.5-11.5 s).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "sas_cli_runner.h"

namespace {

namespace fs = std::filesystem;
using sas::test::parse_one_object;
using sas::test::run_sas;

const fs::path kVoyages = fs::path(SAS_SOURCE_DIR) / "config" / "voyages";
constexpr double kVoyageStartS = 1768456800.0;  // 2026-01-15T06:00:00Z
constexpr double kRollPasses10DegS = 314.7;     // in c11_head_sea_measured_motions.csv

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(MeasuredVoyage, TheRecordingIsWhatTheScriptRenders) {
  const fs::path out =
      fs::temp_directory_path() / ("measured_" + std::to_string(::getpid()) + ".mcap");
  const sas::test::CliResult run =
      run_sas("voyage generate --script " + (kVoyages / "c11_head_sea_measured.pbtxt").string() +
              " --out " + out.string() + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = parse_one_object(run.out);
  EXPECT_EQ(json.fields()
                .at("topic_messages")
                .struct_value()
                .fields()
                .at("rt/nav/attitude")
                .number_value(),
            6001.0);
  EXPECT_EQ(bytes_of(out), bytes_of(kVoyages / "c11_head_sea_measured.mcap"))
      << "re-render config/voyages/c11_head_sea_measured.mcap (see its script)";
  fs::remove(out);
}

TEST(MeasuredVoyage, ParametricRollIsDetectedBeforeTheRollPasses10Deg) {
  const sas::test::CliResult run =
      run_sas("detect --record " + (kVoyages / "c11_head_sea_measured.mcap").string() + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = parse_one_object(run.out);
  ASSERT_TRUE(json.fields().at("detected").bool_value()) << run.out;
  const double detected_s = json.fields().at("detection_time_s").number_value() - kVoyageStartS;
  std::printf("detected at %.1f s, roll period %.1f s, pitch period %.1f s\n", detected_s,
              json.fields().at("roll_period_s").number_value(),
              json.fields().at("pitch_period_s").number_value());
  EXPECT_LT(detected_s, kRollPasses10DegS);
  EXPECT_GT(detected_s, 0.0);
  EXPECT_NEAR(json.fields().at("roll_period_s").number_value(), 21.5, 1.5);
  EXPECT_NEAR(json.fields().at("pitch_period_s").number_value(), 10.5, 1.0);
  EXPECT_EQ(json.fields().at("samples").number_value(), 6001.0);
}

}  // namespace
