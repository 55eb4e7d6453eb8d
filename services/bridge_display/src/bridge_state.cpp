#include "sas/bridge_display/bridge_state.h"

#include <algorithm>
#include <tuple>

namespace sas::bridge_display {

using roll_advisor::AlertState;

bool revision_is_newer(std::uint32_t candidate, std::uint32_t held) {
  // ALF wraps 99 -> 0 (or 1): a small count right after a high one is the next revision.
  if (held >= 90 && held <= 99 && candidate < 10) return true;
  if (candidate >= 90 && candidate <= 99 && held < 10) return false;
  return candidate > held;
}

AlertUpdate BridgeState::apply(const Alert& alert) {
  const AlertKey key{alert.id, alert.instance};
  auto held = alerts_.find(key);
  if (held == alerts_.end()) {
    alerts_.emplace(key, alert);
    return AlertUpdate::kNew;
  }
  if (alert.revision == held->second.revision) return AlertUpdate::kDuplicate;
  if (!revision_is_newer(alert.revision, held->second.revision)) return AlertUpdate::kOutOfOrder;
  held->second = alert;
  return AlertUpdate::kChanged;
}

bool BridgeState::apply(const RollRisk& risk) {
  if (risk_ && risk.evaluation_id <= risk_->evaluation_id && risk.stamp_ns <= risk_->stamp_ns) {
    return false;
  }
  risk_ = risk;
  return true;
}

bool BridgeState::apply(const PolarLookup& polar) {
  if (polar_ && polar.stamp_ns < polar_->stamp_ns) return false;
  polar_ = polar;
  return true;
}

bool BridgeState::apply(const HealthReport& health) {
  auto held = health_.find(health.service);
  if (held == health_.end()) {
    health_.emplace(health.service, health);
    return true;
  }
  if (health.stamp_ns <= held->second.stamp_ns) return false;
  const bool changed = health.state != held->second.state;
  held->second = health;
  return changed;
}

namespace {

// Unacknowledged (and rectified-unacknowledged) alerts need the officer first.
int attention_rank(AlertState state) {
  switch (state) {
    case AlertState::kActiveUnacknowledged:
      return 0;
    case AlertState::kRectifiedUnacknowledged:
      return 1;
    case AlertState::kActiveSilenced:
      return 2;
    default:
      return 3;
  }
}

}  // namespace

std::vector<Alert> BridgeState::active_alerts() const {
  std::vector<Alert> active;
  for (const auto& [key, alert] : alerts_) {
    if (alert.state != AlertState::kNormal) active.push_back(alert);
  }
  std::sort(active.begin(), active.end(), [](const Alert& a, const Alert& b) {
    // Lower enum value = more urgent priority; newer change first.
    return std::make_tuple(static_cast<int>(a.priority), attention_rank(a.state), -a.last_change_ns,
                           a.id, a.instance) < std::make_tuple(static_cast<int>(b.priority),
                                                               attention_rank(b.state),
                                                               -b.last_change_ns, b.id, b.instance);
  });
  return active;
}

std::optional<AlertKey> BridgeState::selected() const {
  const std::vector<Alert> active = active_alerts();
  if (active.empty()) return std::nullopt;
  if (selected_) {
    for (const Alert& alert : active) {
      if (AlertKey{alert.id, alert.instance} == *selected_) return selected_;
    }
  }
  return AlertKey{active.front().id, active.front().instance};
}

void BridgeState::move_selection(int step) {
  const std::vector<Alert> active = active_alerts();
  if (active.empty()) {
    selected_.reset();
    return;
  }
  const AlertKey current = *selected();
  long index = 0;
  for (std::size_t i = 0; i < active.size(); ++i) {
    if (AlertKey{active[i].id, active[i].instance} == current) index = static_cast<long>(i);
  }
  index = std::clamp(index + step, 0L, static_cast<long>(active.size()) - 1);
  selected_ = AlertKey{active[static_cast<std::size_t>(index)].id,
                       active[static_cast<std::size_t>(index)].instance};
}

std::optional<AlertCommand> BridgeState::command_for_selected(AlertCommandType type, TimeNs now,
                                                              const std::string& source) const {
  const std::optional<AlertKey> key = selected();
  if (!key) return std::nullopt;
  AlertCommand command;
  command.stamp_ns = now;
  command.type = type;
  command.id = key->id;
  command.instance = key->instance;
  command.source = source;
  return command;
}

}  // namespace sas::bridge_display
