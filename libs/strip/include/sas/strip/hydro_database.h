// The hydrodynamic database of one vessel in one loading condition: sectional tables, global
// radiation coefficients (per speed over the encounter-frequency grid) and exciting forces (per
// speed and heading over the wave-frequency grid, the same grid), Froude-Krylov and diffraction
// kept apart, all at every heel of the grid; and the mass and restoring matrices of the upright
// hull. With interpolation (linear in frequency, speed, heading and heel; clamped to the grids'
// ends). Built here, stored by sas::io (hydro_database_file.h).
//
// Exciting forces: per unit wave amplitude about the origin, time factor e^{+i omega_e t}, phase
// relative to the wave crest at the origin (sas/strip/froude_krylov.h, sas/strip/diffraction.h).
// The linear total is their sum (excitation_at); a time-domain simulator that integrates the
// incident-wave pressure over the instantaneous wetted hull itself (nonlinear Froude-Krylov)
// takes the diffraction part alone (diffraction_at).
//
// Heel (phi, positive starboard down, sas/core/conventions.h). Everything at heel phi refers to
// the equilibrium frame of that heel: the hull floating freely at phi (hull::solve_equilibrium,
// free sinkage and trim), x forward along the hull, y horizontal to port, z vertically up, origin
// O_phi at midship where the heeled calm water plane meets the hull's centre plane, rotations
// about axes through O_phi. At phi = 0 it is the body frame and O of sas/strip/strip_theory.h; a
// wall-sided hull heeled about its waterline centre (a box) has O_phi = O. Trim is kept in each
// station's waterline but the x axis is taken along the hull (slender body). At every heel:
//   - the sectional tables are solved on the heeled sections (Frank close-fit handles the
//     asymmetric contour: all of sway, heave and roll couple), roll moved to O_phi's axis
//     (upright it stays where schema 2 had it, sas/strip/sectional_table.h);
//   - radiation: STF from those tables (strip_theory_coefficients takes the couplings of
//     asymmetric sections: A23, A25, A34, A36, A45, ... appear);
//   - Froude-Krylov: the incident pressure over the contour below the heeled, trimmed station
//     waterlines (froude_krylov_sections with a WaterPlane). Upright it is taken, as before,
//     even keel at the midship draught of the upright plane (identical when that plane has no
//     trim);
//   - diffraction: STF from the 2D potentials of the heeled sections (the same formulas: they
//     only need the panels and potentials in a frame with y horizontal and z vertical), the
//     potentials at |omega_e| or, with HydroGrid::diffraction_frequency kWave, at the wave
//     frequency (sas/strip/diffraction.h). The wave frequencies are the grid's own, on which
//     the potentials are solved, so kWave takes them exactly, never clamped.
// The upright tables are computed exactly as by schema 2, whatever other heels the grid holds.
// Cost: the sectional solves, which schema 2 already made at every heel, dominate; the STF sums
// and exciting forces per heel (the forces run on `threads` threads) add about 10 % on the C11.
//
// Mirror rule (for a hull symmetric about its centre plane, which is assumed: only heels >= 0
// are computed). The hull at -phi in waves at heading -mu is the mirror image (y -> -y) of the
// hull at +phi in waves at +mu; the mirror changes the sign of sway, roll and yaw and keeps
// surge, heave and pitch. With S = diag(1, -1, 1, -1, 1, -1):
//   A(-phi) = S A(phi) S,  B(-phi) = S B(phi) S   (A_kj changes sign when exactly one of k, j
//                                                   is sway, roll or yaw: A23, A24, A34 ...),
//   F(-phi, -mu) = S F(phi, mu).
// So the radiation tables hold the heels of the grid (>= 0), and radiation_at takes |phi| and
// applies S . S for phi < 0; the force tables hold headings within [0, pi] at the signed heels
// -phi_max .. 0 .. phi_max (HydroGrid::signed_heels), and a heading folded from (-pi, 0) into
// [0, pi] takes the heel with it: F(phi, mu) = S F(-phi, -mu). Upright this is the heading fold
// of schema 2. The forces at -phi are computed from the hull at +phi in the mirrored waves.
//
// Not per heel: the mass and restoring matrices, which are those of the upright hull about O
// (rigid_body.h refuses heeled hydrostatics). Motions about a heeled equilibrium need the
// restoring of that heel from the hull; the time-domain simulator integrates it itself.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sas/hull/loading.h"
#include "sas/hull/vessel.h"
#include "sas/strip/diffraction.h"
#include "sas/strip/froude_krylov.h"
#include "sas/strip/sectional_table.h"
#include "sas/strip/strip_theory.h"

namespace sas::strip {

struct HydroGrid {
  std::vector<double> omega;     ///< [rad/s], increasing; encounter and wave frequencies
  std::vector<double> speeds;    ///< [m/s], increasing, >= 0
  std::vector<double> headings;  ///< relative [rad], increasing, within [0, pi]
  std::vector<double> heels;     ///< [rad], increasing, the first 0 (upright), below pi/2
  FrankOptions frank;
  /// The frequency of the 2D diffraction problem (sas/strip/diffraction.h); stored with the
  /// database, so one built at the wave frequency is not taken for the default.
  DiffractionFrequency diffraction_frequency = DiffractionFrequency::kEncounter;

