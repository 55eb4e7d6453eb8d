// The real roll_advisor for the rig's process tests: the C11 proxy in LC1 on the fixture's small
// database (built, or read from the build tree), one member over a 120 s horizon (over the
// ensemble's 60 s ramp) and no alternatives, so an evaluation takes well under a second of wall
// time; warning 8 deg, alarm 25 deg.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "c11_motion_fixture.h"
#include "service_config_text.h"

namespace sas::hil_test {

/// Writes the service's configuration into `dir` (created) and returns its path; the
/// spectrum is stale after `spectrum_stale_s` of the service's clock.
inline std::filesystem::path write_real_service_config(const std::filesystem::path& dir,
                                                       double spectrum_stale_s) {
  namespace fs = std::filesystem;
  sas::testing::C11Motion::lc1();
  const fs::path database = fs::path(SAS_BINARY_DIR) / "test_cache" / "c11_lc1_motion.hydro";
  EXPECT_TRUE(fs::exists(database)) << database;
  fs::create_directories(dir);
  const fs::path config = dir / "service.pbtxt";
  std::ofstream(config) << sas::roll_advisor::test::service_config_text(
                               {.risk = "roll_thresholds_deg: [8, 25] horizon_s: 120 "
                                        "ensemble_size: 1 evaluation_budget_s: 5",
                                .nav_stale_s = 10.0,
                                .spectrum_stale_s = spectrum_stale_s})
                        << "alerts { warning_roll_deg: 8 alarm_roll_deg: 25 "
                           "alarm_probability: 0.1 assessments_to_lower: 2 }\n"
                        << "hydro_database_path: \"" << database.string() << "\"\n";
  return config;
}

}  // namespace sas::hil_test
