// `sas voyage generate`: a scripted voyage (proto/voyage_script.proto, protobuf text) rendered
// into the input samples a ship would publish: rt/ship/loading at the start, rt/nav/state every
// nav_period_s along the legs, rt/env/wave_spectrum every spectrum_period_s with the storm's
// Hs and Tp at that time, the scripted alert commands, and rt/nav/attitude from a motion record
// when the script names one (voyage_attitude.h). Pure: no DDS, no clock.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sas/voyage_tools/input_samples.h"
#include "sas/voyage_tools/timed_sample.h"
#include "sas/voyage_tools/voyage_attitude.h"

namespace sas::voyage_tools {

struct VoyageLeg {
  double duration_s = 0.0;
  double heading_deg = 0.0;
  double speed_kn = 0.0;
  double turn_s = 0.0;
};

struct VoyageStorm {
  double wave_direction_from_deg = 0.0;
  double hs_initial_m = 0.0, hs_peak_m = 0.0;
  double tp_initial_s = 0.0, tp_peak_s = 0.0;
  double build_start_s = 0.0, peak_start_s = 0.0, peak_end_s = 0.0, fade_end_s = 0.0;
  double jonswap_gamma = 3.3;
  double spreading_exponent = 0.0;
};

struct VoyageCommand {
  double at_s = 0.0;
  int command = 0;  // sas::dds::AlertCommandTypeV1
  std::uint32_t alert_id = 0, instance = 0;
  std::string source;
};

/// A validated script (SI inside where the name has no unit).
struct VoyageScript {
  std::string name;
  std::uint64_t start_ns = 0;  // UTC [ns]
  double nav_period_s = 1.0;
  double spectrum_period_s = 180.0;
  std::string loading_name;
  double displacement_kg = 0.0;
  double gm_m = 0.0;
  double draught_fore_m = 0.0, draught_aft_m = 0.0;
  double measured_roll_period_s = 0.0;  // NaN = not measured
  std::vector<VoyageLeg> legs;
  VoyageStorm storm;
  std::vector<VoyageCommand> commands;
  std::optional<VoyageAttitude> attitude;  // with its record read
  std::string attitude_sensor;             // "mru1"

  double duration_s() const;
};

/// Reads and validates a script file. Throws sas::InputError naming the file, the field and
/// the value (unknown fields, a wrong schema_version, a missing or out-of-range number).
VoyageScript load_voyage_script(const std::filesystem::path& path);
/// The same from protobuf text; `origin` names it in errors; the attitude record's path is
/// relative to `folder` (the script's; empty: the working directory).
VoyageScript parse_voyage_script(const std::string& text, const std::string& origin,
                                 const std::filesystem::path& folder = {});

/// Heading [deg] and speed [kn] at `offset_s` from the start (legs with their turns).
struct NavPoint {
  double heading_deg = 0.0;
  double speed_kn = 0.0;
};
NavPoint nav_at(const VoyageScript& script, double offset_s);
/// The storm's sea state at `offset_s`.
SeaState sea_at(const VoyageScript& script, double offset_s);

/// Every input sample of the voyage, in time order.
std::vector<TimedSample> render_voyage(const VoyageScript& script);

}  // namespace sas::voyage_tools
