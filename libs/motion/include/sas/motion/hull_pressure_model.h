// Hydrostatic and Froude-Krylov forces on the hull in its instantaneous position, section by
// section: the nonlinearity that makes GM vary in waves.
//
// The pressure (sas/waves/wave_field.h, hydrostatic extrapolation above the calm surface) is
//   p = -rho g Z + rho g Re{ sum_n c_n e^{i k_n (X cos mu_n + Y sin mu_n)} e^{k_n Z} e^{-i w_n t} }
// (Z up from the calm surface, Z <= 0; above it the incident part keeps its Z = 0 value). At
// each station it is split in two:
//  1. HYDROSTATIC TO THE LOCAL SURFACE, p1 = rho g (h(Y) - Z), h the incident elevation at the
//     station made straight across the section (its value and transverse slope on the
//     centreline). Below the straight waterline Z = h(Y) Gauss gives the load on the section
//     contour exactly from the submerged area and first moments: per unit length
//     f = rho g A (-h_Y, 1) and the moment of rho g (-h_Y, 1) over the area, so each station
//     costs one exact, allocation-free clip (sas/hull/section_clip.h) at its instantaneous
//     heave, heel, pitch and wave. As in strip theory the contour normals lie in the section
//     planes, so the longitudinal slope h_X gives no load here (surge below).
//  2. THE SMITH CORRECTION, p - p1 = rho g Re{ c e^{i k x cos mu} (e^{k Z + i k Y sin mu} - 1
//     - i k Y sin mu) e^{-i w t} }, which vanishes at the surface to first order and decays as
//     e^{k Z}: integrated once (each heel row when the run first reaches it) over each
//     station's contour below the calm waterline heeled about O, on a grid of heel angles, and
//     interpolated in heel during the run; the
//     e^{kZ} part is carried to the station's instantaneous depth (heave and pitch) by one
//     factor e^{k d}. Its error is of second order in the wave slope (the strip between the
//     calm and the instantaneous waterline, where e^{kZ} - 1 = O(k zeta)).
// Surge: the sections give no longitudinal pressure; the surge Froude-Krylov force is the linear
// volume integral -int dp/dX dV over the calm submerged hull with the Smith factor e^{k z}
// taken at each section's centroid (the strip form of Hutchison and Bringloe's K(k) factor),
// returned by linear_surge_excitation() for the simulator's linear force.
// Moments are about O (midship on the calm waterline, displaced with the ship) in the
// horizontal frame. Weight is not included (sas/motion/ship_model.h adds it).
//
// LINEAR Froude-Krylov (the ShipAtSea option): the incident pressure is integrated over the
// calm upright wetted contour only (linear_excitation()), and the hydrostatic part over the
// instantaneous hull in calm water: the calm-water GZ curve is kept, the GM variation is not.
#pragma once

#include <atomic>
#include <complex>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "sas/core/constants.h"
#include "sas/hull/chunked_section.h"
#include "sas/hull/hull.h"
#include "sas/motion/encountered_waves.h"
#include "sas/motion/pose.h"

namespace sas::motion {

using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

enum class FroudeKrylovModel { kNonlinear, kLinear };

class SmithWavenumberTable;

struct HullPressureOptions {
  FroudeKrylovModel froude_krylov = FroudeKrylovModel::kNonlinear;
  /// false drops the Smith correction: the pressure is hydrostatic below the local surface,
  /// the Froude-Krylov assumption of the quasi-static wave balance (sas/hull/wave_balance.h).
  bool smith_effect = true;
  double max_table_heel = 1.2;    ///< Smith-correction table spans +-this [rad] (~69 deg)
  double table_heel_step = 0.05;  ///< [rad] (~2.9 deg)
  /// Section loops are thinned to this distance [m] from the given ones (simplified_section.h);
  /// 0 keeps every point.
  double simplify_tolerance = 0.01;
  friend bool operator==(const HullPressureOptions&, const HullPressureOptions&) = default;
};

class HullPressureModel {
 public:
  /// `draught` [m] is the calm waterline's height above the baseline at O (the body frame's
  /// origin). Throws sas::InputError on a bad draught, table step or a hull with no wetted
  /// station. With `wavenumber_table` (sas/motion/smith_wavenumber_table.h) the Smith table's
  /// rows come from its series rather than from integrals of these components' own; it must be
  /// made for this hull, draught and options, and the waves' relative heading and band, else
  /// sas::InputError.
  HullPressureModel(const hull::Hull& hull, double draught, const Water& water,
                    std::vector<EncounteredComponent> waves, const HullPressureOptions& options,
                    std::shared_ptr<const SmithWavenumberTable> wavenumber_table = nullptr);

