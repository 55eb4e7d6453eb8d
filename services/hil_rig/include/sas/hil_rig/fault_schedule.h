// The faults the hardware-in-the-loop rig injects into the roll advisor's inputs, on a schedule
// in seconds of rig (wall-clock) time from the start of the run:
//   stale-radar        no wave spectrum is published during the window (the radar stopped);
//   invalid-heading    nav samples carry a heading of NaN or 400 deg, alternately;
//   duplicate          every nav sample is published twice, with the same stamp;
//   out-of-order       after each nav sample, one stamped 50 ms earlier is published;
//   publisher-restart  the input participant is deleted at the start and recreated after the
//                      window (the downtime), as a sensor gateway that restarts.
// From flags: "KIND@START_S" or "KIND@START_S+DURATION_S"; from a file: one fault per line,
// "KIND START_S [DURATION_S]", '#' starts a comment. Without a duration a fault lasts
// default_duration_s(kind).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sas::hil_rig {

enum class FaultKind {
  kStaleRadar,
  kInvalidHeading,
  kDuplicateMessages,
  kOutOfOrderMessages,
  kPublisherRestart,
  // The motion sensor's faults (rt/nav/attitude, when the source has attitude):
  kFrozenAttitude,  ///< roll and pitch held at their last values
  kAttitudeSpike,   ///< every 5th sample's roll 30 deg off
  kRollDrift        ///< the roll drifts off at kRollDriftDegPerS of source time
};

/// The roll-drift fault's rate [deg per second of source time].
inline constexpr double kRollDriftDegPerS = 0.2;

struct Fault {
  FaultKind kind = FaultKind::kStaleRadar;
  double start_s = 0.0;     ///< from the start of the run, >= 0
  double duration_s = 0.0;  ///< > 0
  double end_s() const { return start_s + duration_s; }
};

/// "stale-radar", "invalid-heading", "duplicate", "out-of-order", "publisher-restart",
/// "frozen-attitude", "attitude-spike", "roll-drift".
const char* fault_name(FaultKind kind);
/// The kind named `name`. Throws sas::InputError naming `what`, the text and the known names.
FaultKind parse_fault_kind(const std::string& name, const std::string& what);
/// 2 s for a publisher restart (the downtime), 10 s for a roll drift, 1 s otherwise; a stale
/// radar needs longer than the service's spectrum staleness limit to be seen, a frozen attitude
/// longer than its frozen limit (5 s) and a roll drift about 70 s of source time (the service
/// compares two-minute means), so give them durations for the rig's rate.
double default_duration_s(FaultKind kind);

/// A fault from "KIND@START_S[+DURATION_S]". Throws sas::InputError naming `what` and the text.
Fault parse_fault(const std::string& text, const std::string& what = "--fault");
/// The faults of a schedule file. Throws sas::InputError naming the file, the line and the text.
std::vector<Fault> read_fault_file(const std::filesystem::path& path);

/// The five kinds in turn (stale-radar, invalid-heading, duplicate, out-of-order,
/// publisher-restart, then again), one starting every `every_s` from every_s / 2 for as long as
/// each still ends within `run_s`: the rig's default set, repeating in a soak. The stale radar
/// lasts `stale_radar_s` (choose it over the service's spectrum staleness limit, in wall
/// seconds at the rig's rate); the others default_duration_s(). Throws sas::InputError naming the
/// option and the value unless every_s > max(stale_radar_s, 2 s) and stale_radar_s > 0.
std::vector<Fault> cycled_faults(double run_s, double every_s, double stale_radar_s);

/// Sorts by start and checks that no two faults overlap (each fault's report is judged by what
/// the service says in its window) and that each ends within `run_s` (> 0). Throws
/// sas::InputError naming the faults or the times.
std::vector<Fault> checked_schedule(std::vector<Fault> faults, double run_s);

/// Which faults are active at `t_s`.
struct ActiveFaults {
  bool spectra_stopped = false;
  bool invalid_heading = false;
  bool duplicate = false;
  bool out_of_order = false;
  bool publisher_down = false;
  bool frozen_attitude = false;
  bool attitude_spike = false;
  bool roll_drift = false;
  double roll_drift_since_s = 0.0;  ///< the roll drift's start (rig seconds)
};
ActiveFaults active_faults(const std::vector<Fault>& faults, double t_s);

}  // namespace sas::hil_rig
