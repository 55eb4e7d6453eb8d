// The hardware-in-the-loop rig: drives a running roll advisor over DDS from a replay source (an
// MCAP recording, a data-logger CSV or a rendered voyage script) at real-time rates, as the ship's
// sensors would: navigation at `nav_hz` (10-50 Hz) interpolated between the recorded samples
// (heading the short way round), the motion sensor's attitude at its recorded rate, spectra,
// loading and commands as recorded. The source's time
// runs `rate` times faster than the wall clock. Inputs are stamped with the system clock when
// published (the service on the system clock), or, with `simulated_clock`, with the source's
// time, which the rig then publishes on rt/sys/clock (the service on --clock dds: its staleness
// checks and alert timers run in simulated time, so a 2.5 h voyage can run 20x faster).
// Latencies are always wall time, publication to arrival: that is what the bridge waits.
// Before the drive the rig publishes the source's first state and waits for the first risk
// (the service's ship model may still be loading). Faults are injected on a schedule in wall
// seconds (fault_schedule.h); the service's outputs are read back to measure latencies
// (latency_tracker.h), deadline misses (rt/sys/health) and whether each fault was reported
// (fault_judge.h). With `window_s` the report also has figures per window of source time (the
// soak: per simulated hour).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stop_token>
#include <string>
#include <vector>

#include "sas/dds_common/participant_factory.h"
#include "sas/hil_rig/fault_judge.h"
#include "sas/hil_rig/hil_window.h"
#include "sas/hil_rig/latency_tracker.h"
#include "sas/io/json_object.h"
#include "sas/voyage_tools/replay_source.h"

namespace sas::hil_rig {

struct HilOptions {
  std::uint32_t domain_id = 0;
  dds_common::Transport transport = dds_common::Transport::kSharedMemory;
  double rate = 1.0;     ///< source seconds per wall second, > 0
  double nav_hz = 20.0;  ///< nav publication rate [Hz], 10..50
  /// Wall time to drive [s]; 0 = the whole source at `rate`. Faults must end within it.
  double duration_s = 0.0;
  /// After the source ends, nav holds its last values this long while outputs still count [s];
  /// also how long after a fault its evidence counts (FaultJudge grace).
  double grace_s = 3.0;
  std::vector<Fault> faults;
  double nav_deadline_s = 0.5;      ///< offered on rt/nav/state; <= the service's requested one
  double startup_timeout_s = 30.0;  ///< for the service's endpoints to match ours
  /// Wait this long (wall) before the drive for the service's first risk [s], >= 0; the drive
  /// starts without one after it (report: service_ready_before_drive false).
  double warmup_timeout_s = 120.0;
  /// Stamp inputs with the source's time and publish it on rt/sys/clock (service --clock dds).
  bool simulated_clock = false;
  /// Figures per window of this many source seconds [s], >= 0 (0: none).
  double window_s = 0.0;
  /// Called at the end of each window for the service's memory (the soak reads /proc); empty:
  /// memory is not sampled.
  std::function<MemorySample()> memory_probe;
};

struct PublishedCounts {
  int nav = 0, spectra = 0, loading = 0, commands = 0;
  int duplicates = 0, out_of_order = 0, invalid_heading = 0;
  int spectra_withheld = 0;  ///< stale-radar: spectra not published
  int lost_in_restart = 0;   ///< samples due while the publisher was down
  int restarts = 0;
  int attitude = 0;  ///< rt/nav/attitude samples, at the source's own rate
  int attitude_frozen = 0, attitude_spikes = 0, attitude_drifted = 0;  ///< of those, faulty
};

struct HilReport {
  std::string source;  ///< what was driven (file name)
  double source_duration_s = 0.0;
  double driven_s = 0.0;  ///< wall time the inputs ran
  double rate = 1.0;
  double nav_hz = 0.0;
  bool simulated_clock = false;
  double warmup_s = 0.0;  ///< wall time waited for the first risk before the drive
  bool service_ready_before_drive = false;
  int risks_unmatched = 0;  ///< risks naming an input stamp the rig did not publish
  int late_ticks = 0;       ///< nav ticks the rig itself started over one period late
  PublishedCounts published;
  int risk_updates = 0, alerts_received = 0, polar_updates = 0, health_reports = 0;
  LatencySummary risk_latency;          // input to the current condition's risk
  LatencySummary alternatives_latency;  // input to the risk with the alternatives assessed
  LatencySummary input_to_alert_latency;
  int roll_alert_raises = 0;
  int spectrum_triggered_risks = 0, nav_triggered_risks = 0;
  // From rt/sys/health, last report minus first.
  unsigned long long deadline_misses = 0;      ///< evaluations over budget + input deadlines
  unsigned long long nav_deadline_misses = 0;  ///< DDS deadline misses of rt/nav/state
  unsigned long long evaluations_completed = 0;
  unsigned long long evaluations_failed = 0;
  std::vector<FaultOutcome> faults;
  int faults_reported = 0;
  std::vector<HilWindow> windows;
  /// Every risk latency [ms] in arrival order (windows index it; not in the JSON).
  std::vector<double> risk_latencies_ms;
};

/// Runs the rig. Throws sas::InputError on bad options or schedule (naming the option and the
/// value), an empty source, or a service that does not match within startup_timeout_s. `stop` ends
/// the drive early (the report covers what ran).
HilReport run_hil(const voyage_tools::ReplaySource& source, const std::string& source_name,
                  const HilOptions& options, std::stop_token stop = {});

/// The report as one JSON object; keys carry their units (risk_latency_p50_ms, driven_s, ...).
io::JsonObject to_json(const HilReport& report);

}  // namespace sas::hil_rig
