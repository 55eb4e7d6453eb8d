#include "sas/motion/hull_pressure_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "sas/core/check.h"
#include "sas/core/cpu_clones.h"
#include "sas/core/vector_math.h"
#include "sas/hull/section_clip.h"
#include "sas/motion/simplified_section.h"
#include "sas/motion/smith_wavenumber_table.h"
#include "wet_contour_integrals.h"

namespace sas::motion {

namespace {

using Complex = std::complex<double>;
constexpr Complex kI{0.0, 1.0};
using wet_contour::ExponentialIntegrals;
using wet_contour::polynomial_integrals;
using wet_contour::wet_edges;
using wet_contour::WetEdge;

}  // namespace

HullPressureModel::HullPressureModel(const hull::Hull& hull, double draught, const Water& water,
                                     std::vector<EncounteredComponent> waves,
                                     const HullPressureOptions& options,
                                     std::shared_ptr<const SmithWavenumberTable> wavenumber_table)
    : draught_(draught),
      water_(water),
      waves_(std::move(waves)),
      options_(options),
      wavenumber_table_(std::move(wavenumber_table)) {
  SAS_THROW_UNLESS(std::isfinite(draught) && draught > 0.0,
                   "hull pressure model: draught must be > 0 m, got ", draught);
  SAS_THROW_UNLESS(std::isfinite(options.simplify_tolerance) && options.simplify_tolerance >= 0.0,
                   "hull pressure model: simplify_tolerance must be >= 0 m, got ",
                   options.simplify_tolerance);
  SAS_THROW_UNLESS(options.table_heel_step > 0.0 && options.max_table_heel > 0.0 &&
                       options.max_table_heel / options.table_heel_step <= 1000.0,
                   "hull pressure model: Smith table heel step ", options.table_heel_step,
                   " rad and range ", options.max_table_heel, " rad are not usable");
  for (const EncounteredComponent& w : waves_) {
    SAS_THROW_UNLESS(std::isfinite(w.wave_number) && w.wave_number > 0.0 &&
                         std::isfinite(w.omega_e) && std::isfinite(std::abs(w.complex_amplitude)),
                     "hull pressure model: wave component with wave number ", w.wave_number,
                     " rad/m, encounter frequency ", w.omega_e, " rad/s");
    k_.push_back(w.wave_number);
    k_cos_mu_.push_back(w.wave_number * std::cos(w.heading));
    k_sin_mu_.push_back(w.wave_number * std::sin(w.heading));
  }
  heel_count_ =
      2 * static_cast<std::size_t>(std::ceil(options.max_table_heel / options.table_heel_step)) + 1;
  const std::size_t n_waves = waves_.size();
  const auto sections = hull.sections();
  const auto weights = hull.weights();
  bool any_wetted = false;
  std::vector<WetEdge> edges;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    Station st(
        hull::ChunkedSection(options.simplify_tolerance > 0.0
                                 ? simplified_section(sections[i], options.simplify_tolerance)
                                 : sections[i]));
    st.x = sections[i].x;
    st.weight = weights[i];
    const hull::SubmergedSection calm =
        hull::clip_section(st.section.section(), hull::SectionWaterline::level(draught));
    st.calm_area = calm.area;
    st.calm_centroid_z = calm.area > 0.0 ? calm.first_moment_z / calm.area - draught : 0.0;
    any_wetted = any_wetted || calm.area > 0.0;
    st.phasor.resize(n_waves);
    for (std::size_t n = 0; n < n_waves; ++n)
      st.phasor[n] = waves_[n].complex_amplitude * std::polar(1.0, k_cos_mu_[n] * st.x);
    if (options.froude_krylov == FroudeKrylovModel::kLinear) {  // only linear_excitation() reads it
      st.linear.assign(n_waves * 3, Complex{});
      wet_edges(st.section.section(), draught, 0.0, edges);
      std::vector<double> integrals(6 * n_waves);
      ExponentialIntegrals(k_, k_sin_mu_).integrate(edges, integrals.data());
      for (std::size_t n = 0; n < n_waves; ++n)
        for (std::size_t m = 0; m < 3; ++m)
          st.linear[n * 3 + m] = {integrals[m * n_waves + n], integrals[(3 + m) * n_waves + n]};
    }
    stations_.push_back(std::move(st));
  }
  SAS_THROW_UNLESS(any_wetted, "hull pressure model: no station is wetted at draught ", draught,
                   " m");
  smith_ = std::make_shared<SmithTable>();
  smith_->ready = std::make_unique<std::atomic<bool>[]>(heel_count_);
  for (std::size_t h = 0; h < heel_count_; ++h) smith_->ready[h].store(false);
  smith_->exponential.assign(stations_.size(), std::vector<double>(heel_count_ * 6 * n_waves));
  smith_->polynomial.assign(stations_.size(), std::vector<double>(heel_count_ * 6));
  if (wavenumber_table_) check_wavenumber_table();
}

