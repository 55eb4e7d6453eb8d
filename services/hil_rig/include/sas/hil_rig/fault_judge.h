// Whether the roll advisor reported each injected fault, from what it published during the
// fault's window [start, end + grace] (rig seconds): its rt/sys/health reports and its system
// alerts. What counts as reported, per fault:
//   stale-radar        rt/env/wave_spectrum in state stale, or an active system alert naming
//                      rt/env/wave_spectrum and "stale";
//   invalid-heading    rt/nav/state rejections above the count before the fault with a last
//                      rejection naming heading_deg, or an active system alert on rt/nav/state
//                      "invalid";
//   duplicate,
//   out-of-order       rt/nav/state rejections above the count before the fault with a last
//                      rejection "out of order", or the invalid-input system alert;
//   publisher-restart  rt/nav/state stale or its DDS deadline misses above the count before the
//                      fault, or an active system alert naming rt/nav/state and "stale";
//   frozen-attitude,
//   attitude-spike,
//   roll-drift         rt/nav/attitude rejections above the count before the fault with a last
//                      rejection saying "frozen", "spike" or "drifting offset".
// The first health evidence and the first matching alert are both kept; detection time is the
// earlier. Pure: times come in with the messages.
#pragma once

#include <string>
#include <vector>

#include "sas/hil_rig/fault_schedule.h"
#include "sas/roll_advisor/outputs.h"

namespace sas::hil_rig {

struct FaultOutcome {
  Fault fault;
  bool reported = false;
  double detected_after_s = 0.0;  ///< from the fault's start to the first evidence, NaN = none
  std::string health_evidence;    ///< what rt/sys/health said, "" = nothing
  std::string alert_evidence;     ///< the system alert, "" = none
};

class FaultJudge {
 public:
  /// `grace_s` (>= 0): how long after a fault ends its evidence still counts.
  FaultJudge(std::vector<Fault> schedule, double grace_s);

  void on_health(const roll_advisor::HealthReport& health, double t_s);
  void on_alert(const roll_advisor::Alert& alert, double t_s);

  const std::vector<FaultOutcome>& outcomes() const { return outcomes_; }

 private:
  struct Baseline {
    unsigned long long nav_rejected = 0;
    unsigned long long nav_deadline_misses = 0;
    unsigned long long attitude_rejected = 0;
    unsigned long long nav_duplicates = 0;
  };
  std::vector<FaultOutcome> outcomes_;
  std::vector<Baseline> baselines_;
  double grace_s_;
};

}  // namespace sas::hil_rig
