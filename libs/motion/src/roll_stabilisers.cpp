#include "sas/motion/roll_stabilisers.h"

#include <algorithm>
#include <cmath>

#include "sas/core/check.h"

namespace sas::motion {

UTubeTankCoefficients u_tube_tank_coefficients(const hull::UTubeTank& tank, double roll_axis_z,
                                               double gravity, const std::string& context) {
  const auto positive = [&](double v, const char* field) {
    SAS_THROW_UNLESS(std::isfinite(v) && v > 0.0, context, ": u_tube_tank.", field,
                     " must be > 0, got ", v);
  };
  positive(tank.length, "length");
  positive(tank.reservoir_width, "reservoir_width");
  positive(tank.reservoir_spacing, "reservoir_spacing");
  positive(tank.duct_height, "duct_height");
  positive(tank.fluid_density, "fluid_density");
  positive(gravity, "gravity");
  SAS_THROW_UNLESS(std::isfinite(tank.damping_ratio) && tank.damping_ratio >= 0.0, context,
                   ": u_tube_tank.damping_ratio must be >= 0, got ", tank.damping_ratio);
  SAS_THROW_UNLESS(std::isfinite(tank.duct_centre_z) && std::isfinite(roll_axis_z), context,
                   ": u_tube_tank.duct_centre_z and the roll axis must be finite");
  SAS_THROW_UNLESS(tank.fluid_height == 0.0 || tank.fluid_height > 0.5 * tank.duct_height, context,
                   ": u_tube_tank.fluid_height must be 0 (empty) or > duct_height / 2 = ",
                   0.5 * tank.duct_height, " m, got ", tank.fluid_height);
  UTubeTankCoefficients c;
  if (tank.fluid_height == 0.0) return c;
  const double w = tank.reservoir_spacing;
  const double q = 0.5 * tank.fluid_density * tank.reservoir_width * tank.length * w * w;
  c.a_tt = q * (tank.fluid_height + w * tank.reservoir_width / (2.0 * tank.duct_height));
  c.c_tt = q * gravity;
  c.c_tr = q * gravity;
  c.a_tr = q * (tank.fluid_height - (tank.duct_centre_z - roll_axis_z));
  c.b_tt = 2.0 * tank.damping_ratio * std::sqrt(c.a_tt * c.c_tt);
  return c;
}

double natural_frequency(const UTubeTankCoefficients& tank) {
  return tank.empty() ? 0.0 : std::sqrt(tank.c_tt / tank.a_tt);
}

FinCoefficients fin_coefficients(const hull::FinStabilisers& fins, double water_density,
                                 double speed, const std::string& context) {
  const auto positive = [&](double v, const char* field) {
    SAS_THROW_UNLESS(std::isfinite(v) && v > 0.0, context, ": fins.", field, " must be > 0, got ",
                     v);
  };
  positive(fins.area, "area");
  positive(fins.lift_slope, "lift_slope");
  positive(fins.arm, "arm");
  positive(fins.max_angle, "max_angle");
  positive(fins.max_rate, "max_rate");
  positive(fins.servo_time_constant, "servo_time_constant");
  positive(water_density, "water density");
  SAS_THROW_UNLESS(std::isfinite(fins.roll_rate_gain) && fins.roll_rate_gain >= 0.0, context,
                   ": fins.roll_rate_gain must be >= 0 s, got ", fins.roll_rate_gain);
  SAS_THROW_UNLESS(std::isfinite(speed) && speed >= 0.0, context,
                   ": the ship speed must be >= 0 m/s, got ", speed);
  FinCoefficients f;
  const double lift = water_density * fins.area * fins.lift_slope * fins.arm;  // both fins
  f.moment_per_angle = lift * speed * speed;
  f.moment_per_roll_rate = lift * fins.arm * speed;
  f.roll_rate_gain = fins.roll_rate_gain;
  f.max_angle = fins.max_angle;
  f.max_rate = fins.max_rate;
  f.servo_time_constant = fins.servo_time_constant;
  return f;
}

double fin_angle_rate(const FinCoefficients& f, double angle, double roll_rate) noexcept {
  const double command = std::clamp(-f.roll_rate_gain * roll_rate, -f.max_angle, f.max_angle);
  return std::clamp((command - angle) / f.servo_time_constant, -f.max_rate, f.max_rate);
}

double tank_energy(const UTubeTankCoefficients& t, double roll, double roll_rate,
                   const StabiliserState& s) noexcept {
  return 0.5 * t.a_tt * s.tank_rate * s.tank_rate + t.a_tr * roll_rate * s.tank_rate +
         0.5 * t.c_tt * s.tank_angle * s.tank_angle + t.c_tr * roll * s.tank_angle;
}

}  // namespace sas::motion