void HullPressureModel::check_wavenumber_table() {
  const SmithWavenumberTable& t = *wavenumber_table_;
  SAS_THROW_UNLESS(t.draught() == draught_ && t.options() == options_ &&
                       t.station_count() == stations_.size() && t.heel_count() == heel_count_,
                   "hull pressure model: the Smith wave-number table was made for draught ",
                   t.draught(), " m and ", t.station_count(), " stations, not ", draught_,
                   " m and ", stations_.size());
  // The band and heading within rounding of the wave numbers' own.
  constexpr double kRounding = 1e-12;
  for (std::size_t n = 0; n < waves_.size(); ++n) {
    SAS_THROW_UNLESS(k_[n] >= t.k_min() * (1.0 - kRounding) &&
                         k_[n] <= t.k_max() * (1.0 + kRounding) &&
                         std::abs(k_sin_mu_[n] - k_[n] * t.sin_heading()) <= kRounding * k_[n],
                     "hull pressure model: wave component ", n, " (k ", k_[n], " rad/m, k sin mu ",
                     k_sin_mu_[n], ") is outside the Smith wave-number table's band ", t.k_min(),
                     "..", t.k_max(), " rad/m or heading (sin mu ", t.sin_heading(), ")");
  }
  wavenumber_basis_ = t.basis(k_);
}

void HullPressureModel::ensure_smith_row(std::size_t h) const {
  if (smith_->ready[h].load(std::memory_order_acquire)) return;
  const std::lock_guard lock(smith_->fill);
  if (smith_->ready[h].load(std::memory_order_relaxed)) return;
  // The Smith correction in two parts, so that the run can move the contour vertically by d
  // (heave and pitch) with e^{k d} on the first: e^{kZ + ikYs} and 1 + ikYs.
  const std::size_t n_waves = waves_.size();
  const double heel = -options_.max_table_heel + static_cast<double>(h) * options_.table_heel_step;
  std::vector<WetEdge> edges;
  ExponentialIntegrals exponential(k_, k_sin_mu_);
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    wet_edges(stations_[i].section.section(), draught_, heel, edges);
    double* row = &smith_->exponential[i][h * 6 * n_waves];
    if (wavenumber_table_)
      wavenumber_table_->evaluate(h, i, wavenumber_basis_, n_waves, row);
    else
      exponential.integrate(edges, row);
    const auto p = polynomial_integrals(edges);
    std::copy(p.begin(), p.end(),
              smith_->polynomial[i].begin() + static_cast<std::ptrdiff_t>(h * 6));
  }
  smith_->ready[h].store(true, std::memory_order_release);
}

double HullPressureModel::elevation(double x, double y,
                                    std::span<const std::complex<double>> rotors) const noexcept {
  double zeta = 0.0;
  for (std::size_t n = 0; n < waves_.size(); ++n)
    zeta += (waves_[n].complex_amplitude * std::polar(1.0, k_cos_mu_[n] * x + k_sin_mu_[n] * y) *
             rotors[n])
                .real();
  return zeta;
}

Vector6d HullPressureModel::evaluate(const Vector6d& eta,
                                     std::span<const std::complex<double>> rotors) const noexcept {
  return evaluate(eta, rotors, {});
}