  /// The heels of the exciting-force tables [rad], increasing: -heels[n-1] .. -heels[1], 0,
  /// heels[1] .. heels[n-1] (2n - 1 values; n = heels.size(), 0 gives none).
  std::vector<double> signed_heels() const;
  /// The index of heel 0 in signed_heels(): heels.size() - 1 (the upright force table).
  std::size_t upright_signed_heel() const { return heels.empty() ? 0 : heels.size() - 1; }
};

/// Global radiation coefficients at one heel: [speed][frequency].
using RadiationTable = std::vector<std::vector<HydrodynamicCoefficients>>;
/// Exciting forces at one heel, per unit wave amplitude [N/m, N m/m]: [speed][heading][frequency].
using ForceTable = std::vector<std::vector<std::vector<Vector6cd>>>;

struct HydroDatabase {
  /// 3: radiation and exciting forces at every heel (2: upright only; 1: Froude-Krylov and
  /// diffraction as one sum).
  static constexpr unsigned kSchemaVersion = 3;
  std::string vessel, loading, fingerprint, created_utc, generator;
  HydroGrid grid;
  std::vector<SectionalTable> sectional;  ///< one per heel of grid.heels
  /// radiation[heel][speed][frequency], heel over grid.heels (>= 0; the mirror rule gives < 0)
  std::vector<RadiationTable> radiation;
  /// froude_krylov[heel][speed][heading][frequency], heel over grid.signed_heels()
  std::vector<ForceTable> froude_krylov;
  /// diffraction[heel][speed][heading][frequency], heel over grid.signed_heels(); the same
  /// shape as froude_krylov when includes_diffraction, empty otherwise.
  std::vector<ForceTable> diffraction;
  /// Whether the diffraction part was computed (true for every database build_hydro_database
  /// makes); without it diffraction_at returns 0 and excitation_at the Froude-Krylov part.
  bool includes_diffraction = false;
  Matrix6d mass = Matrix6d::Zero();       ///< upright, about O (see the header comment)
  Matrix6d restoring = Matrix6d::Zero();  ///< upright, about O
  Water water;  ///< the water it was built for (g gives the wave numbers of the wave grid)

  /// A and B at |omega_e| [rad/s], speed U [m/s] and heel phi [rad] (equilibrium frame of that
  /// heel; a negative heel by the mirror rule), interpolated. heel = 0: the upright values.
  HydrodynamicCoefficients radiation_at(double omega_e, double speed, double heel = 0.0) const;
  /// Total linear exciting force (Froude-Krylov + diffraction) at wave frequency omega [rad/s],
  /// relative heading mu [rad] (any angle; folded into [0, pi] by the mirror rule, which flips
  /// the heel with it and the sign of sway, roll and yaw), speed U [m/s] and heel phi [rad],
  /// interpolated. heel = 0: the upright forces with the heading fold of schema 2.
  Vector6cd excitation_at(double omega, double heading, double speed, double heel = 0.0) const;
  /// The Froude-Krylov part alone, same rules.
  Vector6cd froude_krylov_at(double omega, double heading, double speed, double heel = 0.0) const;
  /// The diffraction part alone, same rules; 0 when !includes_diffraction.
  Vector6cd diffraction_at(double omega, double heading, double speed, double heel = 0.0) const;
  /// Throws sas::InputError naming what is inconsistent (sizes, grids, schema).
  void validate() const;
};

/// The mirror image of the coefficients at heel phi, those at -phi: S A S and S B S with
/// S = diag(1, -1, 1, -1, 1, -1) (header comment).
HydrodynamicCoefficients mirrored(const HydrodynamicCoefficients& coefficients);

/// The mirror image of a force: S F (header comment).
Vector6cd mirrored(const Vector6cd& force);

/// A fingerprint of the hull geometry and the loading's mass properties (FNV-1a, hex): a
/// database is accepted only by the vessel and loading it was built for.
std::string hydro_fingerprint(const hull::Hull& hull, const hull::ResolvedLoading& loading,
                              double roll_radius, double pitch_radius, double yaw_radius);

/// The fingerprint of what the coefficient and force tables depend on: the hull, the
/// displacement, the centre of gravity's x and y and the upright plane (draught to 1 mm, trim
/// to 1e-5 rad), which fix the equilibrium planes; not the height of G nor the radii of
/// gyration, which enter the mass and restoring matrices and, through the free trim, move the
/// planes by less than that rounding (issue 25: every GM or KG of a loading rebuilt the whole
/// database).
std::string hydro_geometry_fingerprint(const hull::Hull& hull,
                                       const hull::ResolvedLoading& loading);

/// `db`, built for the same geometry (hydro_geometry_fingerprint) with another height of G or
/// other radii of gyration, made the database of `loading` / `config`: its mass and restoring
/// matrices, loading name and fingerprint are replaced, its tables kept. Throws sas::InputError
/// when `config` lacks radii of gyration.
void adapt_mass_properties(HydroDatabase& db, const hull::Vessel& vessel,
                           const hull::ResolvedLoading& loading,
                           const hull::LoadingCondition& config);

/// Builds the database. `threads` >= 1 share the sectional solves and the exciting forces;
/// `progress` gets (steps done, steps in all), from the calling thread only.
/// Throws sas::InputError on a bad grid (heels not increasing from 0, or 90 deg or more) or a
/// loading without radii of gyration, or when the hull cannot float at a heel of the grid.
HydroDatabase build_hydro_database(
    const hull::Vessel& vessel, const hull::ResolvedLoading& loading,
    const hull::LoadingCondition& config, const HydroGrid& grid, int threads = 1,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace sas::strip
