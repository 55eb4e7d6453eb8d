#include "sas/survey/cell_statistics.h"

#include <algorithm>
#include <cmath>

#include "sas/core/check.h"

namespace sas::survey {

double percentile(std::vector<double> values, double q) {
  SAS_DEMAND(!values.empty() && q >= 0.0 && q <= 1.0);
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * q;
  const auto low = static_cast<std::size_t>(std::floor(h));
  const std::size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (h - static_cast<double>(low)) * (values[high] - values[low]);
}

CellStatistics cell_statistics(std::span<const double> maxima,
                               std::span<const std::optional<double>> first_exceedances,
                               std::span<const double> thresholds_deg) {
  SAS_DEMAND(!maxima.empty() && first_exceedances.size() == maxima.size());
  CellStatistics out;
  out.max_deg = *std::max_element(maxima.begin(), maxima.end());
  double sum = 0.0;
  for (double m : maxima) sum += m;
  const auto n = static_cast<double>(maxima.size());
  out.mean_deg = sum / n;
  out.p95_deg = percentile({maxima.begin(), maxima.end()}, 0.95);
  for (double threshold : thresholds_deg) {
    const auto above = std::count_if(maxima.begin(), maxima.end(),
                                     [threshold](double m) { return m > threshold; });
    out.exceedance_probability.push_back(static_cast<double>(above) / n);
  }
  for (const std::optional<double>& t : first_exceedances)
    if (t && (!out.first_exceedance_s || *t < *out.first_exceedance_s)) out.first_exceedance_s = t;
  return out;
}

}  // namespace sas::survey
