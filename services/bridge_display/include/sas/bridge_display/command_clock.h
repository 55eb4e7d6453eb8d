// The time a bridge stamps its alert commands with: the system clock, or, on a replay, the
// simulated time of rt/sys/clock once one has arrived. A `roll_advisor --clock dds` refuses a
// command stamped more than its future limit ahead of its own (simulated) time, so a bridge on
// the system clock could not acknowledge anything during a replay. Used by `sas bridge` in the
// terminal and by the web page's server.
#pragma once

#include <memory>

#include "sas/bridge_display/bridge_link.h"
#include "sas/roll_advisor/clock.h"

namespace sas::bridge_display {

class CommandClock {
 public:
  /// With `from_dds`, a reader of rt/sys/clock on `link`'s participant (`link` must outlive
  /// this clock). Throws std::runtime_error if Fast DDS refuses.
  CommandClock(BridgeLink& link, bool from_dds);
  ~CommandClock();
  CommandClock(const CommandClock&) = delete;
  CommandClock& operator=(const CommandClock&) = delete;

  /// UTC [ns]: the replay's latest time once one arrived, else the system clock's.
  roll_advisor::TimeNs now() const;

 private:
  std::unique_ptr<roll_advisor::DdsClock> dds_;
};

}  // namespace sas::bridge_display