  std::size_t component_count() const { return waves_.size(); }
  /// The calm waterline's height above the baseline at O [m].
  double draught() const { return draught_; }
  std::span<const EncounteredComponent> components() const { return waves_; }
  const HullPressureOptions& options() const { return options_; }
  const Water& water() const { return water_; }

  /// Force (1..3) and moment about O (4..6) of the hydrostatic and incident pressure for pose
  /// `eta` when component n carries the rotor `rotors[n]` (ramp times e^{-i w_e,n t}). Surge
  /// force excluded (see the header). No allocation.
  Vector6d evaluate(const Vector6d& eta,
                    std::span<const std::complex<double>> rotors) const noexcept;
  /// The same, also writing each station's immersion change [m] into `station_immersion`
  /// (size station_count(), hull station order): the incident elevation on the centreline at
  /// the station minus the station's vertical displacement, positive deeper.
  Vector6d evaluate(const Vector6d& eta, std::span<const std::complex<double>> rotors,
                    std::span<double> station_immersion) const noexcept;

  /// The hull's stations, dry ones included, in the hull's order.
  std::size_t station_count() const { return stations_.size(); }

  /// -rho g int Z dV over the hull below the calm surface in pose `eta` [J]: the potential of
  /// the hydrostatic load (its gradient is evaluate() in calm water).
  double calm_water_potential(const Vector6d& eta) const noexcept;

  /// Elevation at a point (x, y) of the horizontal frame for the rotors.
  double elevation(double x, double y, std::span<const std::complex<double>> rotors) const noexcept;

  /// Per component n: the complex amplitude L_n (time factor e^{-i w_e t}) of the force that is
  /// linear in the waves and not in evaluate(): the surge Froude-Krylov force, and in the
  /// kLinear model the whole Froude-Krylov force on the calm upright contour.
  std::vector<Vector6cd> linear_excitation() const;

 private:
  double draught_ = 0.0;
  Water water_;
  std::vector<EncounteredComponent> waves_;
  HullPressureOptions options_;
  struct Station {
    explicit Station(hull::ChunkedSection s) : section(std::move(s)) {}
    hull::ChunkedSection section;  // simplified, prepared for repeated clips
    double x = 0.0, weight = 0.0;
    double calm_area = 0.0, calm_centroid_z = 0.0;  // below the calm waterline, body frame z
    // c_n e^{i k x cos mu}: [n]
    std::vector<std::complex<double>> phasor;
    // Full incident-pressure integral on the calm upright contour, [n * 3 + mode] (kLinear only)
    std::vector<std::complex<double>> linear;
  };
  // The Smith correction per station and heel: the e^{kZ + ikYs} part per component, laid out
  // for a loop over components, exponential[station][((heel * 2 + re/im) * 3 + (Y force,
  // Z force, X moment)) * N + n], and the 1 + ikYs part, whose sum over components needs only
  // the local elevation and slope, polynomial[station][heel * 6 + (R, I) * 3 + the same].
  // A heel row is integrated on first use, for every station at once: a run that rolls 20 deg
  // reads about a third of the 49 rows, and the table was most of a short run's set-up. Shared
  // by copies and safe across threads (a model may serve several runs at once).
  struct SmithTable {
    std::mutex fill;
    std::unique_ptr<std::atomic<bool>[]> ready;  // [heel]
    std::vector<std::vector<double>> exponential;
    std::vector<std::vector<double>> polynomial;
  };
  // Makes heel row h of the Smith table ready.
  void ensure_smith_row(std::size_t h) const;
  // Throws unless wavenumber_table_ fits these stations and waves; computes its basis.
  void check_wavenumber_table();

  std::vector<Station> stations_;
  std::vector<double> k_, k_cos_mu_, k_sin_mu_;  // [n]
  std::size_t heel_count_ = 0;
  std::shared_ptr<SmithTable> smith_;
  std::shared_ptr<const SmithWavenumberTable> wavenumber_table_;
  std::vector<double> wavenumber_basis_;  // SmithWavenumberTable::basis() of k_
};

}  // namespace sas::motion
