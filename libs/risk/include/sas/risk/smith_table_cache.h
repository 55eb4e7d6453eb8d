// The Smith wave-number tables of one assessed ship (sas/motion/smith_wavenumber_table.h), one
// per relative heading of a long-crested sea: every member of an ensemble on that heading, every
// alternative speed on it, and the next evaluation of the same course share one, so a ship on a
// steady course integrates its Smith table once rather than once per member. The 16 most
// recently used are kept (each row a table has reached holds 6 x (degree + 1) coefficients per
// station, some 80 kB on the C11 proxy; a run reaches about 16 of 49 rows).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "sas/hull/hull.h"
#include "sas/motion/smith_wavenumber_table.h"

namespace sas::risk {

class SmithTableCache {
 public:
  static constexpr std::size_t kCapacity = 16;

  /// The table for these arguments (SmithWavenumberTable's), made on first request. Thread-safe.
  std::shared_ptr<const motion::SmithWavenumberTable> get(
      const hull::Hull& hull, double draught, double sin_heading, double k_min, double k_max,
      const motion::HullPressureOptions& options);

  std::size_t size() const;

 private:
  struct Entry {
    std::shared_ptr<const motion::SmithWavenumberTable> table;
    std::uint64_t last_use = 0;
  };
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
  std::uint64_t uses_ = 0;
};

}  // namespace sas::risk
