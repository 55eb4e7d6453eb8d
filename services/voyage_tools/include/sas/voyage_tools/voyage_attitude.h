// The measured motions of a scripted voyage: a motion record (CSV with columns time_s, roll_deg,
// pitch_deg and optionally heave_m, as `sas simulate --csv` writes them; other columns ignored)
// published on rt/nav/attitude at the record's own rate, from `start_s` into the voyage, with
// the white noise of a motion sensor (a real MRU: 0.02 deg) added from a fixed seed so that
// the rendering is repeatable. Pure: no DDS, no clock.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sas/voyage_tools/timed_sample.h"

namespace sas::voyage_tools {

struct VoyageAttitude {
  std::filesystem::path record;  // the CSV it was read from
  double start_s = 0.0;          // the record's t = 0 in the voyage [s]
  double roll_noise_deg = 0.0;   // 1 sigma, also the samples' roll_sigma_deg
  double pitch_noise_deg = 0.0;  // 1 sigma
  std::uint32_t noise_seed = 1;
  std::vector<double> time_s, roll_deg, pitch_deg, heave_m;  // heave_m empty: not given
};

/// Reads `attitude.record` into it. Throws sas::InputError naming `origin`, the file, the row
/// and the value: a missing column, a time that does not increase, or a sampling step outside
/// 0.02-0.1 s (a motion sensor's 10-50 Hz), an angle outside the attitude topic's ranges.
void read_attitude_record(VoyageAttitude& attitude, const std::string& origin);

/// AttitudeV1 samples at start + start_s + time_s for every record row within the voyage's
/// `duration_s` (the rest of the record is left off), source `source`, marked valid.
std::vector<TimedSample> render_attitude(const VoyageAttitude& attitude, std::uint64_t start_ns,
                                         double duration_s, const std::string& source);

}  // namespace sas::voyage_tools
