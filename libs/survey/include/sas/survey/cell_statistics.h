// The statistics a polar cell keeps over its realisations (the runs of one sea state, heading
// and speed that differ only in the random phases of the waves): the worst and the mean maximum
// roll, the 95th percentile of the maximum, the probability that the maximum over the run's
// duration exceeds each threshold, and the earliest time of first exceedance. Degrees and seconds
// as in the report table; pure arithmetic, no I/O.
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace sas::survey {

struct CellStatistics {
  double max_deg = 0.0;   ///< worst maximum roll over realisations
  double mean_deg = 0.0;  ///< mean of the maxima
  double p95_deg = 0.0;   ///< 95th percentile of the maxima (percentile())
  /// Per threshold, the fraction of realisations whose maximum exceeds it (strictly): the
  /// empirical estimate of P(max roll over the duration > threshold), in steps of 1/n.
  std::vector<double> exceedance_probability;
  /// Earliest first exceedance of the run threshold over realisations [s]; empty: none.
  std::optional<double> first_exceedance_s;
};

/// The q-quantile (0..1) of `values` (not empty), linear between order statistics: the sorted
/// values x_0..x_{n-1}, h = (n - 1) q, x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h))
/// (Hyndman and Fan's definition 7, the default of R and NumPy).
double percentile(std::vector<double> values, double q);

/// The statistics of one cell: `maxima` (one per realisation, not empty, finite),
/// `first_exceedances` (the same length: each realisation's first exceedance of the run
/// threshold) and the thresholds of exceedance_probability [deg].
CellStatistics cell_statistics(std::span<const double> maxima,
                               std::span<const std::optional<double>> first_exceedances,
                               std::span<const double> thresholds_deg);

}  // namespace sas::survey
