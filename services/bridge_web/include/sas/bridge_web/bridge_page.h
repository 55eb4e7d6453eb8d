// The page's side of the bridge: the display state (sas::bridge_display::BridgeState, the same
// one `sas bridge` keeps), a short trend of predicted maximum roll, and the texts the browsers
// get: a snapshot for a new page, then one numbered update per change (seq 1, 2, ...: a page
// drops an update it already has from its snapshot and sees a gap as a loss). Turns a page's
// command text into an alert command, refusing what BAM forbids. Pure: no DDS, no clock, no
// sockets; not thread-safe (BridgeWebService serialises the calls).
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sas/bridge_display/bridge_state.h"
#include "sas/bridge_display/output_message.h"
#include "sas/bridge_web/page_json.h"

namespace sas::bridge_web {

/// A page's command, or why it was refused (the text names the field and the value).
struct CommandRefusal {
  std::string text;
};
using CommandDecision = std::variant<roll_advisor::AlertCommand, CommandRefusal>;

class BridgePage {
 public:
  /// `trend_length`: risk evaluations kept for the trend (>= 1). `source`: the workstation name
  /// sent with commands ("bridge..." = the task station, which category A alerts require).
  explicit BridgePage(std::size_t trend_length = 60, std::string source = "bridge-web");

  /// Applies a received message; returns the update text for the browsers when it changed what
  /// they show (a repeat, an older revision or an older risk gives none).
  std::optional<std::string> apply(const bridge_display::ReceivedMessage& received);

  /// The texts a new page gets: one snapshot (risk, alerts not normal, polar, health, trend,
  /// and the seq it includes) then the current status.
  std::vector<std::string> snapshot(TimeNs now_ns, bool service_matched) const;

  /// The heartbeat (not numbered): server time, when data last came, whether it is stale (none
  /// for `stale_after_s`), whether the service's endpoints are matched.
  std::string status(TimeNs now_ns, bool service_matched) const;

  /// Decides on a page's command {"command": "acknowledge" | "silence", "id": N,
  /// "instance": N} issued at `now_ns`.
  CommandDecision command(const std::string& text, TimeNs now_ns) const;
  /// The reply to the page that sent the command.
  static std::string command_result(const CommandDecision& decision, bool sent);

  std::uint64_t seq() const { return seq_; }
  const bridge_display::BridgeState& state() const { return state_; }
  void set_stale_after_s(double seconds) { stale_after_s_ = seconds; }

 private:
  std::string numbered(const char* kind, const char* key, const io::JsonObject& value);

  bridge_display::BridgeState state_;
  std::map<bridge_display::AlertKey, TimeNs> alert_arrivals_;
  TimeNs risk_arrival_ns_ = 0;
  std::deque<TrendPoint> trend_;
  std::size_t trend_length_;
  std::string source_;
  std::uint64_t seq_ = 0;
  TimeNs last_data_ns_ = 0;
  double stale_after_s_ = 5.0;
};

}  // namespace sas::bridge_web