SAS_CPU_CLONES Vector6d
HullPressureModel::evaluate(const Vector6d& eta, std::span<const std::complex<double>> rotors,
                            std::span<double> station_immersion) const noexcept {
  const Eigen::Matrix3d r = attitude_matrix(eta);
  const bool nonlinear = options_.froude_krylov == FroudeKrylovModel::kNonlinear;
  const std::size_t n_waves = waves_.size();
  // Heel interpolation of the Smith table (clamped to its range).
  const double heel_position =
      std::clamp((eta[3] + options_.max_table_heel) / options_.table_heel_step, 0.0,
                 static_cast<double>(heel_count_ - 1));
  const std::size_t h0 = std::min(static_cast<std::size_t>(heel_position), heel_count_ - 2);
  const double hf = heel_position - static_cast<double>(h0);
  const double rho_g = water_.density * water_.gravity;
  Vector6d load = Vector6d::Zero();
  const bool immersion_wanted = !station_immersion.empty();
  const bool with_smith = nonlinear && options_.smith_effect;
  if (with_smith) {
    ensure_smith_row(h0);
    ensure_smith_row(h0 + 1);
  }
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    const Station& st = stations_[i];
    double zeta = 0.0, slope_y = 0.0;
    // Only the real parts of the Smith integrals are loads: accumulated in real arithmetic
    // (a std::complex product also carries the NaN-recovery branches of C Annex G).
    double smith[3] = {0.0, 0.0, 0.0};
    if (!nonlinear && immersion_wanted) {
      // The linear model clips at the calm surface; the elevation is wanted for the output only.
      double elevation = 0.0;
      for (std::size_t n = 0; n < n_waves; ++n) elevation += (st.phasor[n] * rotors[n]).real();
      station_immersion[i] = elevation - (eta[2] + r(2, 0) * st.x);
    }
    if (nonlinear) {
      const double lift = eta[2] + r(2, 0) * st.x;  // vertical displacement of the station
      const double* e0 = with_smith ? &smith_->exponential[i][h0 * 6 * n_waves] : nullptr;
      const double* e1 = with_smith ? e0 + 6 * n_waves : nullptr;
      // Components in blocks, so that the loops below run over plain arrays.
      constexpr std::size_t kBlock = 64;
      double qr[kBlock], qi[kBlock], decay[kBlock], depth_exponent[kBlock];
      for (std::size_t start = 0; start < n_waves; start += kBlock) {
        const std::size_t count = std::min(kBlock, n_waves - start);
        for (std::size_t j = 0; j < count; ++j) {
          const std::size_t n = start + j;
          const double pr = st.phasor[n].real(), pi = st.phasor[n].imag();
          const double rr = rotors[n].real(), ri = rotors[n].imag();
          qr[j] = pr * rr - pi * ri;  // q = phasor * rotor
          qi[j] = pr * ri + pi * rr;
          zeta += qr[j];
          slope_y -= k_sin_mu_[n] * qi[j];
        }
        if (!with_smith) continue;
        for (std::size_t j = 0; j < count; ++j) depth_exponent[j] = k_[start + j] * lift;
        exponentials({depth_exponent, count}, decay);
        for (std::size_t j = 0; j < count; ++j) {
          qr[j] *= decay[j];
          qi[j] *= decay[j];
        }
        for (std::size_t m = 0; m < 3; ++m) {
          // Re{q decay e} on both heel rows, interpolated after the sums (fewer operations
          // per component than interpolating e first).
          const double* ar = e0 + m * n_waves + start;
          const double* ai = e0 + (3 + m) * n_waves + start;
          const double* br = e1 + m * n_waves + start;
          const double* bi = e1 + (3 + m) * n_waves + start;
          double sum0 = 0.0, sum1 = 0.0;
          for (std::size_t j = 0; j < count; ++j) {
            sum0 += qr[j] * ar[j] - qi[j] * ai[j];
            sum1 += qr[j] * br[j] - qi[j] * bi[j];
          }
          smith[m] += sum0 + hf * (sum1 - sum0);
        }
      }
      if (with_smith) {
        // The 1 + ikYs part: R zeta + I h_Y (polynomial_integrals()).
        const double* p0 = &smith_->polynomial[i][h0 * 6];
        const double* p1 = p0 + 6;
        for (std::size_t m = 0; m < 3; ++m) {
          const double real_part = p0[m] + hf * (p1[m] - p0[m]);
          const double slope_part = p0[3 + m] + hf * (p1[3 + m] - p0[3 + m]);
          smith[m] -= real_part * zeta + slope_part * slope_y;
        }
      }
      if (immersion_wanted) station_immersion[i] = zeta - lift;
    }
    // Submerged where Z - slope_y Y < zeta, written in the section's (y, z above baseline).
    const double x = st.x;
    const double ny = r(2, 1) - slope_y * r(1, 1);
    const double nz = r(2, 2) - slope_y * r(1, 2);
    const double rhs = zeta + slope_y * (eta[1] + r(1, 0) * x) - eta[2] - r(2, 0) * x;
    // hypot costs as much as the clip, and one division three.
    const double inverse_norm = 1.0 / std::sqrt(ny * ny + nz * nz);
    const hull::SectionWaterline line{ny * inverse_norm, nz * inverse_norm,
                                      (rhs + nz * draught_) * inverse_norm};
    const hull::SubmergedArea sub = st.section.clip(line);
    if (sub.area > 0.0) {
      const double a = sub.area;
      const double sz = sub.first_moment_z - draught_ * a;  // about the waterline, body frame
      const double ix = a * r(0, 0) * x + r(0, 1) * sub.first_moment_y + r(0, 2) * sz;
      // Sectional (strip) loads: the pressure acts on the section contours, whose normals lie
      // in the section planes, so dh/dX brings no force and no moment here (surge apart).
      const double iy = a * r(1, 0) * x + r(1, 1) * sub.first_moment_y + r(1, 2) * sz;
      const double iz = a * r(2, 0) * x + r(2, 1) * sub.first_moment_y + r(2, 2) * sz;
      const double w = st.weight * rho_g;
      load[1] -= w * slope_y * a;
      load[2] += w * a;
      load[3] += w * (iy + slope_y * iz);
      load[4] -= w * ix;
      load[5] -= w * slope_y * ix;
    }
    if (nonlinear && options_.smith_effect) {
      const double w = st.weight * rho_g;
      load[1] += w * smith[0];
      load[2] += w * smith[1];
      load[3] += w * smith[2];
      load[4] -= w * x * smith[1];
      load[5] += w * x * smith[0];
    }
  }
  return load;
}

