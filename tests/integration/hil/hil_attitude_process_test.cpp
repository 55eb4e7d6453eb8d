// Issue 24 through the rig: `sas hil` drives the bundled voyage with the ship's motions
// (config/voyages/c11_head_sea_measured.mcap: 10 min of head sea, the motion sensor at 10 Hz)
// into the real roll_advisor (C11 LC1 on the fixture's database, one short member) 20 times
// faster than real time, and injects the motion sensor's three faults after the detection:
// spikes, a frozen sensor and a drifting roll offset. Each is reported in the service's health
// (the attitude refused, and why), the rig publishes the record's every sample in the drive,
// and `sas bridge --plain` on the same domain shows the warning "Parametric roll developing"
// that the service raised from the measured motions.
#ifdef SAS_HAVE_RISK
#include <google/protobuf/struct.pb.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>

#include "hil_real_service_config.h"
#include "hil_report_json.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas_cli_runner.h"

namespace {

namespace fs = std::filesystem;
namespace pb = google::protobuf;

using sas::hil_test::number;

TEST(HilAttitude, TheMotionSensorsFaultsAreReportedAndTheBridgeShowsTheDetection) {
  const fs::path dir = fs::temp_directory_path() / ("hil_attitude_" + std::to_string(::getpid()));
  // The spectrum every 180 s of the voyage: stale after 400 s.
  const fs::path config = sas::hil_test::write_real_service_config(dir, 400.0);
  ASSERT_FALSE(::testing::Test::HasFailure());

  sas::dds_common::DomainIdLock domain;
  const std::string on_domain = " --domain " + std::to_string(domain.domain_id());
  auto bridge = std::async(std::launch::async, [&] {
    return sas::test::run_sas("bridge --plain --until-idle-s 20 --run-for-s 150" + on_domain);
  });
  // 600 s of source at rate 20: 30 s of drive. The detection comes at 113 s of source (5.7 s
  // of wall time); then, in wall seconds: spikes at 10 s, a frozen sensor at 13 s for 1 s
  // (20 s of source, over the service's 5 s limit), a drift from 17 s for 8 s (160 s of source:
  // the two-minute means part by 3 deg after about 60 s).
  const fs::path report = dir / "report.json";
  const sas::test::CliResult run = sas::test::run_sas(
      "hil --recording " + std::string(SAS_SOURCE_DIR) +
      "/config/voyages/c11_head_sea_measured.mcap --service-config " + config.string() +
      " --clock simulated --rate 20 --nav-hz 20 --grace-s 2 --warmup-timeout-s 120" + on_domain +
      " --fault attitude-spike@10+1 --fault frozen-attitude@13+1 --fault roll-drift@17+8"
      " --report " +
      report.string());
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  const pb::Struct json = sas::hil_test::read_report(report);
  ASSERT_FALSE(::testing::Test::HasFailure());

  const auto& faults = json.fields().at("faults").list_value().values();
  ASSERT_EQ(faults.size(), 3);
  const char* kinds[] = {"attitude-spike", "frozen-attitude", "roll-drift"};
  const char* said[] = {"a spike", "the sensor is frozen", "a drifting offset"};
  for (int i = 0; i < faults.size(); ++i) {
    const pb::Struct& fault = faults[i].struct_value();
    const std::string evidence = fault.fields().at("health_evidence").string_value();
    std::printf("%s: %s\n", kinds[i], evidence.c_str());
    EXPECT_EQ(fault.fields().at("kind").string_value(), kinds[i]);
    EXPECT_TRUE(fault.fields().at("reported").bool_value()) << kinds[i];
    EXPECT_NE(evidence.find("rt/nav/attitude rejected"), std::string::npos) << evidence;
    EXPECT_NE(evidence.find(said[i]), std::string::npos) << evidence;
  }
  const pb::Struct& published = json.fields().at("published").struct_value();
  // The record's samples after the warm-up's first (at most one per 0.1 s of source).
  EXPECT_GE(number(published, "attitude"), 5900.0);
  EXPECT_LE(number(published, "attitude"), 6001.0);
  EXPECT_GT(number(published, "attitude_spikes"), 0.0);
  EXPECT_GT(number(published, "attitude_frozen"), 0.0);
  EXPECT_GT(number(published, "attitude_drifted"), 0.0);
  EXPECT_EQ(number(json, "evaluations_failed"), 0.0);

  const sas::test::CliResult plain = bridge.get();
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const std::size_t warning = plain.out.find("Parametric roll developing: roll");
  EXPECT_NE(warning, std::string::npos) << plain.out;
  if (warning != std::string::npos)
    std::printf("bridge: ...%s\n", plain.out.substr(warning, 60).c_str());
  fs::remove_all(dir);
}

}  // namespace
#endif  // SAS_HAVE_RISK
