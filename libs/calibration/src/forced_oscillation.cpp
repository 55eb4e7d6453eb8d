#include "sas/calibration/forced_oscillation.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "sas/core/check.h"
#include "sas/core/units.h"

namespace sas::calibration {

namespace {

constexpr double kTolerance = 0.01;      // periods agree to 1 % when the noise allows
constexpr double kStandardErrors = 4.0;  // or to this many of their standard errors
constexpr std::size_t kMinimumPeriods = 5;
constexpr std::size_t kMinimumSamplesPerPeriod = 8;

void check_record(std::span<const double> time, std::span<const double> motion,
                  std::span<const double> force, const ForcedOscillationInput& input) {
  SAS_THROW_UNLESS(time.size() == motion.size() && time.size() == force.size(),
                   "forced oscillation: ", time.size(), " times, ", motion.size(), " motion and ",
                   force.size(), " force values");
  SAS_THROW_UNLESS(time.size() >= 20, "forced oscillation: the record has ", time.size(),
                   " samples; at least 20 are needed");
  for (std::size_t i = 0; i < time.size(); ++i) {
    SAS_THROW_UNLESS(std::isfinite(time[i]), "forced oscillation: time at row ", i,
                     " is not finite");
    SAS_THROW_UNLESS(std::isfinite(motion[i]), "forced oscillation: motion at row ", i,
                     " is not finite");
    SAS_THROW_UNLESS(std::isfinite(force[i]), "forced oscillation: force at row ", i,
                     " is not finite");
    SAS_THROW_UNLESS(i == 0 || time[i] > time[i - 1],
                     "forced oscillation: time is not increasing at row ", i, " (", time[i],
                     " s after ", time[i > 0 ? i - 1 : 0], " s)");
  }
  SAS_THROW_UNLESS(std::isfinite(input.inertia) && input.inertia >= 0.0,
                   "forced oscillation: inertia must be >= 0, got ", input.inertia);
  SAS_THROW_UNLESS(std::isfinite(input.restoring) && input.restoring >= 0.0,
                   "forced oscillation: restoring must be >= 0, got ", input.restoring);
}

// Upward crossings of the motion about its mean, once it has passed 30 % of its range below,
// linearly interpolated.
std::vector<double> upward_crossings(std::span<const double> time, std::span<const double> x,
                                     double mean, double half_range) {
  std::vector<double> out;
  bool armed = false;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (x[i - 1] - mean < -0.3 * half_range) armed = true;
    const double a = x[i - 1] - mean, b = x[i] - mean;
    if (armed && a < 0.0 && b >= 0.0) {
      out.push_back(time[i - 1] + (time[i] - time[i - 1]) * a / (a - b));
      armed = false;
    }
  }
  return out;
}

struct HarmonicFit {
  std::complex<double> motion, force;  // X, F (e^{i w t} convention)
  double force_residual_ss = 0.0, force_total_ss = 0.0, motion_residual_ss = 0.0;
  std::size_t samples = 0;
};

// Least squares of mean + a cos(w t) + b sin(w t) for both channels over [t0, t1).
HarmonicFit harmonic_fit(std::span<const double> time, std::span<const double> motion,
                         std::span<const double> force, double omega, double t0, double t1) {
  const auto first =
      static_cast<std::size_t>(std::lower_bound(time.begin(), time.end(), t0) - time.begin());
  const auto last =
      static_cast<std::size_t>(std::lower_bound(time.begin(), time.end(), t1) - time.begin());
  HarmonicFit fit;
  fit.samples = last - first;
  if (fit.samples < 3) return fit;
  const auto n = static_cast<Eigen::Index>(fit.samples);
  Eigen::MatrixXd a(n, 3);
  Eigen::MatrixXd y(n, 2);
  for (Eigen::Index r = 0; r < n; ++r) {
    const std::size_t i = first + static_cast<std::size_t>(r);
    // Phase from t0 keeps the columns well conditioned late in a long record.
    const double phase = omega * (time[i] - t0);
    a(r, 0) = 1.0;
    a(r, 1) = std::cos(phase);
    a(r, 2) = std::sin(phase);
    y(r, 0) = motion[i];
    y(r, 1) = force[i];
  }
  const Eigen::MatrixXd c = a.colPivHouseholderQr().solve(y);
  const Eigen::MatrixXd residual = y - a * c;
  // Back to phase zero at t = 0: x = Re(X e^{i w t}) with X = (a - i b) e^{-i w t0}.
  const std::complex<double> shift = std::polar(1.0, -omega * t0);
  fit.motion = std::complex<double>(c(1, 0), -c(2, 0)) * shift;
  fit.force = std::complex<double>(c(1, 1), -c(2, 1)) * shift;
  fit.motion_residual_ss = residual.col(0).squaredNorm();
  fit.force_residual_ss = residual.col(1).squaredNorm();
  fit.force_total_ss = (y.col(1).array() - y.col(1).mean()).matrix().squaredNorm();
  return fit;
}

struct Period {
  std::complex<double> z;  // F / X
  double force_amplitude = 0.0;
  double z_standard_error = 0.0;
};

// Relative slope of v over the index, times the count: the change across the run.
double relative_trend(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double n = static_cast<double>(v.size());
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double x = static_cast<double>(k);
    sx += x;
    sy += v[k];
    sxx += x * x;
    sxy += x * v[k];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return std::abs(slope) * (n - 1.0) / std::abs(sy / n);
}

// Whether periods [first, end) agree: each Z_k's real and imaginary parts within the
// tolerance of their mean, and no trend in |Z| beyond it.
bool agree(const std::vector<Period>& periods, std::size_t first, double tolerance) {
  std::complex<double> mean = 0.0;
  for (std::size_t k = first; k < periods.size(); ++k) mean += periods[k].z;
  mean /= static_cast<double>(periods.size() - first);
  std::vector<double> magnitudes;
  for (std::size_t k = first; k < periods.size(); ++k) {
    const std::complex<double> d = periods[k].z - mean;
    // A part much smaller than |Z| is held to a share of |Z| instead of its own size.
    const double floor = 0.2 * std::abs(mean);
    const double allowed_re = std::max(tolerance * std::max(std::abs(mean.real()), floor),
                                       kStandardErrors * periods[k].z_standard_error);
    const double allowed_im = std::max(tolerance * std::max(std::abs(mean.imag()), floor),
                                       kStandardErrors * periods[k].z_standard_error);
    if (std::abs(d.real()) > allowed_re || std::abs(d.imag()) > allowed_im) return false;
    magnitudes.push_back(std::abs(periods[k].z));
  }
  return relative_trend(magnitudes) <= tolerance;
}

}  // namespace

