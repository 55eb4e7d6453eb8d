#include "sas/bridge_display/command_clock.h"

namespace sas::bridge_display {

CommandClock::CommandClock(BridgeLink& link, bool from_dds) {
  if (from_dds) dds_ = std::make_unique<roll_advisor::DdsClock>(link.participant());
}

CommandClock::~CommandClock() = default;

roll_advisor::TimeNs CommandClock::now() const {
  if (dds_ && dds_->messages() > 0) return dds_->now();
  return roll_advisor::SystemClock().now();
}

}  // namespace sas::bridge_display
