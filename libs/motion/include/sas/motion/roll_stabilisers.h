// Roll stabilisers in the simulator (ShipAtSea's flag 5), as terms of the roll equation.
//
// U-TUBE TANK (Stigter's model, in the form of Lloyd, "Seakeeping", ch. 13): the tank angle
// tau (the line joining the two free surfaces, relative to the ship, positive when the port
// reservoir rises) is an extra degree of freedom,
//   a_tt tau'' + b_tt tau' + c_tt tau = -a_tr phi'' - c_tr phi,
// and the tank's moment on the ship's roll is M_tank = -a_tr tau'' - c_tr tau. From the fluid's
// kinetic and potential energy along its path (up each reservoir, across the duct), with
// Q = rho_t w_r x_t W^2 / 2:
//   a_tt = Q (h_r + W w_r / (2 h_d)),  c_tt = c_tr = Q g,  a_tr = Q (h_r - z_d),
//   b_tt = 2 zeta_t sqrt(a_tt c_tt),
// w_r reservoir width, x_t length, W reservoir spacing, h_d duct height, h_r free surface above
// the duct centreline, z_d the duct centreline above the roll axis (O, on the waterline). The
// tank alone oscillates at w_t = sqrt(c_tt / a_tt) = sqrt(g / (h_r + W w_r / (2 h_d))). When tau
// follows -phi quasi-statically the tank's moment is +Q g phi: the free-surface loss of GM, so
// the loading's GM must be the solid one (without the tank's free-surface correction).
//
// FINS: a pair, port and starboard, deflected oppositely by alpha (positive when the moment is
// positive). Each fin also sees the flow angle of its own vertical velocity p r / U, so
//   M_fin = rho A C_La r (U^2 alpha - U r p),
// zero at rest; alpha follows the command clamp(-K p, +-alpha_max) through a first-order servo
// of time constant T with its rate limited to alpha'_max. Stall is not modelled.
#pragma once

#include <optional>
#include <string>

#include "sas/core/constants.h"
#include "sas/hull/roll_stabilisers.h"

namespace sas::motion {

/// The tank's coefficients [kg m^2, kg m^2/s, N m /rad].
struct UTubeTankCoefficients {
  double a_tt = 0.0, b_tt = 0.0, c_tt = 0.0;  ///< the tank's own inertia, damping, stiffness
  double a_tr = 0.0, c_tr = 0.0;              ///< the tank-roll couplings
  bool empty() const { return a_tt == 0.0; }
};

/// The fins at one ship speed.
struct FinCoefficients {
  double moment_per_angle = 0.0;      ///< rho A C_La r U^2 [N m/rad]
  double moment_per_roll_rate = 0.0;  ///< rho A C_La r^2 U [N m s/rad]
  double roll_rate_gain = 0.0;        ///< K [s]
  double max_angle = 0.0;             ///< [rad]
  double max_rate = 0.0;              ///< [rad/s]
  double servo_time_constant = 0.0;   ///< [s]
};

/// What the simulator integrates; either may be absent.
struct RollStabilisers {
  std::optional<UTubeTankCoefficients> tank;
  std::optional<FinCoefficients> fins;
  bool empty() const { return !tank && !fins; }
};

/// `roll_axis_z`: height of the roll axis above the baseline [m] (the midship draught: the
/// simulator rolls about O on the waterline). An empty tank (fluid_height 0) has all
/// coefficients 0. Throws sas::InputError starting with `context` on a bad geometry.
UTubeTankCoefficients u_tube_tank_coefficients(const hull::UTubeTank& tank, double roll_axis_z,
                                               double gravity, const std::string& context);

/// The tank's natural frequency on a fixed ship, sqrt(c_tt / a_tt) [rad/s]; 0 when empty.
double natural_frequency(const UTubeTankCoefficients& tank);

/// `water_density` [kg/m^3], `speed` [m/s] >= 0. Throws sas::InputError on a bad fin.
FinCoefficients fin_coefficients(const hull::FinStabilisers& fins, double water_density,
                                 double speed, const std::string& context);

/// The fins' roll moment [N m] at fin angle `angle` and roll rate `roll_rate`.
inline double fin_moment(const FinCoefficients& f, double angle, double roll_rate) noexcept {
  return f.moment_per_angle * angle - f.moment_per_roll_rate * roll_rate;
}

/// d(alpha)/dt of the servo toward the limited roll-rate command.
double fin_angle_rate(const FinCoefficients& f, double angle, double roll_rate) noexcept;

/// The stabilisers' state beside the ship's: tank angle and rate [rad, rad/s], fin angle [rad].
struct StabiliserState {
  double tank_angle = 0.0, tank_rate = 0.0, fin_angle = 0.0;
};

/// The roll equation with the stabilisers. `acceleration`: eta'' of the ship with the fins'
/// moment already among its loads but without the tank; `roll_response`: eta'' per unit roll
/// moment, the roll column of (M + A)^-1. Adds the tank's moment to `acceleration` (solving the
/// tank-roll inertia coupling exactly) and returns the tank's tau'' in `tank_acceleration`
/// (0 without a tank). No allocation, no throw.
template <class Vector6>
double couple_tank(const UTubeTankCoefficients& t, double roll, const StabiliserState& s,
                   const Vector6& roll_response, Vector6& acceleration) noexcept {
  // tau'' = -(a_tr phi'' + q)/a_tt with q the tank's other terms; M = k phi'' + m.
  const double q = t.b_tt * s.tank_rate + t.c_tt * s.tank_angle + t.c_tr * roll;
  const double k = t.a_tr * t.a_tr / t.a_tt;
  const double m = t.a_tr * q / t.a_tt - t.c_tr * s.tank_angle;
  const double g = roll_response[3];
  const double roll_acceleration = (acceleration[3] + g * m) / (1.0 - g * k);
  const double moment = k * roll_acceleration + m;
  acceleration += roll_response * moment;
  return -(t.a_tr * roll_acceleration + q) / t.a_tt;
}

/// The energy the tank adds to the ship's calm-water energy [J]:
/// 1/2 a_tt tau'^2 + a_tr phi' tau' + 1/2 c_tt tau^2 + c_tr phi tau (conserved together with
/// ShipModel::calm_water_energy when nothing is damped).
double tank_energy(const UTubeTankCoefficients& t, double roll, double roll_rate,
                   const StabiliserState& s) noexcept;

}  // namespace sas::motion
