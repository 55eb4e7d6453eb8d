// The Smith-correction integrals of sas/motion/hull_pressure_model.h as functions of the wave
// number, for waves that all meet the ship at one relative heading (a long-crested sea): per
// station and heel, a Chebyshev series in k over a band, shared by every realisation of that
// sea on that heading.
//
// Why: each member of a roll-risk ensemble draws its own wave frequencies, so its pressure
// model integrated its own Smith table (an exponential, a sine and a cosine per wet edge, per
// component, per station and heel row): a quarter of a 600 s member. The integrals
//   F(k) = int e^{k (Z + i s Y)} w(l) dl   (s = sin mu, w the normal or its moment)
// are entire in k. Over [k_min, k_max], k = m + r t with t in [-1, 1], e^{k c} = e^{m c}
// e^{r c t} has the Chebyshev coefficients 2 e^{m c} I_j(r c) (modified Bessel functions), and
// |I_j(z)| <= (|z|/2)^j e^{|z|} / j!, with |e^{m c}| <= 1 below the surface and |c| at most
// the section's radius about O. The degree is the first whose remainder bound is under 1e-13
// of the contour's weight, so a row evaluated from the series equals the direct integral to
// rounding. Each heel row is integrated once (at degree + 1 Chebyshev nodes with the exact
// closed forms of wet_contour_integrals.h) when a member first reaches it; a member then gets
// its own row by one small matrix product per station.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "sas/core/constants.h"
#include "sas/hull/hull.h"
#include "sas/motion/hull_pressure_model.h"

namespace sas::motion {

class SmithWavenumberTable {
 public:
  /// For the stations of `hull` at calm `draught` [m] (as HullPressureModel simplifies them
  /// with `options`), waves at relative heading with sine `sin_heading`, and wave numbers in
  /// [k_min, k_max] [rad/m]. Throws sas::InputError on a bad band or a band too wide for a
  /// series of degree 64.
  SmithWavenumberTable(const hull::Hull& hull, double draught, double sin_heading, double k_min,
                       double k_max, const HullPressureOptions& options);

  double draught() const { return draught_; }
  double sin_heading() const { return sin_heading_; }
  double k_min() const { return k_min_; }
  double k_max() const { return k_max_; }
  const HullPressureOptions& options() const { return options_; }
  std::size_t station_count() const { return sections_.size(); }
  std::size_t heel_count() const { return heel_count_; }
  /// The series' degree (its number of coefficients less one).
  std::size_t degree() const { return degree_; }

  /// The Chebyshev polynomials T_j at the wave numbers `k` (each within the band), row j of
  /// (degree + 1) rows of k.size(): the member's half of every row it evaluates.
  std::vector<double> basis(std::span<const double> k) const;

  /// Writes the Smith integrals of `station` at heel row `heel_row` for the n wave numbers of
  /// `basis` (from basis()) into out[(part * 3 + m) * n + j], the layout of the pressure
  /// model's table. Integrates the heel row first if no member has reached it. Thread-safe.
  void evaluate(std::size_t heel_row, std::size_t station, std::span<const double> basis,
                std::size_t n, double* out) const;

 private:
  void ensure_row(std::size_t heel_row) const;

  double draught_, sin_heading_, k_min_, k_max_;
  HullPressureOptions options_;
  std::vector<hull::Section> sections_;  // simplified as the pressure model's
  std::size_t heel_count_ = 0, degree_ = 0;
  std::vector<double> nodes_;  // k at the Chebyshev nodes
  // rows_[heel][(station * 6 + quantity) * (degree + 1) + j], allocated when first integrated
  // (a run reaches about a third of the rows).
  mutable std::vector<std::unique_ptr<double[]>> rows_;
  mutable std::mutex fill_;
  std::unique_ptr<std::atomic<bool>[]> ready_;  // [heel]
};

}  // namespace sas::motion
