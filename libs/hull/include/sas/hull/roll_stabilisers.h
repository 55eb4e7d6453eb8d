// A vessel's roll stabilisers as configured (plain, validated data; SI): a passive U-tube
// anti-roll tank and a pair of active fins. The simulator's equations for them are in
// sas/motion/roll_stabilisers.h.
#pragma once

#include <optional>

namespace sas::hull {

/// A passive U-tube tank: two wing reservoirs joined by a duct across the ship, hull frame.
/// The fluid's path runs up each reservoir's centreline from the duct centreline to the free
/// surface and along the duct centreline between the reservoir centrelines.
struct UTubeTank {
  double length = 0.0;             ///< fore-aft extent of reservoirs and duct [m], > 0
  double reservoir_width = 0.0;    ///< athwartships width of each reservoir [m], > 0
  double reservoir_spacing = 0.0;  ///< between the reservoir centrelines [m], > reservoir_width
  double duct_height = 0.0;        ///< vertical height of the duct [m], > 0
  double duct_centre_z = 0.0;      ///< duct centreline above the baseline [m]
  /// Free surface at rest above the duct centreline [m]: 0 = empty, else > duct_height / 2.
  double fluid_height = 0.0;
  double fluid_density = 0.0;  ///< [kg/m^3], > 0
  double damping_ratio = 0.0;  ///< the tank's internal damping, fraction of critical, >= 0
};

/// A pair of active fins (port and starboard, deflected oppositely), roll-rate feedback:
/// commanded angle -gain * roll rate, limited to max_angle, reached through a first-order
/// servo of time constant servo_time_constant whose rate is limited to max_rate.
struct FinStabilisers {
  double area = 0.0;                 ///< of one fin [m^2], > 0
  double lift_slope = 0.0;           ///< dC_L/d(alpha) [1/rad], > 0
  double arm = 0.0;                  ///< roll axis to each fin's centre of pressure [m], > 0
  double max_angle = 0.0;            ///< [rad], > 0
  double max_rate = 0.0;             ///< [rad/s], > 0
  double roll_rate_gain = 0.0;       ///< fin angle per roll rate [s], >= 0
  double servo_time_constant = 0.0;  ///< [s], > 0
};

struct RollStabiliserConfig {
  std::optional<UTubeTank> u_tube_tank;
  std::optional<FinStabilisers> fins;
};

}  // namespace sas::hull