ForcedOscillationAnalysis analyse_forced_oscillation(std::span<const double> time,
                                                     std::span<const double> motion,
                                                     std::span<const double> force,
                                                     const ForcedOscillationInput& input) {
  check_record(time, motion, force, input);
  ForcedOscillationAnalysis out;
  const auto [low, high] = std::minmax_element(motion.begin(), motion.end());
  const double half_range = 0.5 * (*high - *low);
  SAS_THROW_UNLESS(half_range > 0.0, "forced oscillation: the motion column is constant");
  double mean = 0.0;
  for (double v : motion) mean += v;
  mean /= static_cast<double>(motion.size());

  // The period from the upward crossings.
  const std::vector<double> up = upward_crossings(time, motion, mean, half_range);
  SAS_THROW_UNLESS(up.size() >= 2,
                   "forced oscillation: the record is too short for one period of the motion: ",
                   up.size(), " upward crossing(s) in ", time.back() - time.front(), " s");
  const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  double omega = 2.0 * kPi / period;
  const std::size_t per_period = static_cast<std::size_t>(
      period / ((time.back() - time.front()) / static_cast<double>(time.size() - 1)));
  SAS_THROW_UNLESS(per_period >= kMinimumSamplesPerPeriod, "forced oscillation: ", per_period,
                   " samples per period of ", period, " s; at least ", kMinimumSamplesPerPeriod,
                   " are needed");

  // Whole periods from the first crossing, each fitted alone.
  const double start = up.front();
  const auto count = static_cast<std::size_t>(std::floor((time.back() - start) / period + 1e-9));
  out.record_periods = count;
  SAS_THROW_UNLESS(
      count >= 1, "forced oscillation: the record is too short for one period of the motion: ",
      time.back() - start, " s after the first upward crossing, period ", period, " s");
  std::vector<Period> periods;
  for (std::size_t k = 0; k < count; ++k) {
    const double t0 = start + static_cast<double>(k) * period;
    const HarmonicFit f = harmonic_fit(time, motion, force, omega, t0, t0 + period);
    Period p;
    p.z = f.force / f.motion;
    p.force_amplitude = std::abs(f.force);
    // The amplitude of a harmonic fitted to n samples with residual sigma has standard error
    // sigma sqrt(2 / n).
    const double sigma = std::sqrt(f.force_residual_ss / static_cast<double>(f.samples - 3));
    p.z_standard_error =
        sigma * std::sqrt(2.0 / static_cast<double>(f.samples)) / std::abs(f.motion);
    periods.push_back(p);
  }
  // The longest agreeing run of periods at the end: grown backwards until a period breaks it.
  std::size_t first = periods.size();
  while (first > 0 && agree(periods, first - 1, kTolerance)) --first;
  out.steady_periods = periods.size() - first;
  out.tolerance = kTolerance;
  out.settled = out.steady_periods >= kMinimumPeriods;
  if (!out.settled) {
    // Analysed over the last periods all the same, but flagged.
    first = periods.size() - std::min(periods.size(), kMinimumPeriods);
    out.message = "the force does not settle: only " + std::to_string(out.steady_periods) +
                  " period(s) at the end of the record agree to " +
                  std::to_string(static_cast<int>(100.0 * kTolerance)) + " % (" +
                  std::to_string(kMinimumPeriods) + " needed)";
  }
  out.window_start = start + static_cast<double>(first) * period;
  out.window_end = start + static_cast<double>(periods.size()) * period;
  out.window_periods = periods.size() - first;

  // Refine the frequency on the window: the motion's fit residual is smallest at the true one.
  const auto motion_misfit = [&](double w) {
    return harmonic_fit(time, motion, force, w, out.window_start, out.window_end)
        .motion_residual_ss;
  };
  double lo = omega * 0.98, hi = omega * 1.02;
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
  double f1 = motion_misfit(x1), f2 = motion_misfit(x2);
  for (int i = 0; i < 60 && hi - lo > 1e-12 * omega; ++i) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - golden * (hi - lo), f1 = motion_misfit(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + golden * (hi - lo), f2 = motion_misfit(x2);
    }
  }
  omega = 0.5 * (lo + hi);
  out.omega = omega;

  const HarmonicFit f = harmonic_fit(time, motion, force, omega, out.window_start, out.window_end);
  const std::complex<double> z = f.force / f.motion;
  out.motion_amplitude = std::abs(f.motion);
  out.force_amplitude = std::abs(f.force);
  out.in_phase_force = z.real() * out.motion_amplitude;
  out.quadrature_force = z.imag() * out.motion_amplitude;
  out.added_mass = (input.restoring - z.real()) / (omega * omega) - input.inertia;
  out.damping = z.imag() / omega;
  out.force_r_squared = 1.0 - f.force_residual_ss / f.force_total_ss;
  out.force_rms_residual = std::sqrt(f.force_residual_ss / static_cast<double>(f.samples));
  std::vector<double> amplitudes;
  for (std::size_t k = first; k < periods.size(); ++k)
    amplitudes.push_back(periods[k].force_amplitude);
  out.force_amplitude_drift = amplitudes.size() >= 2 ? relative_trend(amplitudes) : 0.0;
  return out;
}

}  // namespace sas::calibration
