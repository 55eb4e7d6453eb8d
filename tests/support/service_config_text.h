// The service configuration the process tests start the real roll_advisor with: the C11 proxy
// in LC1 over one DDS transport, the triggers and loading staleness of
// config/service/default.pbtxt. Each test gives what it varies and appends its own blocks (the
// hydrodynamic database or cache, alerts, polars, durable state).
#pragma once

#include <sstream>
#include <string>

namespace sas::roll_advisor::test {

struct ProcessTestConfig {
  const char* transport = "SHARED_MEMORY";  // the config's DdsConfig.Transport name
  std::string risk;                         // the body of risk { ... }
  double nav_stale_s = 5.0;
  double spectrum_stale_s = 600.0;
  unsigned worker_threads = 1;
  double health_period_s = 0.2;
  std::string dds_extra = "";  // more of dds { ... } (its security block)
};

inline std::string service_config_text(const ProcessTestConfig& c) {
  std::ostringstream out;
  out << "schema_version: 1\nservice_name: \"roll_advisor\"\n"
      << "vessel_path: \"" << SAS_SOURCE_DIR << "/config/vessels/c11\"\n"
      << "initial_loading_condition: \"LC1\"\n"
      << "dds { domain_id: 0 transport: " << c.transport << " nav_deadline_s: 1 " << c.dds_extra
      << " }\n"
      << "risk { " << c.risk << " }\n"
      << "staleness { nav_s: " << c.nav_stale_s << " wave_spectrum_s: " << c.spectrum_stale_s
      << " loading_s: 86400 max_future_s: 2 }\n"
      << "triggers { heading_change_deg: 5 speed_change_kn: 1 }\n"
      << "worker_threads: " << c.worker_threads << "\nhealth_period_s: " << c.health_period_s
      << "\n";
  return out.str();
}

/// A two-frequency database grid, built in a second into `cache` beside the config file.
inline constexpr const char* kTinyHydroCache =
    "hydro_cache { directory: \"cache\" omega_rad_s: [0.5, 0.6]\n"
    "  speeds_kn: [0] relative_headings_deg: [0, 180] heels_deg: [0]\n"
    "  build_threads: 1 }\n";

}  // namespace sas::roll_advisor::test
