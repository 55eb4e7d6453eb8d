// `sas hil --service-config` against the real roll_advisor executable (libs/risk's ensemble, the
// C11 proxy in LC1 on the fixture's small database) on the rig's simulated clock: a 300 s
// generated voyage (head seas, Hs building from 2 m to 7 m) driven 20 times faster than real
// time, so about 15 s of wall time, with one fault of each kind. The service follows the rig's
// rt/sys/clock (--clock dds), so its staleness limits (nav 10 s, spectrum 60 s) are simulated
// seconds: a 2 s publisher restart is 40 s without nav, a 4.5 s radar stop 90 s without a
// spectrum. The report must list every injected fault as reported with its evidence, carry wall
// latencies from the real evaluator (positive, ordered) and the service's memory per window.
#ifdef SAS_HAVE_RISK
#include <google/protobuf/struct.pb.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hil_real_service_config.h"
#include "hil_report_json.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas_cli_runner.h"

namespace {

namespace fs = std::filesystem;
namespace pb = google::protobuf;

using sas::hil_test::number;

TEST(HilRealService, ReportsEveryFaultOfTheRealServiceOnTheSimulatedClock) {
  const fs::path dir = fs::temp_directory_path() / ("hil_real_" + std::to_string(::getpid()));
  // An evaluation takes well under the 0.5 s of wall time between spectra (10 s simulated at
  // rate 20).
  const fs::path config = sas::hil_test::write_real_service_config(dir, 60.0);
  ASSERT_FALSE(::testing::Test::HasFailure());
  // Northbound at 8 kn into waves from the north: the fixture's head seas and speeds.
  const fs::path voyage = dir / "voyage.pbtxt";
  std::ofstream(voyage) << "schema_version: 1\nname: \"hil_real_service\"\n"
                        << "start_utc: \"2026-01-15T06:00:00Z\"\nnav_period_s: 1\n"
                        << "spectrum_period_s: 10\n"
                        << "loading { name: \"LC1\" displacement_t: 87555 gm_m: 1.973 "
                           "draught_fore_m: 12.34 draught_aft_m: 12.34 "
                           "measured_roll_period_s: 22.78 }\n"
                        << "legs { duration_s: 300 heading_deg: 0 speed_kn: 8 }\n"
                        << "storm { wave_direction_from_deg: 0 hs_initial_m: 2 hs_peak_m: 7 "
                           "tp_initial_s: 9 tp_peak_s: 13 build_start_s: 0 peak_start_s: 60 "
                           "peak_end_s: 300 fade_end_s: 300 jonswap_gamma: 3.3 "
                           "spreading_exponent: 0 }\n";

  sas::dds_common::DomainIdLock domain;
  const fs::path report = dir / "report.json";
  const sas::test::CliResult run = sas::test::run_sas(
      "hil --voyage " + voyage.string() + " --service-config " + config.string() +
      " --clock simulated --rate 20 --nav-hz 20 --grace-s 1 --window-s 100"
      " --warmup-timeout-s 120 --domain " +
      std::to_string(domain.domain_id()) +
      " --fault invalid-heading@1+1 --fault duplicate@3 --fault out-of-order@5"
      " --fault stale-radar@7+4.5 --fault publisher-restart@12.5+2 --report " +
      report.string());
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  std::printf("%s", run.out.c_str());

  const pb::Struct json = sas::hil_test::read_report(report);
  ASSERT_FALSE(::testing::Test::HasFailure());
  EXPECT_TRUE(json.fields().at("service_ready_before_drive").bool_value())
      << "no risk before the drive: see " << report.string() << ".service.log";
  EXPECT_TRUE(json.fields().at("service_alive_at_end").bool_value());
  EXPECT_EQ(number(json, "service_exit_code"), 0.0);
  EXPECT_EQ(json.fields().at("clock").string_value(), "simulated (rt/sys/clock)");

  // Every fault reported, each with what the service said.
  const auto& faults = json.fields().at("faults").list_value().values();
  ASSERT_EQ(faults.size(), 5);
  const char* kinds[] = {"invalid-heading", "duplicate", "out-of-order", "stale-radar",
                         "publisher-restart"};
  for (int i = 0; i < faults.size(); ++i) {
    const pb::Struct& fault = faults[i].struct_value();
    const std::string evidence = fault.fields().at("health_evidence").string_value() + " | " +
                                 fault.fields().at("alert_evidence").string_value();
    EXPECT_EQ(fault.fields().at("kind").string_value(), kinds[i]);
    EXPECT_TRUE(fault.fields().at("reported").bool_value()) << kinds[i] << ": " << evidence;
    EXPECT_NE(evidence, " | ") << kinds[i];
  }
  EXPECT_NE(faults[3]
                .struct_value()
                .fields()
                .at("health_evidence")
                .string_value()
                .find("rt/env/wave_spectrum stale"),
            std::string::npos);
  EXPECT_EQ(number(json, "faults_injected"), 5.0);
  EXPECT_EQ(number(json, "faults_reported"), 5.0);
  EXPECT_TRUE(json.fields().at("all_faults_reported").bool_value());

  // Risks from the real evaluator, every one traced to an input the rig published; wall
  // latencies positive and ordered (measured, not held to a time).
  EXPECT_GE(number(json, "risk_latency_count"), 5.0);
  EXPECT_EQ(number(json, "risks_unmatched"), 0.0);
  EXPECT_GT(number(json, "risk_latency_p50_ms"), 0.0);
  EXPECT_LE(number(json, "risk_latency_p50_ms"), number(json, "risk_latency_p99_ms"));
  EXPECT_LE(number(json, "risk_latency_p99_ms"), number(json, "risk_latency_max_ms"));
  EXPECT_GT(number(json, "evaluations_completed"), 5.0);
  EXPECT_EQ(number(json, "evaluations_failed"), 0.0);
  EXPECT_GE(number(json, "deadline_misses"), 0.0);

  // Windows of 100 simulated seconds: 3, each with the service's memory from /proc.
  const auto& windows = json.fields().at("windows").list_value().values();
  ASSERT_EQ(windows.size(), 3);
  int faults_in_windows = 0;
  for (const auto& window : windows) {
    EXPECT_GT(number(window.struct_value(), "rss_mb"), 10.0);
    EXPECT_GE(number(window.struct_value(), "peak_rss_mb"),
              number(window.struct_value(), "rss_mb"));
    faults_in_windows += static_cast<int>(number(window.struct_value(), "faults_injected"));
  }
  EXPECT_EQ(faults_in_windows, 5);
  fs::remove_all(dir);
}

}  // namespace
#endif  // SAS_HAVE_RISK
