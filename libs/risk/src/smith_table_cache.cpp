#include "sas/risk/smith_table_cache.h"

#include <algorithm>

namespace sas::risk {

std::shared_ptr<const motion::SmithWavenumberTable> SmithTableCache::get(
    const hull::Hull& hull, double draught, double sin_heading, double k_min, double k_max,
    const motion::HullPressureOptions& options) {
  const std::lock_guard lock(mutex_);
  ++uses_;
  for (Entry& e : entries_) {
    const motion::SmithWavenumberTable& t = *e.table;
    if (t.draught() == draught && t.sin_heading() == sin_heading && t.k_min() == k_min &&
        t.k_max() == k_max && t.options() == options) {
      e.last_use = uses_;
      return e.table;
    }
  }
  if (entries_.size() == kCapacity)
    entries_.erase(
        std::min_element(entries_.begin(), entries_.end(),
                         [](const Entry& a, const Entry& b) { return a.last_use < b.last_use; }));
  // Members still holding a dropped table keep it until they finish.
  entries_.push_back({std::make_shared<const motion::SmithWavenumberTable>(
                          hull, draught, sin_heading, k_min, k_max, options),
                      uses_});
  return entries_.back().table;
}

std::size_t SmithTableCache::size() const {
  const std::lock_guard lock(mutex_);
  return entries_.size();
}

}  // namespace sas::risk
