// Helpers of the voyage tools tests: temporary files and a small inline voyage script.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace sas::voyage_tools::test {

/// A path in the temporary directory unique to this process and `name`.
inline std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("sas_voyage_" + std::to_string(getpid()) + "_" + name);
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// 10 minutes: nav 1 Hz, spectra every 60 s, heading 000 then a 60 s turn to 090 at 300 s,
/// Hs 1 -> 3 m (raised cosine over 60..240 s), back to 1 m by 540 s, one acknowledge.
inline const char* kSmallVoyage = R"(
schema_version: 1
name: "small"
start_utc: "2026-01-15T06:00:00Z"
nav_period_s: 1
spectrum_period_s: 60
loading { name: "LC1" displacement_t: 87555 gm_m: 1.973 draught_fore_m: 12.34 draught_aft_m: 12.34 }
legs { duration_s: 300 heading_deg: 0 speed_kn: 8 }
legs { duration_s: 300 heading_deg: 90 speed_kn: 12 turn_s: 60 }
storm {
  wave_direction_from_deg: 0 hs_initial_m: 1 hs_peak_m: 3 tp_initial_s: 9 tp_peak_s: 13
  build_start_s: 60 peak_start_s: 240 peak_end_s: 360 fade_end_s: 540
  jonswap_gamma: 3.3 spreading_exponent: 0
}
commands { at_s: 400 command: "acknowledge" alert_id: 3100 instance: 1 source: "bridge-1" }
)";

}  // namespace sas::voyage_tools::test
