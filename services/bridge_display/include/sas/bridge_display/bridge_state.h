// What the bridge display knows: the alert table (by id and instance, newest revision wins), the
// latest roll risk, polar lookup and service health, and which alert the officer selected. Pure
// state: no DDS, no clock, no terminal; the DDS link feeds it and the renderers read it.
#pragma once

#include <compare>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sas/roll_advisor/outputs.h"

namespace sas::bridge_display {

using roll_advisor::Alert;
using roll_advisor::AlertCommand;
using roll_advisor::AlertCommandType;
using roll_advisor::HealthReport;
using roll_advisor::PolarLookup;
using roll_advisor::RollRisk;
using roll_advisor::TimeNs;

struct AlertKey {
  std::uint32_t id = 0;
  std::uint32_t instance = 0;
  auto operator<=>(const AlertKey&) const = default;
};

/// What one alert message did to the table.
enum class AlertUpdate {
  kNew,         // first message of this id and instance
  kChanged,     // a newer revision
  kDuplicate,   // the revision already held (a repeat): ignored
  kOutOfOrder,  // an older revision than the one held: ignored
};

/// True when revision `candidate` is newer than `held`. Revisions increase by one per change;
/// ALF counts wrap at 99, so a small count after one of 90 or more is newer (a wrap), and
/// otherwise a larger count is newer.
bool revision_is_newer(std::uint32_t candidate, std::uint32_t held);

class BridgeState {
 public:
  /// Applies an alert message. Only kNew and kChanged modify the table.
  AlertUpdate apply(const Alert& alert);
  /// Keeps the risk unless it is older than the held one: ignored when neither its evaluation id
  /// nor its stamp is newer (a restarted service counts ids from 1 again, with later stamps).
  /// Returns whether it was kept.
  bool apply(const RollRisk& risk);
  /// Keeps the polar when its stamp is not older than the held one.
  bool apply(const PolarLookup& polar);
  /// Keeps the report of its service when its stamp is newer; returns whether that service's
  /// state changed (what a one-line feed prints; the reason carries ages that change every
  /// report, and the system alerts name each problem anyway).
  bool apply(const HealthReport& health);

  /// Alerts not in state normal, most urgent first: priority, then unacknowledged before
  /// acknowledged, then the most recent change first, then by key.
  std::vector<Alert> active_alerts() const;
  /// Every alert known, normal ones included (their revisions guard against old messages).
  const std::map<AlertKey, Alert>& alerts() const { return alerts_; }

  const std::optional<RollRisk>& risk() const { return risk_; }
  const std::optional<PolarLookup>& polar() const { return polar_; }
  const std::map<std::string, HealthReport>& health() const { return health_; }

  /// The selected active alert; the most urgent one when none was chosen or it cleared.
  std::optional<AlertKey> selected() const;
  /// Moves the selection `step` places down (positive) or up (negative) the active list,
  /// stopping at its ends.
  void move_selection(int step);

  /// The command `type` for the selected alert, issued at `now` by workstation `source`
  /// ("bridge..." is the task station, which category A alerts require); none when no alert
  /// is active.
  std::optional<AlertCommand> command_for_selected(AlertCommandType type, TimeNs now,
                                                   const std::string& source) const;

 private:
  std::map<AlertKey, Alert> alerts_;
  std::optional<RollRisk> risk_;
  std::optional<PolarLookup> polar_;
  std::map<std::string, HealthReport> health_;
  std::optional<AlertKey> selected_;
};

}  // namespace sas::bridge_display
