// Watches the measured roll for a drifting offset (issue 24: a motion sensor whose roll
// reference drifts, e.g. a failing gyro or a levelling error building up): the mean roll over
// the last `window_s` against the mean over the `window_s` before it. A ship's mean heel moves
// slowly (loading, wind, a turn), and the mean of a rolling ship over two minutes carries at
// most A T / (pi W) of its oscillation (0.9 deg for 15 deg at 22 s over 120 s), so a change of
// more than `max_change_deg` between the two windows is the sensor's, not the ship's. A
// constant offset cannot be seen this way; only its drift.
#pragma once

#include <cstdint>
#include <deque>
#include <string>

#include "sas/roll_advisor/clock.h"

namespace sas::roll_advisor {

struct RollOffsetWatchSettings {
  double window_s = 120.0;      // [s], > 0
  double max_change_deg = 3.0;  // [deg], > 0
};

class RollOffsetWatch {
 public:
  explicit RollOffsetWatch(const RollOffsetWatchSettings& settings = {});
  /// Adds a sample (stamps increasing) and returns "" while the offset holds still, else why
  /// not ("mean roll_deg moved from -0.1 to 3.4 deg within 120 s: a drifting offset").
  std::string add(TimeNs stamp, double roll_deg);
  /// Forgets the history (a new source, a gap).
  void reset();

 private:
  struct Second {
    std::int64_t index = 0;  // whole seconds of the stamp
    double sum = 0.0;
    int count = 0;
  };
  RollOffsetWatchSettings settings_;
  std::deque<Second> seconds_;  // the last 2 windows, one entry per second with samples
};

}  // namespace sas::roll_advisor
