#include "sas/motion/smith_wavenumber_table.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "sas/core/check.h"
#include "sas/core/units.h"
#include "sas/motion/simplified_section.h"
#include "wet_contour_integrals.h"

namespace sas::motion {

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr std::size_t kMaxDegree = 64;
constexpr double kRemainder = 1e-13;  // of the contour's weight (the header's bound)

// The section's largest distance from O (centreline, calm waterline), which bounds |Z + i s Y|
// on its wet contour at every heel.
double radius_about_o(const hull::Section& section, double draught) {
  double radius = 0.0;
  for (const hull::SectionLoop& loop : section.loops)
    for (const hull::SectionPoint& p : loop)
      radius = std::max(radius, std::hypot(p.y, p.z - draught));
  return radius;
}

// The first degree D whose Chebyshev remainder for e^{z t}, |z| <= bound, is under
// kRemainder: 2 sum_{j > D} 2 (bound/2)^j e^bound / j! (the 2 in front for interpolating at
// the nodes rather than truncating the series), summed as a geometric tail.
std::size_t degree_for(double bound) {
  double term = 2.0 * std::exp(bound);  // 2 (bound/2)^j e^bound / j! at j = 0
  for (std::size_t j = 1; j <= kMaxDegree + 1; ++j) {
    term *= 0.5 * bound / static_cast<double>(j);
    const double ratio = 0.5 * bound / static_cast<double>(j + 1);
    if (ratio < 0.5 && 2.0 * term / (1.0 - ratio) < kRemainder) return j - 1;
  }
  return kMaxDegree + 1;
}

}  // namespace

SmithWavenumberTable::SmithWavenumberTable(const hull::Hull& hull, double draught,
                                           double sin_heading, double k_min, double k_max,
                                           const HullPressureOptions& options)
    : draught_(draught),
      sin_heading_(sin_heading),
      k_min_(k_min),
      k_max_(k_max),
      options_(options) {
  SAS_THROW_UNLESS(std::isfinite(draught) && draught > 0.0,
                   "Smith wave-number table: draught must be > 0 m, got ", draught);
  SAS_THROW_UNLESS(std::isfinite(sin_heading) && std::abs(sin_heading) <= 1.0,
                   "Smith wave-number table: sin_heading must be within [-1, 1], got ",
                   sin_heading);
  SAS_THROW_UNLESS(std::isfinite(k_min) && std::isfinite(k_max) && k_min > 0.0 && k_max > k_min,
                   "Smith wave-number table: the band must have 0 < k_min < k_max, got ", k_min,
                   " and ", k_max, " rad/m");
  SAS_THROW_UNLESS(options.table_heel_step > 0.0 && options.max_table_heel > 0.0 &&
                       options.max_table_heel / options.table_heel_step <= 1000.0,
                   "Smith wave-number table: heel step ", options.table_heel_step,
                   " rad and range ", options.max_table_heel, " rad are not usable");
  double radius = 0.0;
  for (const hull::Section& s : hull.sections()) {
    sections_.push_back(
        options.simplify_tolerance > 0.0 ? simplified_section(s, options.simplify_tolerance) : s);
    radius = std::max(radius, radius_about_o(sections_.back(), draught));
  }
  const double half_band = 0.5 * (k_max - k_min);
  degree_ = degree_for(half_band * radius);
  SAS_THROW_UNLESS(degree_ <= kMaxDegree, "Smith wave-number table: the band ", k_min, "..", k_max,
                   " rad/m is too wide for a series of degree ", kMaxDegree,
                   " on sections of radius ", radius, " m");
  const std::size_t n = degree_ + 1;
  for (std::size_t l = 0; l < n; ++l) {
    const double t = std::cos(kPi * (static_cast<double>(l) + 0.5) / static_cast<double>(n));
    nodes_.push_back(0.5 * (k_max + k_min) + half_band * t);
  }
  heel_count_ =
      2 * static_cast<std::size_t>(std::ceil(options.max_table_heel / options.table_heel_step)) + 1;
  rows_.resize(heel_count_);
  ready_ = std::make_unique<std::atomic<bool>[]>(heel_count_);
  for (std::size_t h = 0; h < heel_count_; ++h) ready_[h].store(false);
}

std::vector<double> SmithWavenumberTable::basis(std::span<const double> k) const {
  const std::size_t n = degree_ + 1, count = k.size();
  std::vector<double> out(n * count);
  for (std::size_t c = 0; c < count; ++c) {
    const double t = std::clamp((2.0 * k[c] - k_max_ - k_min_) / (k_max_ - k_min_), -1.0, 1.0);
    out[c] = 1.0;
    if (n > 1) out[count + c] = t;
    for (std::size_t j = 2; j < n; ++j)
      out[j * count + c] = 2.0 * t * out[(j - 1) * count + c] - out[(j - 2) * count + c];
  }
  return out;
}

void SmithWavenumberTable::ensure_row(std::size_t h) const {
  if (ready_[h].load(std::memory_order_acquire)) return;
  const std::lock_guard lock(fill_);
  if (ready_[h].load(std::memory_order_relaxed)) return;
  const std::size_t n = degree_ + 1;
  // c_j = (2 - [j = 0]) / n sum_l F(k_l) cos(pi j (l + 1/2) / n) at the Chebyshev nodes.
  RowMajor transform(n, n);
  for (std::size_t l = 0; l < n; ++l)
    for (std::size_t j = 0; j < n; ++j)
      transform(static_cast<Eigen::Index>(l), static_cast<Eigen::Index>(j)) =
          (j == 0 ? 1.0 : 2.0) / static_cast<double>(n) *
          std::cos(kPi * static_cast<double>(j) * (static_cast<double>(l) + 0.5) /
                   static_cast<double>(n));
  std::vector<double> ks(n);
  for (std::size_t l = 0; l < n; ++l) ks[l] = nodes_[l] * sin_heading_;
  wet_contour::ExponentialIntegrals exponential(nodes_, ks);
  const double heel = -options_.max_table_heel + static_cast<double>(h) * options_.table_heel_step;
  std::vector<wet_contour::WetEdge> edges;
  RowMajor values(6, n);
  rows_[h] = std::make_unique<double[]>(sections_.size() * 6 * n);
  for (std::size_t i = 0; i < sections_.size(); ++i) {
    wet_contour::wet_edges(sections_[i], draught_, heel, edges);
    exponential.integrate(edges, values.data());
    Eigen::Map<RowMajor> coefficients(&rows_[h][i * 6 * n], 6, static_cast<Eigen::Index>(n));
    coefficients.noalias() = values * transform;
  }
  ready_[h].store(true, std::memory_order_release);
}

void SmithWavenumberTable::evaluate(std::size_t heel_row, std::size_t station,
                                    std::span<const double> basis, std::size_t count,
                                    double* out) const {
  SAS_DEMAND(heel_row < heel_count_ && station < sections_.size() &&
             basis.size() == (degree_ + 1) * count);
  ensure_row(heel_row);
  const auto n = static_cast<Eigen::Index>(degree_ + 1);
  const Eigen::Map<const RowMajor> coefficients(&rows_[heel_row][station * 6 * (degree_ + 1)], 6,
                                                n);
  const Eigen::Map<const RowMajor> t(basis.data(), n, static_cast<Eigen::Index>(count));
  Eigen::Map<RowMajor>(out, 6, static_cast<Eigen::Index>(count)).noalias() = coefficients * t;
}

}  // namespace sas::motion
