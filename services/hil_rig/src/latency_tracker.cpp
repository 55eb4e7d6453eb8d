#include "sas/hil_rig/latency_tracker.h"

#include <algorithm>
#include <cmath>

namespace sas::hil_rig {

using roll_advisor::AlertOrigin;
using roll_advisor::AlertState;
using roll_advisor::TimeNs;

namespace {

double ms_between(TimeNs from, TimeNs to) { return static_cast<double>(to - from) / 1e6; }

// Nearest rank: the smallest value with at least p of the set at or below it.
double nearest_rank(const std::vector<double>& sorted, double p) {
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(sorted.size())));
  return sorted[std::max<std::size_t>(rank, 1) - 1];
}

}  // namespace

LatencySummary summarize_ms(std::vector<double> latencies_ms) {
  LatencySummary summary;
  if (latencies_ms.empty()) return summary;
  std::sort(latencies_ms.begin(), latencies_ms.end());
  summary.count = static_cast<int>(latencies_ms.size());
  summary.p50_ms = nearest_rank(latencies_ms, 0.50);
  summary.p99_ms = nearest_rank(latencies_ms, 0.99);
  summary.max_ms = latencies_ms.back();
  return summary;
}

void LatencyTracker::on_risk(const roll_advisor::RollRisk& risk, TimeNs arrival_ns) {
  const bool complete = risk.alternatives_evaluated > 0;
  if (complete && previous_.current_only && risk.nav_stamp_ns == previous_.nav &&
      risk.spectrum_stamp_ns == previous_.spectrum && risk.loading_stamp_ns == previous_.loading) {
    // The alternatives of the evaluation whose current risk came before.
    trigger_by_risk_stamp_[risk.stamp_ns] = previous_.trigger;
    alternatives_latency_ms_.push_back(ms_between(previous_.trigger, arrival_ns));
    previous_.current_only = false;
    return;
  }
  TimeNs trigger = risk.nav_stamp_ns;
  if (risk.spectrum_stamp_ns != last_spectrum_stamp_) {
    trigger = risk.spectrum_stamp_ns;
    ++spectrum_triggered_;
  } else {
    ++nav_triggered_;
  }
  last_spectrum_stamp_ = risk.spectrum_stamp_ns;
  trigger_by_risk_stamp_[risk.stamp_ns] = trigger;
  risk_latency_ms_.push_back(ms_between(trigger, arrival_ns));
  if (complete) alternatives_latency_ms_.push_back(ms_between(trigger, arrival_ns));
  previous_ = {risk.nav_stamp_ns, risk.spectrum_stamp_ns, risk.loading_stamp_ns, trigger,
               !complete};
}

void LatencyTracker::on_warmup_risk(const roll_advisor::RollRisk& risk) {
  last_spectrum_stamp_ = risk.spectrum_stamp_ns;
  const TimeNs trigger = std::max(risk.nav_stamp_ns, risk.spectrum_stamp_ns);
  previous_ = {risk.nav_stamp_ns, risk.spectrum_stamp_ns, risk.loading_stamp_ns, trigger,
               risk.alternatives_evaluated == 0};
}

void LatencyTracker::on_alert(const roll_advisor::Alert& alert, TimeNs arrival_ns) {
  if (alert.origin != AlertOrigin::kRoll) return;
  const auto key = std::make_pair(alert.id, alert.instance);
  const auto held = roll_alerts_.find(key);
  const bool active =
      alert.state != AlertState::kNormal && alert.state != AlertState::kRectifiedUnacknowledged;
  bool rises = false;
  if (held == roll_alerts_.end()) {
    rises = active;
  } else if (alert.revision != held->second.revision) {
    const bool was_active = held->second.state != AlertState::kNormal &&
                            held->second.state != AlertState::kRectifiedUnacknowledged;
    // Lower enum value = more urgent.
    rises = active && (!was_active ||
                       static_cast<int>(alert.priority) < static_cast<int>(held->second.priority));
  }
  roll_alerts_[key] = alert;
  if (rises) raises_.push_back({alert.last_change_ns, arrival_ns});
}

LatencySummary LatencyTracker::risk_latency() const { return summarize_ms(risk_latency_ms_); }

LatencySummary LatencyTracker::alternatives_latency() const {
  return summarize_ms(alternatives_latency_ms_);
}

LatencySummary LatencyTracker::risk_latency_since(std::size_t first) const {
  if (first >= risk_latency_ms_.size()) return {};
  return summarize_ms(std::vector<double>(
      risk_latency_ms_.begin() + static_cast<std::ptrdiff_t>(first), risk_latency_ms_.end()));
}

LatencySummary LatencyTracker::input_to_alert_latency() const {
  // Resolved at the end: the risk and its alert arrive on different listener threads.
  std::vector<double> latencies;
  for (const Raise& raise : raises_) {
    auto after = trigger_by_risk_stamp_.upper_bound(raise.last_change_ns);
    if (after == trigger_by_risk_stamp_.begin()) continue;  // raised by a risk the rig missed
    latencies.push_back(ms_between(std::prev(after)->second, raise.arrival_ns));
  }
  return summarize_ms(latencies);
}

}  // namespace sas::hil_rig
