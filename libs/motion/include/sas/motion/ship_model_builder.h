// Builds the ShipModel of a vessel in a loading condition, on a track, in a sea, from its
// hydrodynamic database: the glue between the configuration and the equations of motion.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "sas/hull/loading.h"
#include "sas/hull/vessel.h"
#include "sas/motion/radiation_frequencies.h"
#include "sas/motion/ship_model.h"
#include "sas/motion/smith_wavenumber_table.h"
#include "sas/strip/hydro_database.h"
#include "sas/waves/wave_field.h"

namespace sas::motion {

struct ShipModelOptions {
  HullPressureOptions pressure;
  RollViscousDamping viscous;
  HorizontalRestraint restraint;
  double ramp_duration = 60.0;  ///< [s]
  /// Encounter frequency of the radiation coefficients [rad/s]. Default: that of the most
  /// energetic component (the regular wave, or the spectral peak). Needed in calm water.
  std::optional<double> radiation_omega_e;
  /// The Cummins form of the radiation force: A(inf) and the memory integral of retardation
  /// functions computed from the database's A and B over its frequency grid at the ship's
  /// speed, in place of A and B at one frequency (better for irregular seas and transients).
  /// At forward speed STF's speed terms are taken as they stand at each frequency, which the
  /// Cummins form represents only approximately.
  bool cummins = false;
  RetardationOptions retardation;
  /// The frequency of each mode's coefficients (radiation_frequencies.h). Default: each column at
  /// the frequency its motion moves at (sway, roll and yaw at the natural roll frequency);
  /// kSingle gives ShipAtSea's single-frequency choice. Not used by the Cummins form.
  RadiationFrequencies radiation_frequencies = RadiationFrequencies::kPerMode;
  /// A and B follow the instantaneous roll, interpolated between the database's heels (and
  /// their mirror images), the ShipAtSea option for asymmetric heeled coefficients. Not with
  /// cummins.
  bool heeled_coefficients = false;
  /// A and B about the instantaneous surface: each station's coefficients follow its immersion
  /// under the wave (instantaneous_radiation.h; solved at set-up, about 2 x 9 sectional solves
  /// per station). Not with cummins or heeled_coefficients.
  bool instantaneous_coefficients = false;
  InstantaneousRadiationOptions instantaneous;
  /// Add the database's linear diffraction force per wave component (when it has one).
  bool diffraction = true;
  /// Strip theory gives no surge added mass; this fraction of the mass stands in for it.
  double surge_added_mass_fraction = 0.05;
  /// The vessel's U-tube tank and fins (hull::Vessel::stabilisers), when it has them; false
  /// leaves them out (the bare hull, bit for bit).
  bool u_tube_tank = true;
  bool fins = true;
  /// A pressure model made by build_pressure_model() for this vessel, loading, sea and
  /// `pressure` options, used in place of building one: the other speeds of one heading in a
  /// survey share it (its Smith tables are most of an irregular model's set-up). Checked
  /// against the sea's components, the draught, the water and the options.
  std::shared_ptr<const HullPressureModel> shared_pressure;
  /// The Smith integrals as series in the wave number for this sea's relative heading
  /// (smith_wavenumber_table.h), shared by the realisations of one long-crested sea: the
  /// members of an ensemble. Checked against the sea's components, draught and options.
  std::shared_ptr<const SmithWavenumberTable> smith_wavenumber_table;
};

/// The hydrostatic and Froude-Krylov model of the vessel in the loading's upright condition in
/// `sea` (the part of a ship model that does not depend on the speed).
std::shared_ptr<const HullPressureModel> build_pressure_model(const hull::Vessel& vessel,
                                                              const hull::ResolvedLoading& loading,
                                                              const waves::WaveField& sea,
                                                              const HullPressureOptions& options);

/// The calm-water equilibrium pose of the loading relative to O (zero, but for its trim).
Vector6d equilibrium_position(const hull::ResolvedLoading& loading);

/// Throws sas::InputError on a speed outside the database's speed range, a loading without
/// radii of gyration, no waves and no radiation frequency, or a bad option.
ShipModel build_ship_model(const hull::Vessel& vessel, const hull::ResolvedLoading& loading,
                           const hull::LoadingCondition& config, const strip::HydroDatabase& db,
                           const waves::WaveField& sea, const waves::ShipTrack& track,
                           const ShipModelOptions& options);

}  // namespace sas::motion
