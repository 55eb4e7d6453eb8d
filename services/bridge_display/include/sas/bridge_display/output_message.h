// One output of the roll advisor as the bridge receives it: the plain struct of
// sas/roll_advisor/outputs.h (converted from its DDS sample) and when it arrived.
#pragma once

#include <variant>

#include "sas/roll_advisor/outputs.h"

namespace sas::bridge_display {

using OutputMessage = std::variant<roll_advisor::Alert, roll_advisor::RollRisk,
                                   roll_advisor::PolarLookup, roll_advisor::HealthReport>;

struct ReceivedMessage {
  OutputMessage message;
  roll_advisor::TimeNs arrival_ns = 0;  ///< UTC [ns] when the listener got it
};

}  // namespace sas::bridge_display
