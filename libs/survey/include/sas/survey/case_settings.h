// How each run of a survey (or the one run of `sas simulate`) is modelled and integrated: the
// force model's options, the viscous roll damping and the time integration. Angles in radians.
#pragma once

#include <memory>
#include <string>

#include "sas/core/units.h"
#include "sas/damping/damping_table.h"
#include "sas/motion/radiation_frequencies.h"
#include "sas/motion/vessel_roll_damping.h"

namespace sas::survey {

enum class ViscousDamping {
  kIkeda,  ///< simplified Ikeda without its wave part (motion/vessel_roll_damping.h)
  kNone,   ///< the strip-theory radiation damping only
};

struct DampingSettings {
  ViscousDamping model = ViscousDamping::kIkeda;
  double amplitude = deg_to_rad(10.0);  ///< roll amplitude Ikeda is evaluated at [rad], > 0
  motion::RollDampingForm form = motion::RollDampingForm::kLinearQuadratic;
  double multiplier = 1.0;  ///< factor on the viscous damping, >= 0
  /// Iterative estimation (motion/iterated_damping_run.h): the amplitude is revised until it
  /// agrees with the maximum roll to `precision`, in at most `max_tries` simulations.
  bool iterate = false;
  double precision = deg_to_rad(0.5);  ///< [rad], > 0
  int max_tries = 10;                  ///< >= 1
  /// With `iterate`: the first guess of each run is the maximum roll of the table's best match
  /// (damping/damping_table.h), `amplitude` when the table is empty. The table is fixed before
  /// the survey starts (an earlier survey's results), so the runs do not depend on the order in
  /// which the workers finish.
  std::shared_ptr<const damping::DampingTable> first_guesses;

  /// Throws sas::InputError starting with `context` and naming the flag.
  void validate(const std::string& context) const;
};

struct ModelSettings {
  bool linear_froude_krylov = false;  ///< calm upright hull instead of the instantaneous one
  bool cummins = false;               ///< radiation by the Cummins convolution
  /// The frequency of each mode's A and B when not Cummins (sas/motion/radiation_frequencies.h).
  motion::RadiationFrequencies radiation_frequencies = motion::RadiationFrequencies::kPerMode;
  /// Damping of the surge, sway and yaw springs, fraction of critical (sas/motion/ship_model.h).
  double restraint_damping_ratio = 0.0;
  bool heeled_coefficients = false;         ///< A and B follow the instantaneous roll
  bool instantaneous_coefficients = false;  ///< A and B about the instantaneous surface
  bool u_tube_tank = true;                  ///< the vessel's U-tube tank, when it has one
  bool fins = true;                         ///< the vessel's fin stabilisers, when it has them
};

struct IntegrationSettings {
  double duration = 1200.0;               ///< simulated time [s], > 0
  double time_step = 0.25;                ///< RK4 step [s], > 0
  double output_interval = 0.5;           ///< sampling of the series the summary uses [s], > 0
  double initial_roll = deg_to_rad(2.0);  ///< roll seed at t = 0 [rad], |.| < 90 deg
  double threshold = deg_to_rad(25.0);    ///< for the time of first exceedance [rad], > 0
  /// A run that diverges (RK4 unstable at this step, e.g. fast in following seas) is run again
  /// at a quarter of the step, up to this many times (0..4; 0: it stays diverged, NaN).
  int diverged_retries = 0;

  /// Throws sas::InputError starting with `context` and naming the flag.
  void validate(const std::string& context) const;
};

struct CaseSettings {
  ModelSettings model;
  DampingSettings damping;
  IntegrationSettings integration;

  void validate(const std::string& context) const {
    damping.validate(context);
    integration.validate(context);
  }
};

}  // namespace sas::survey
