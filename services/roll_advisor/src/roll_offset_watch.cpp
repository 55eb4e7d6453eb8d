#include "sas/roll_advisor/roll_offset_watch.h"

#include <cmath>

#include "sas/core/check.h"

namespace sas::roll_advisor {

RollOffsetWatch::RollOffsetWatch(const RollOffsetWatchSettings& settings) : settings_(settings) {
  SAS_THROW_UNLESS(settings.window_s > 0.0, "roll offset watch: window_s must be > 0 s, got ",
                   settings.window_s);
  SAS_THROW_UNLESS(settings.max_change_deg > 0.0,
                   "roll offset watch: max_change_deg must be > 0 deg, got ",
                   settings.max_change_deg);
}

void RollOffsetWatch::reset() { seconds_.clear(); }

std::string RollOffsetWatch::add(TimeNs stamp, double roll_deg) {
  const std::int64_t second = stamp / static_cast<TimeNs>(kNsPerSecond);
  if (seconds_.empty() || seconds_.back().index != second) seconds_.push_back({second, 0.0, 0});
  seconds_.back().sum += roll_deg;
  ++seconds_.back().count;
  const auto window = static_cast<std::int64_t>(std::ceil(settings_.window_s));
  while (seconds_.front().index <= second - 2 * window) seconds_.pop_front();
  // Both windows must be there (most of their seconds with samples) before they are compared.
  const std::int64_t split = second - window;  // seconds after it are the recent window
  double recent_sum = 0.0, older_sum = 0.0;
  int recent_n = 0, older_n = 0, recent_seconds = 0, older_seconds = 0;
  for (const Second& s : seconds_) {
    if (s.index > split) {
      recent_sum += s.sum;
      recent_n += s.count;
      ++recent_seconds;
    } else {
      older_sum += s.sum;
      older_n += s.count;
      ++older_seconds;
    }
  }
  if (recent_seconds < window * 3 / 4 || older_seconds < window * 3 / 4) return "";
  const double older = older_sum / older_n, recent = recent_sum / recent_n;
  if (std::abs(recent - older) <= settings_.max_change_deg) return "";
  return sas::detail::concat("mean roll_deg moved from ", std::round(older * 10.0) / 10.0, " to ",
                             std::round(recent * 10.0) / 10.0, " deg within ", settings_.window_s,
                             " s: a drifting offset");
}

}  // namespace sas::roll_advisor
