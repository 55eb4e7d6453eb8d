// sas hil: the hardware-in-the-loop rig. Drives a running roll advisor from a recording (MCAP),
// a data-logger CSV or a voyage script at real-time rates, injects faults on a schedule and
// writes a JSON report: latencies, deadline misses and how the service reported each fault.
// With --service-config it starts the roll_advisor of this build itself (--clock dds with
// --clock simulated) and stops it after the drive.
#ifdef SAS_HAVE_HIL_RIG
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stop_token>
#include <thread>

#include "bridge_signals.h"
#include "process_memory.h"
#include "sas/core/check.h"
#include "sas/hil_rig/hil_driver.h"
#include "sas/voyage_tools/replay_source.h"
#include "sas/voyage_tools/voyage_generator.h"
#include "service_process.h"

namespace sas::cli {

namespace hil_command {

namespace fs = std::filesystem;

struct Options {
  std::string recording, voyage, report, transport = "shm", fault_file;
  std::string clock = "system", service_config, service_log;
  std::vector<std::string> faults;
  double fault_every_s = 0.0, stale_radar_s = 0.0;
  unsigned domain = 0;
  bool json = false;
  hil_rig::HilOptions rig;
};

voyage_tools::ReplaySource load_source(const Options& o) {
  SAS_THROW_UNLESS(o.recording.empty() != o.voyage.empty(),
                   "hil: give exactly one of --recording FILE and --voyage SCRIPT");
  if (!o.voyage.empty()) {
    return voyage_tools::ReplaySource(
        voyage_tools::render_voyage(voyage_tools::load_voyage_script(o.voyage)));
  }
  const std::string extension = fs::path(o.recording).extension().string();
  if (extension == ".csv") return voyage_tools::ReplaySource::from_logger_csv(o.recording);
  SAS_THROW_UNLESS(extension == ".mcap",
                   "hil: --recording must be a .mcap recording or a .csv "
                   "data-logger file, got \"",
                   o.recording, "\"");
  return voyage_tools::ReplaySource::from_mcap(o.recording);
}

void run(Options o) {
  SAS_THROW_UNLESS(!o.report.empty(), "hil: --report FILE.json is required");
  o.rig.domain_id = o.domain;
  o.rig.transport =
      dds_common::parse_transport(o.transport == "udp" ? std::string("udp-loopback") : o.transport);
  for (const std::string& text : o.faults) o.rig.faults.push_back(hil_rig::parse_fault(text));
  if (!o.fault_file.empty()) {
    for (const hil_rig::Fault& fault : hil_rig::read_fault_file(o.fault_file))
      o.rig.faults.push_back(fault);
  }
  SAS_THROW_UNLESS(o.clock == "system" || o.clock == "simulated",
                   "hil: --clock must be system or simulated, got \"", o.clock, "\"");
  o.rig.simulated_clock = o.clock == "simulated";
  const voyage_tools::ReplaySource source = load_source(o);
  if (o.fault_every_s > 0.0) {
    const double drive_s =
        o.rig.duration_s > 0.0 ? o.rig.duration_s : source.duration_s() / o.rig.rate;
    for (const hil_rig::Fault& fault :
         hil_rig::cycled_faults(drive_s, o.fault_every_s,
                                o.stale_radar_s > 0.0 ? o.stale_radar_s : o.fault_every_s / 2.0))
      o.rig.faults.push_back(fault);
  }
  const std::string name =
      fs::path(o.recording.empty() ? o.voyage : o.recording).filename().string();
  const fs::path report_dir = fs::path(o.report).parent_path();
  SAS_THROW_UNLESS(report_dir.empty() || fs::is_directory(report_dir), "hil: --report ", o.report,
                   ": the folder ", report_dir.string(), " does not exist");

  // The service of this build, when asked: started before the rig's participants.
  std::unique_ptr<ServiceProcess> service;
  if (!o.service_config.empty()) {
    ServiceProcessOptions service_options;
    service_options.config = o.service_config;
    service_options.domain_id = o.domain;
    service_options.transport = o.transport == "udp" ? "udp-loopback" : o.transport;
    service_options.dds_clock = o.rig.simulated_clock;
    service_options.log = o.service_log.empty() ? o.report + ".service.log" : o.service_log;
    service = std::make_unique<ServiceProcess>(service_options);
    const pid_t pid = service->pid();
    o.rig.memory_probe = [pid] { return read_process_memory(pid); };
  }

  // SIGINT / SIGTERM end the drive early; the report covers what ran.
  StopSignals signals;
  std::stop_source stop;
  std::jthread watcher([&](std::stop_token done) {
    while (!done.stop_requested()) {
      if (StopSignals::requested()) stop.request_stop();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  const hil_rig::HilReport report = hil_rig::run_hil(source, name, o.rig, stop.get_token());
  watcher.request_stop();
  const bool service_alive = service == nullptr || service->running();
  const int service_exit = service ? service->stop() : 0;

  io::JsonObject json = hil_rig::to_json(report);
  if (service) {
    // A service that died during the drive is a finding, not a rig error.
    json.set("service_config", o.service_config);
    json.set("service_alive_at_end", service_alive);
    json.set("service_exit_code", service_exit);
  }
  const std::string text = json.to_string();
  std::ofstream(o.report) << text << '\n';
  if (o.json) {
    std::printf("%s\n", text.c_str());
    return;
  }
  std::printf("hil: drove %s for %.1f s (rate %g, nav %g Hz): %d risks, %d alerts\n", name.c_str(),
              report.driven_s, report.rate, report.nav_hz, report.risk_updates,
              report.alerts_received);
  std::printf(
      "hil: risk latency p50 %.1f ms p99 %.1f ms (%d); input-to-alert p50 %.1f ms p99 "
      "%.1f ms (%d); deadline misses %llu\n",
      report.risk_latency.p50_ms, report.risk_latency.p99_ms, report.risk_latency.count,
      report.input_to_alert_latency.p50_ms, report.input_to_alert_latency.p99_ms,
      report.input_to_alert_latency.count, report.deadline_misses);
  for (const hil_rig::FaultOutcome& outcome : report.faults) {
    std::printf("hil: fault %s at %.1f s for %.1f s: %s%s%s\n",
                hil_rig::fault_name(outcome.fault.kind), outcome.fault.start_s,
                outcome.fault.duration_s, outcome.reported ? "reported: " : "NOT REPORTED",
                outcome.health_evidence.c_str(),
                outcome.alert_evidence.empty() ? "" : ("; " + outcome.alert_evidence).c_str());
  }
  std::printf("hil: report written to %s\n", o.report.c_str());
}

}  // namespace hil_command

void register_hil(CLI::App& app) {
  using namespace hil_command;
  auto o = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("hil", "hardware-in-the-loop rig: drive the roll advisor, inject faults");
  command->add_option("--recording", o->recording, "MCAP recording or data-logger CSV to drive");
  command->add_option("--voyage", o->voyage, "voyage script (protobuf text) to render and drive");
  command->add_option("--rate", o->rig.rate, "source seconds per wall second (1 = real time)");
  command->add_option("--nav-hz", o->rig.nav_hz, "navigation rate [Hz], 10..50");
  command->add_option("--duration-s", o->rig.duration_s, "wall time to drive (0: whole source)");
  command->add_option("--grace-s", o->rig.grace_s,
                      "time after the source and after each fault that outputs still count");
  command->add_option("--fault", o->faults,
                      "KIND@START_S[+DURATION_S]; KIND: stale-radar, invalid-heading, duplicate, "
                      "out-of-order, publisher-restart, and with attitude in the source "
                      "frozen-attitude, attitude-spike, roll-drift");
  command->add_option("--faults", o->fault_file, "fault schedule file: KIND START_S [DURATION_S]");
  command->add_option("--nav-deadline-s", o->rig.nav_deadline_s,
                      "offered nav deadline (<= the service's requested one)");
  command->add_option("--startup-timeout-s", o->rig.startup_timeout_s,
                      "wait this long for the service");
  command->add_option("--clock", o->clock,
                      "system | simulated: stamp inputs with the source's time and publish it on "
                      "rt/sys/clock (the service on --clock dds); latencies stay wall time");
  command->add_option("--fault-every-s", o->fault_every_s,
                      "the default fault set: the five kinds in turn, one every S seconds");
  command->add_option("--stale-radar-s", o->stale_radar_s,
                      "stale-radar duration with --fault-every-s (default half of it); must "
                      "exceed the service's spectrum staleness limit / --rate");
  command->add_option("--warmup-timeout-s", o->rig.warmup_timeout_s,
                      "wait this long for the service's first risk before the drive");
  command->add_option("--window-s", o->rig.window_s,
                      "figures per window of this many source seconds (0: none)");
  command->add_option("--service-config", o->service_config,
                      "start this build's roll_advisor with this config for the run");
  command->add_option("--service-log", o->service_log,
                      "the started service's log (default: REPORT.service.log)");
  command->add_option("--report", o->report, "JSON report file")->required();
  command->add_option("--domain", o->domain, "DDS domain id (0..230)");
  command->add_option("--transport", o->transport, "shm | udp (UDP on 127.0.0.1 only)");
  command->add_flag("--json", o->json, "print the report as one JSON object");
  command->callback([o] { run(*o); });
}

}  // namespace sas::cli
#endif  // SAS_HAVE_HIL_RIG
