// Latencies the rig measures, from the service's outputs alone. The rig stamps every input with
// the system clock at the moment it publishes it, so an input's stamp is its publication time
// and a risk names the inputs it used (spectrum_stamp_ns, nav_stamp_ns):
//  - risk latency: arrival of a risk - publication of the input that triggered its evaluation:
//    the spectrum when the risk used a newer spectrum than the risk before, else the nav sample;
//    a risk of the current condition alone (alternatives_evaluated 0) counts here, and the
//    complete risk of the same evaluation that follows (same input stamps, alternatives
//    evaluated) does not count again;
//  - alternatives latency: arrival of a complete risk (alternatives_evaluated > 0) - the same
//    triggering input's publication;
//  - a risk that arrives before the drive (on_warmup_risk) counts nowhere, but the complete
//    risk of its evaluation that arrives during the drive counts as alternatives latency only;
//  - input-to-alert latency: arrival of a roll alert that rises (first active, or a more urgent
//    priority) - publication of the triggering input of the risk that raised it (the latest risk
//    stamped no later than the alert's last change).
// Pure; times UTC [ns] from one clock (the rig and the service on one machine).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "sas/roll_advisor/outputs.h"

namespace sas::hil_rig {

/// Nearest-rank percentiles [ms] of a set of latencies; all 0 with count 0.
struct LatencySummary {
  int count = 0;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
};
LatencySummary summarize_ms(std::vector<double> latencies_ms);

class LatencyTracker {
 public:
  void on_risk(const roll_advisor::RollRisk& risk, roll_advisor::TimeNs arrival_ns);
  /// A risk before the drive: no latency, but its evaluation's complete risk is known as such.
  void on_warmup_risk(const roll_advisor::RollRisk& risk);
  void on_alert(const roll_advisor::Alert& alert, roll_advisor::TimeNs arrival_ns);

  LatencySummary risk_latency() const;
  LatencySummary alternatives_latency() const;
  /// Risks seen so far, and the latency of those from the `first`-th on (a window of a soak).
  std::size_t risk_count() const { return risk_latency_ms_.size(); }
  const std::vector<double>& risk_latencies_ms() const { return risk_latency_ms_; }
  LatencySummary risk_latency_since(std::size_t first) const;
  /// Over roll alerts raised by a risk the rig saw.
  LatencySummary input_to_alert_latency() const;
  int roll_alert_raises() const { return static_cast<int>(raises_.size()); }
  /// Risks triggered by a new spectrum / by navigation.
  int spectrum_triggered() const { return spectrum_triggered_; }
  int nav_triggered() const { return nav_triggered_; }

 private:
  struct Raise {
    roll_advisor::TimeNs last_change_ns;
    roll_advisor::TimeNs arrival_ns;
  };
  // Risk stamp -> publication time of its triggering input.
  std::map<roll_advisor::TimeNs, roll_advisor::TimeNs> trigger_by_risk_stamp_;
  std::vector<double> risk_latency_ms_;
  std::vector<Raise> raises_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, roll_advisor::Alert> roll_alerts_;
  std::vector<double> alternatives_latency_ms_;
  roll_advisor::TimeNs last_spectrum_stamp_ = 0;
  // The previous risk's inputs and trigger: a complete risk for the same inputs that follows a
  // current-only one is the same evaluation's.
  struct Previous {
    roll_advisor::TimeNs nav = 0, spectrum = 0, loading = 0, trigger = 0;
    bool current_only = false;
  };
  Previous previous_;
  int spectrum_triggered_ = 0;
  int nav_triggered_ = 0;
};

}  // namespace sas::hil_rig
