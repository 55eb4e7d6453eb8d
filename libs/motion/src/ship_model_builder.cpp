#include "sas/motion/ship_model_builder.h"

#include <cmath>

#include "sas/core/check.h"
#include "sas/core/units.h"
#include "sas/motion/natural_roll_frequency.h"
#include "sas/strip/rigid_body.h"

namespace sas::motion {

namespace {

double radiation_frequency(const std::vector<EncounteredComponent>& waves,
                           const ShipModelOptions& options) {
  if (options.radiation_omega_e) {
    SAS_THROW_UNLESS(std::isfinite(*options.radiation_omega_e) && *options.radiation_omega_e > 0.0,
                     "ship model: radiation_omega_e must be > 0 rad/s, got ",
                     *options.radiation_omega_e);
    return *options.radiation_omega_e;
  }
  SAS_THROW_UNLESS(!waves.empty(),
                   "ship model: calm water needs radiation_omega_e (no wave gives a frequency)");
  const EncounteredComponent* strongest = &waves.front();
  for (const EncounteredComponent& w : waves)
    if (w.amplitude > strongest->amplitude) strongest = &w;
  SAS_THROW_UNLESS(std::abs(strongest->omega_e) > 1e-3,
                   "ship model: the main wave component is met at encounter frequency ",
                   strongest->omega_e,
                   " rad/s (the ship rides with it); give radiation_omega_e explicitly");
  return std::abs(strongest->omega_e);
}

// The shared model must be the one build_pressure_model() makes for this ship in this sea: the
// same components (the speed changes only their encounter frequencies), draught, water and
// options.
void check_shared_pressure(const HullPressureModel& shared, const hull::Vessel& vessel,
                           double draught, const std::vector<EncounteredComponent>& waves,
                           const HullPressureOptions& options) {
  const auto theirs = shared.components();
  bool same = theirs.size() == waves.size() && shared.draught() == draught &&
              shared.water().density == vessel.water.density &&
              shared.water().gravity == vessel.water.gravity && shared.options() == options &&
              shared.station_count() == vessel.hull.sections().size();
  for (std::size_t n = 0; same && n < waves.size(); ++n)
    same = theirs[n].amplitude == waves[n].amplitude &&
           theirs[n].wave_number == waves[n].wave_number && theirs[n].heading == waves[n].heading &&
           theirs[n].complex_amplitude == waves[n].complex_amplitude;
  SAS_THROW_UNLESS(same,
                   "ship model: the shared pressure model was built for other waves, draught, "
                   "water or options than this ship's (",
                   theirs.size(), " components against ", waves.size(), ")");
}

}  // namespace

std::shared_ptr<const HullPressureModel> build_pressure_model(const hull::Vessel& vessel,
                                                              const hull::ResolvedLoading& loading,
                                                              const waves::WaveField& sea,
                                                              const HullPressureOptions& options) {
  return std::make_shared<const HullPressureModel>(
      vessel.hull, loading.upright.plane.draught_at_midship(), vessel.water,
      encountered_components(sea), options);
}

Vector6d equilibrium_position(const hull::ResolvedLoading& loading) {
  Vector6d eta = Vector6d::Zero();
  eta[4] = loading.upright.plane.trim;
  return eta;
}

ShipModel build_ship_model(const hull::Vessel& vessel, const hull::ResolvedLoading& loading,
                           const hull::LoadingCondition& config, const strip::HydroDatabase& db,
                           const waves::WaveField& sea, const waves::ShipTrack& track,
                           const ShipModelOptions& options) {
  const std::vector<double>& speeds = db.grid.speeds;
  SAS_THROW_UNLESS(std::isfinite(track.speed) && track.speed >= 0.0,
                   "ship model: speed must be >= 0 m/s, got ", track.speed);
  SAS_THROW_UNLESS(!speeds.empty() && track.speed <= speeds.back() * (1.0 + 1e-9) + 1e-9 &&
                       track.speed >= speeds.front() * (1.0 - 1e-9) - 1e-9,
                   "ship model: speed ", m_s_to_kn(track.speed),
                   " kn is outside the hydrodynamic database's range ",
                   m_s_to_kn(speeds.empty() ? 0.0 : speeds.front()), "-",
                   m_s_to_kn(speeds.empty() ? 0.0 : speeds.back()), " kn");
  SAS_THROW_UNLESS(config.roll_radius_of_gyration && config.pitch_radius_of_gyration &&
                       config.yaw_radius_of_gyration,
                   "ship model: loading condition '", config.name,
                   "' needs roll, pitch and yaw radii of gyration");
  SAS_THROW_UNLESS(
      std::isfinite(options.surge_added_mass_fraction) && options.surge_added_mass_fraction >= 0.0,
      "ship model: surge_added_mass_fraction must be >= 0, got ",
      options.surge_added_mass_fraction);
  const double draught = loading.upright.plane.draught_at_midship();
  std::vector<EncounteredComponent> waves = encountered_components(sea);
  const double omega_e = radiation_frequency(waves, options);

  ShipModelSpec spec;
  const strip::RigidBodyMass body =
      strip::rigid_body_mass(loading.mass, draught,
                             {*config.roll_radius_of_gyration, *config.pitch_radius_of_gyration,
                              *config.yaw_radius_of_gyration});
  spec.rigid_mass = strip::rigid_body_mass_matrix(body);
  spec.mass = body.mass;
  spec.centre_of_gravity = body.centre_of_gravity;
  const strip::HydrodynamicCoefficients radiation = db.radiation_at(omega_e, track.speed);
  spec.added_mass = radiation.added_mass;
  spec.damping = radiation.damping;
  const RadiationFrequencies mix = options.radiation_frequencies;
  // The Cummins form takes none of the coefficients at one frequency (and combines with
  // neither the heeled nor the instantaneous-surface ones); kSingle takes all at omega_e.
  const bool at_roll_frequency = mix != RadiationFrequencies::kSingle && !options.cummins;
  const double omega_roll = at_roll_frequency ? natural_roll_frequency(db) : omega_e;
  if (at_roll_frequency) {
    const strip::HydrodynamicCoefficients roll = db.radiation_at(omega_roll, track.speed);
    spec.added_mass = mix_radiation_frequencies(spec.added_mass, roll.added_mass, mix);
    spec.damping = mix_radiation_frequencies(spec.damping, roll.damping, mix);
  }
  SAS_THROW_UNLESS(!(options.heeled_coefficients && options.cummins),
                   "ship model: heeled coefficients and the Cummins form cannot be combined");
  if (options.heeled_coefficients && db.grid.heels.size() > 1) {
    const auto at_heel = [&](double heel) {
      strip::HydrodynamicCoefficients h = db.radiation_at(omega_e, track.speed, heel);
      if (at_roll_frequency) {
        const strip::HydrodynamicCoefficients roll = db.radiation_at(omega_roll, track.speed, heel);
        h.added_mass = mix_radiation_frequencies(h.added_mass, roll.added_mass, mix);
        h.damping = mix_radiation_frequencies(h.damping, roll.damping, mix);
      }
      h.added_mass(0, 0) += options.surge_added_mass_fraction * body.mass;
      return h;
    };
    std::vector<double> heels;
    for (auto it = db.grid.heels.rbegin(); it != db.grid.heels.rend(); ++it)
      if (*it > 0.0) heels.push_back(-*it);
    heels.insert(heels.end(), db.grid.heels.begin(), db.grid.heels.end());
    for (double heel : heels) {
      const strip::HydrodynamicCoefficients h = at_heel(heel);
      spec.heeled.heels.push_back(heel);
      spec.heeled.added_mass.push_back(h.added_mass);
      spec.heeled.damping.push_back(h.damping);
    }
  }
  SAS_THROW_UNLESS(
      !(options.instantaneous_coefficients && (options.cummins || options.heeled_coefficients)),
      "ship model: coefficients about the instantaneous surface cannot be combined "
      "with the Cummins form or heeled coefficients");
  if (options.instantaneous_coefficients) {
    spec.instantaneous = compute_instantaneous_radiation(
        vessel.hull, loading.upright.plane, vessel.water, db.grid.frank, omega_e, omega_roll, mix,
        track.speed, options.instantaneous);
  }
  std::shared_ptr<const RetardationFunctions> retardation;
  if (options.cummins) {
    retardation = std::make_shared<const RetardationFunctions>(
        compute_retardation(db, track.speed, options.retardation));
    spec.added_mass = retardation->infinite_frequency_added_mass;
    spec.damping.setZero();
  }
  spec.added_mass(0, 0) += options.surge_added_mass_fraction * body.mass;
  spec.radiation_omega_e = omega_e;
  spec.viscous = options.viscous;
  spec.restraint = options.restraint;
  spec.ramp_duration = options.ramp_duration;
  const hull::RollStabiliserConfig& stabilisers = vessel.stabilisers;
  if (options.u_tube_tank && stabilisers.u_tube_tank) {
    const hull::UTubeTank& tank = *stabilisers.u_tube_tank;
    const double breadth = tank.reservoir_spacing + tank.reservoir_width;
    SAS_THROW_UNLESS(breadth <= vessel.particulars.beam,
                     "ship model: the U-tube tank is wider than the ship: reservoir_spacing + "
                     "reservoir_width = ",
                     breadth, " m exceeds the beam ", vessel.particulars.beam, " m");
    spec.stabilisers.tank =
        u_tube_tank_coefficients(tank, draught, vessel.water.gravity, "ship model");
  }
  if (options.fins && stabilisers.fins)
    spec.stabilisers.fins =
        fin_coefficients(*stabilisers.fins, vessel.water.density, track.speed, "ship model");

  std::vector<double> encounter_frequencies;
  for (const EncounteredComponent& w : waves) encounter_frequencies.push_back(w.omega_e);
  std::shared_ptr<const HullPressureModel> pressure = options.shared_pressure;
  if (pressure)
    check_shared_pressure(*pressure, vessel, draught, waves, options.pressure);
  else
    pressure = std::make_shared<const HullPressureModel>(vessel.hull, draught, vessel.water,
                                                         std::move(waves), options.pressure,
                                                         options.smith_wavenumber_table);
  std::vector<Vector6cd> linear = pressure->linear_excitation();
  if (options.diffraction && db.includes_diffraction) {
    // The database's amplitudes are per unit wave amplitude in the e^{+i w_e t} convention
    // (encountered_waves.h): conj(F) c_n in this one.
    const auto components = pressure->components();
    for (std::size_t n = 0; n < components.size(); ++n) {
      const strip::Vector6cd d =
          db.diffraction_at(components[n].omega, components[n].heading, track.speed);
      linear[n] += d.conjugate() * components[n].complex_amplitude;
    }
  }
  return ShipModel(std::move(pressure), std::move(encounter_frequencies), spec, std::move(linear),
                   std::move(retardation));
}

}  // namespace sas::motion