double HullPressureModel::calm_water_potential(const Vector6d& eta) const noexcept {
  const Eigen::Matrix3d r = attitude_matrix(eta);
  double potential = 0.0;
  for (const Station& st : stations_) {
    const double x = st.x;
    const double offset = -eta[2] - r(2, 0) * x;
    const double norm = std::sqrt(r(2, 1) * r(2, 1) + r(2, 2) * r(2, 2));
    const hull::SectionWaterline line{r(2, 1) / norm, r(2, 2) / norm,
                                      (offset + r(2, 2) * draught_) / norm};
    const hull::SubmergedArea sub = st.section.clip(line);
    const double sz = sub.first_moment_z - draught_ * sub.area;
    const double iz =
        sub.area * (eta[2] + r(2, 0) * x) + r(2, 1) * sub.first_moment_y + r(2, 2) * sz;
    potential -= st.weight * water_.density * water_.gravity * iz;
  }
  return potential;
}

std::vector<Vector6cd> HullPressureModel::linear_excitation() const {
  const double rho_g = water_.density * water_.gravity;
  std::vector<Vector6cd> out(waves_.size(), Vector6cd::Zero());
  for (std::size_t n = 0; n < waves_.size(); ++n) {
    const double k = waves_[n].wave_number;
    for (const Station& st : stations_) {
      const double w = st.weight * rho_g;
      const Complex q = st.phasor[n];
      // -int dp/dX dV with p = rho g h e^{kz}: d/dX brings i k cos mu.
      out[n][0] -= w * st.calm_area * std::exp(k * st.calm_centroid_z) * kI * k_cos_mu_[n] * q;
      if (options_.froude_krylov != FroudeKrylovModel::kLinear) continue;
      const Complex* lin = &st.linear[n * 3];
      out[n][1] += w * q * lin[0];
      out[n][2] += w * q * lin[1];
      out[n][3] += w * q * lin[2];
      out[n][4] -= w * st.x * q * lin[1];
      out[n][5] += w * st.x * q * lin[0];
    }
  }
  return out;
}

}  // namespace sas::motion
