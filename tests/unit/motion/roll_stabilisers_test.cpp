// The U-tube tank and the fins in the simulator, on a box barge (100 x 20 m, draught 6 m, GM
// 1 m, roll radius 7 m: natural roll frequency sqrt(g GM) / k = 0.447 rad/s): the tank's
// frequency against the manometer's, energy conservation of the coupled ship and tank, the
// reduction of beam-sea synchronous roll by a tuned tank and by fins at speed, the bare hull
// bit for bit when they are empty or at rest, the fins' limits, and the input checks.
#include "sas/motion/roll_stabilisers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "analytic_hulls.h"
#include "sas/core/check.h"
#include "sas/core/units.h"
#include "sas/io/vessel_loader.h"
#include "sas/motion/simulation.h"
#include "sas/strip/rigid_body.h"

namespace sas::motion {
namespace {

constexpr double kLength = 100.0, kBeam = 20.0, kDepth = 14.0, kDraught = 6.0, kGm = 1.0;
constexpr double kRadius = 7.0;  // roll radius of gyration [m]
const double kRollFrequency = std::sqrt(kStandardGravity * kGm) / kRadius;

struct Barge {
  hull::Hull hull = test::make_box(kLength, kBeam, kDepth, 11);
  double mass = Water{}.density * kLength * kBeam * kDraught;
  // damping_ratio: viscous roll damping, fraction of critical (no radiation damping here).
  ShipModel model(RollStabilisers stabilisers, std::vector<EncounteredComponent> waves = {},
                  double damping_ratio = 0.0) const {
    const double km = kDraught / 2.0 + kBeam * kBeam / (12.0 * kDraught);
    strip::RigidBodyMass body;
    body.mass = mass;
    body.centre_of_gravity = {0.0, 0.0, km - kGm - kDraught};
    body.radii_of_gyration = {kRadius, 25.0, 25.0};
    ShipModelSpec spec;
    spec.rigid_mass = strip::rigid_body_mass_matrix(body);
    spec.mass = mass;
    spec.centre_of_gravity = body.centre_of_gravity;
    spec.radiation_omega_e = kRollFrequency;
    spec.restraint.damping_ratio = 0.0;
    spec.ramp_duration = 30.0;
    spec.viscous.linear = 2.0 * damping_ratio * mass * kRadius * kRadius * kRollFrequency;
    spec.stabilisers = std::move(stabilisers);
    HullPressureModel pressure(hull, kDraught, Water{}, std::move(waves), {});
    std::vector<Vector6cd> linear = pressure.linear_excitation();
    return ShipModel(std::move(pressure), spec, std::move(linear));
  }
};

// A tank across the barge tuned to `omega` [rad/s]: reservoirs 2 m wide 16 m apart, 5 m long,
// fluid 4 m above the duct centreline at 1 m above the baseline; the duct height follows from
// h_r + W w_r / (2 h_d) = g / omega^2.
hull::UTubeTank tank_tuned_to(double omega, double damping_ratio) {
  hull::UTubeTank t;
  t.length = 5.0;
  t.reservoir_width = 2.0;
  t.reservoir_spacing = 16.0;
  t.duct_centre_z = 1.0;
  t.fluid_height = 4.0;
  t.fluid_density = 1025.0;
  t.damping_ratio = damping_ratio;
  t.duct_height = t.reservoir_spacing * t.reservoir_width /
                  (2.0 * (kStandardGravity / (omega * omega) - t.fluid_height));
  return t;
}

RollStabilisers with_tank(const hull::UTubeTank& t) {
  RollStabilisers s;
  s.tank = u_tube_tank_coefficients(t, kDraught, kStandardGravity, "test");
  return s;
}

hull::FinStabilisers fin_pair(double gain, double area = 10.0) {
  hull::FinStabilisers f;
  f.area = area;
  f.lift_slope = 3.0;
  f.arm = 9.0;
  f.max_angle = deg_to_rad(25.0);
  f.max_rate = deg_to_rad(15.0);
  f.roll_rate_gain = gain;
  f.servo_time_constant = 0.2;
  return f;
}

RollStabilisers with_fins(double gain, double speed, double area = 10.0) {
  RollStabilisers s;
  s.fins = fin_coefficients(fin_pair(gain, area), Water{}.density, speed, "test");
  return s;
}

// A regular beam wave (travelling to port) of amplitude `a` [m] at the barge's roll frequency.
std::vector<EncounteredComponent> synchronous_beam_wave(double a) {
  const double omega = kRollFrequency, k = omega * omega / kStandardGravity;
  return {{a, omega, k, kPi / 2.0, omega, {a, 0.0}}};
}

SimulationOptions beam_sea_run() {
  SimulationOptions o;
  o.duration = 500.0;
  o.time_step = 0.2;
  o.output_interval = 0.2;
  return o;
}

// The largest roll after the transient (t > 300 s) [rad].
double steady_max_roll(const SimulationResult& run) {
  double worst = 0.0;
  for (const TimeSample& s : run.series)
    if (s.time > 300.0) worst = std::max(worst, std::abs(s.position[3]));
  return worst;
}

void expect_same_run(const SimulationResult& a, const SimulationResult& b) {
  ASSERT_EQ(a.series.size(), b.series.size());
  for (std::size_t i = 0; i < a.series.size(); ++i) {
    ASSERT_EQ(a.series[i].position, b.series[i].position) << "sample " << i;
    ASSERT_EQ(a.series[i].velocity, b.series[i].velocity) << "sample " << i;
  }
}

TEST(UTubeTank, NaturalFrequencyOfAUniformTubeIsTheManometers) {
  // Reservoirs as wide as the duct is high: a uniform U-tube of fluid length L = 2 h_r + W,
  // whose frequency is the textbook sqrt(2 g / L). Same formula, to rounding.
  hull::UTubeTank t = tank_tuned_to(0.5, 0.1);
  t.reservoir_width = t.duct_height = 1.0;
  t.fluid_height = 3.0;
  const UTubeTankCoefficients c = u_tube_tank_coefficients(t, kDraught, kStandardGravity, "test");
  const double fluid_length = 2.0 * t.fluid_height + t.reservoir_spacing;
  EXPECT_NEAR(natural_frequency(c), std::sqrt(2.0 * kStandardGravity / fluid_length), 1e-12);
  // The stiffness is the free-surface moment of the two reservoirs (rho g i, i = x_t w W^2 / 2
  // without the reservoirs' own w^3 / 12 terms), and the damping the ratio's share of critical.
  EXPECT_NEAR(c.c_tt, 1025.0 * kStandardGravity * t.length * 1.0 * 16.0 * 16.0 / 2.0, 1e-6);
  EXPECT_NEAR(c.b_tt / (2.0 * std::sqrt(c.a_tt * c.c_tt)), 0.1, 1e-12);
  // Tuning by the duct height reproduces the frequency asked for.
  const UTubeTankCoefficients tuned =
      u_tube_tank_coefficients(tank_tuned_to(0.31, 0.1), kDraught, kStandardGravity, "test");
  EXPECT_NEAR(natural_frequency(tuned), 0.31, 1e-12);
}

TEST(UTubeTank, TheTankAloneOscillatesAtItsNaturalFrequency) {
  // A tank of 1 % of the fluid of the one above released from 5 deg on a ship at rest: the ship
  // hardly moves, and the tank's angle swings at sqrt(c_tt / a_tt), read from its zero
  // crossings. The ship's small roll shifts the frequency by terms of the order of
  // a_tr^2 / (a_tt I44), 0.1 % here (asserted 0.5 %).
  const Barge barge;
  hull::UTubeTank t = tank_tuned_to(1.2, 0.0);
  t.length = 0.05;
  const ShipModel model = barge.model(with_tank(t));
  SimulationOptions o;
  o.duration = 60.0;
  o.time_step = 0.01;
  o.output_interval = 0.01;
  o.initial_stabilisers.tank_angle = deg_to_rad(5.0);
  const SimulationResult run = simulate(model, o);
  std::vector<double> crossings;
  double largest_roll = 0.0;
  for (std::size_t i = 1; i < run.series.size(); ++i) {
    const double a = run.series[i - 1].stabilisers.tank_angle;
    const double b = run.series[i].stabilisers.tank_angle;
    if (a < 0.0 && b >= 0.0)
      crossings.push_back(run.series[i - 1].time + o.output_interval * a / (a - b));
    largest_roll = std::max(largest_roll, std::abs(run.series[i].position[3]));
  }
  ASSERT_GE(crossings.size(), 8u);
  const double period =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  std::printf("tank-alone period %.4f s, analytic %.4f s; largest roll %.4f deg\n", period,
              2.0 * kPi / 1.2, rad_to_deg(largest_roll));
  EXPECT_NEAR(period, 2.0 * kPi / 1.2, 0.005 * 2.0 * kPi / 1.2);
  EXPECT_LT(largest_roll, deg_to_rad(0.1));
}

// The largest error of ship + tank energy over a 200 s free roll from 10 deg at step dt,
// relative to the energy set in motion.
double coupled_energy_drift(double dt) {
  const Barge barge;
  const ShipModel model = barge.model(with_tank(tank_tuned_to(kRollFrequency, 0.0)));
  const UTubeTankCoefficients& tank = *model.spec().stabilisers.tank;
  SimulationOptions o;
  o.duration = 200.0;
  o.time_step = dt;
  o.output_interval = 0.5;
  o.initial_position[3] = deg_to_rad(10.0);
  const SimulationResult run = simulate(model, o);
  EXPECT_EQ(run.terminal, TerminalState::kCompleted);
  const auto energy = [&](const TimeSample& s) {
    return model.calm_water_energy(s.position, s.velocity) +
           tank_energy(tank, s.position[3], s.velocity[3], s.stabilisers);
  };
  const double initial = energy(run.series.front());
  const double exchanged = initial - model.calm_water_energy(Vector6d::Zero(), Vector6d::Zero());
  double worst = 0.0, largest_tank_angle = 0.0;
  for (const TimeSample& s : run.series) {
    worst = std::max(worst, std::abs(energy(s) - initial));
    largest_tank_angle = std::max(largest_tank_angle, std::abs(s.stabilisers.tank_angle));
  }
  EXPECT_GT(largest_tank_angle, deg_to_rad(5.0));  // the tank took part
  return worst / exchanged;
}

TEST(UTubeTank, ShipAndTankConserveEnergyWithoutDamping) {
  const double coarse = coupled_energy_drift(0.1), fine = coupled_energy_drift(0.05);
  std::printf("ship + tank energy drift over 200 s: %.3g at dt 0.1 s, %.3g at dt 0.05 s\n", coarse,
              fine);
  // A coupling that were not the derivative of one Lagrangian (a sign, a missing a_tr phi'' in
  // either equation) drifts by O(1); RK4's own error falls as dt^4.
  EXPECT_LT(coarse, 1e-4);
  EXPECT_GT(coarse / fine, 8.0);
}

TEST(UTubeTank, TunedTankReducesBeamSeaSynchronousRoll) {
  const Barge barge;
  const auto wave = synchronous_beam_wave(0.25);
  const double bare = steady_max_roll(simulate(barge.model({}, wave, 0.03), beam_sea_run()));
  const double tuned = steady_max_roll(simulate(
      barge.model(with_tank(tank_tuned_to(kRollFrequency, 0.2)), wave, 0.03), beam_sea_run()));
  const double detuned = steady_max_roll(
      simulate(barge.model(with_tank(tank_tuned_to(2.0 * kRollFrequency, 0.2)), wave, 0.03),
               beam_sea_run()));
  std::printf(
      "beam-sea synchronous roll: bare %.3f deg, tuned tank %.3f deg (%.0f %% less), "
      "tank tuned to twice the roll frequency %.3f deg\n",
      rad_to_deg(bare), rad_to_deg(tuned), 100.0 * (1.0 - tuned / bare), rad_to_deg(detuned));
  EXPECT_GT(bare, deg_to_rad(3.0));
  EXPECT_LT(tuned, 0.6 * bare);
  EXPECT_LT(tuned, detuned);  // the tuning is what works
}

TEST(UTubeTank, EmptyTankIsTheBareHullBitForBit) {
  const Barge barge;
  hull::UTubeTank empty = tank_tuned_to(kRollFrequency, 0.2);
  empty.fluid_height = 0.0;
  const RollStabilisers stabilisers = with_tank(empty);
  ASSERT_TRUE(stabilisers.tank && stabilisers.tank->empty());
  SimulationOptions o = beam_sea_run();
  o.duration = 100.0;
  o.initial_position[3] = deg_to_rad(2.0);
  const auto wave = synchronous_beam_wave(0.25);
  expect_same_run(simulate(barge.model({}, wave, 0.03), o),
                  simulate(barge.model(stabilisers, wave, 0.03), o));
}

TEST(Fins, ReduceBeamSeaSynchronousRollAtSpeed) {
  const Barge barge;
  const auto wave = synchronous_beam_wave(0.25);
  const double bare = steady_max_roll(simulate(barge.model({}, wave, 0.03), beam_sea_run()));
  const double fixed =
      steady_max_roll(simulate(barge.model(with_fins(0.0, 6.0), wave, 0.03), beam_sea_run()));
  const double active =
      steady_max_roll(simulate(barge.model(with_fins(2.0, 6.0), wave, 0.03), beam_sea_run()));
  // Linear estimate: the fins add B = rho A C_La r (U^2 K + U r) to B44 = 2 zeta I omega, so
  // the synchronous amplitude scales by zeta / (zeta + B / (2 I omega)).
  const FinCoefficients f = *with_fins(2.0, 6.0).fins;
  const double critical = 2.0 * barge.mass * kRadius * kRadius * kRollFrequency;
  const double added = (f.moment_per_angle * 2.0 + f.moment_per_roll_rate) / critical;
  std::printf(
      "beam-sea synchronous roll at 6 m/s: bare %.3f deg, fixed fins %.3f deg, fins with "
      "gain 2 s %.3f deg (%.0f %% less; linear estimate %.3f deg)\n",
      rad_to_deg(bare), rad_to_deg(fixed), rad_to_deg(active), 100.0 * (1.0 - active / bare),
      rad_to_deg(bare * 0.03 / (0.03 + added)));
  EXPECT_LT(fixed, bare);  // their own lift damping
  EXPECT_LT(active, 0.6 * bare);
  // Within 15 % of the linear estimate: the servo lags by about omega T = 5 deg, and the
  // hull's restoring is not quite linear.
  EXPECT_NEAR(active, bare * 0.03 / (0.03 + added), 0.15 * active);
}

TEST(Fins, AtRestOrLeftOutTheyAreTheBareHullBitForBit) {
  const Barge barge;
  SimulationOptions o = beam_sea_run();
  o.duration = 100.0;
  o.initial_position[3] = deg_to_rad(2.0);
  const auto wave = synchronous_beam_wave(0.25);
  const SimulationResult bare = simulate(barge.model({}, wave, 0.03), o);
  const SimulationResult at_rest = simulate(barge.model(with_fins(2.0, 0.0), wave, 0.03), o);
  expect_same_run(bare, at_rest);
  // They did move: lift is zero at rest, not the fins.
  double largest = 0.0;
  for (const TimeSample& s : at_rest.series)
    largest = std::max(largest, std::abs(s.stabilisers.fin_angle));
  EXPECT_GT(largest, deg_to_rad(1.0));
}

TEST(Fins, NeverExceedTheirAngleOrRate) {
  // Fins a tenth the size with a high gain: cancelling the wave moment would need about 50 deg,
  // so the command saturates.
  const Barge barge;
  const ShipModel model = barge.model(with_fins(200.0, 6.0, 1.0), synchronous_beam_wave(0.5), 0.03);
  SimulationOptions o = beam_sea_run();
  o.duration = 200.0;
  o.time_step = 0.05;
  o.output_interval = 0.05;
  const SimulationResult run = simulate(model, o);
  const hull::FinStabilisers limits = fin_pair(200.0, 1.0);
  double largest = 0.0, fastest = 0.0;
  for (std::size_t i = 0; i < run.series.size(); ++i) {
    largest = std::max(largest, std::abs(run.series[i].stabilisers.fin_angle));
    if (i > 0)
      fastest = std::max(fastest, std::abs(run.series[i].stabilisers.fin_angle -
                                           run.series[i - 1].stabilisers.fin_angle) /
                                      o.output_interval);
  }
  std::printf("largest fin angle %.4f deg (limit 25), fastest %.4f deg/s (limit 15)\n",
              rad_to_deg(largest), rad_to_deg(fastest));
  EXPECT_LE(largest, limits.max_angle * (1.0 + 1e-9));
  EXPECT_GT(largest, 0.99 * limits.max_angle);  // the limit was reached, so it was tested
  EXPECT_LE(fastest, limits.max_rate * (1.0 + 1e-9));
  EXPECT_GT(fastest, 0.99 * limits.max_rate);
}

TEST(RollStabilisers, BadInputIsAClearError) {
  hull::UTubeTank half_full = tank_tuned_to(kRollFrequency, 0.2);
  half_full.fluid_height = 0.1;  // below the duct's top
  try {
    u_tube_tank_coefficients(half_full, kDraught, kStandardGravity, "test");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("u_tube_tank.fluid_height"), std::string::npos)
        << e.what();
  }
  hull::FinStabilisers fins = fin_pair(1.0);
  fins.servo_time_constant = 0.0;
  EXPECT_THROW(fin_coefficients(fins, 1025.0, 5.0, "test"), InputError);
  EXPECT_THROW(fin_coefficients(fin_pair(1.0), 1025.0, -1.0, "test"), InputError);
}

// The barge as a vessel file with a tank whose breadth is `breadth_m` in all.
std::string vessel_text(double spacing_m) {
  return "schema_version: 1\nname: \"box\"\n"
         "particulars { lpp_m: 100 beam_m: 20 depth_m: 14 design_draught_m: 6 }\n"
         "hull { file: \"box.csv\" }\n"
         "loading_conditions { name: \"LC1\" even_keel_draught_m: 6 gm_m: 1 }\n"
         "stabilisers {\n"
         "  u_tube_tank { length_m: 5 reservoir_width_m: 2 reservoir_spacing_m: " +
         std::to_string(spacing_m) +
         " duct_height_m: 0.4 duct_centre_z_m: 1 fluid_height_m: 9 fluid_density_kg_m3: 1025 "
         "damping_ratio: 0.2 }\n"
         "  fins { area_m2: 10 lift_slope_per_rad: 3 arm_m: 9 max_angle_deg: 25 "
         "max_rate_deg_s: 15 roll_rate_gain_s: 2 servo_time_constant_s: 0.2 }\n"
         "}\n";
}

TEST(RollStabilisers, VesselFileCarriesThemAndRejectsATankWiderThanTheShip) {
  const std::string dir = std::string(SAS_BINARY_DIR) + "/test_cache/stabiliser_box";
  std::filesystem::create_directories(dir);
  {
    std::ofstream hull(dir + "/box.csv");
    hull << "station_x_m,y_m,z_m\n";
    for (int x : {-50, 0, 50}) hull << x << ",0,0\n" << x << ",10,0\n" << x << ",10,14\n";
  }
  const hull::Vessel vessel = io::load_vessel_from_text(vessel_text(16.0), "box.pbtxt", dir);
  ASSERT_TRUE(vessel.stabilisers.u_tube_tank && vessel.stabilisers.fins);
  EXPECT_DOUBLE_EQ(vessel.stabilisers.u_tube_tank->fluid_height, 9.0);
  EXPECT_DOUBLE_EQ(vessel.stabilisers.fins->max_angle, deg_to_rad(25.0));
  EXPECT_DOUBLE_EQ(vessel.stabilisers.fins->max_rate, deg_to_rad(15.0));
  try {
    io::load_vessel_from_text(vessel_text(19.0), "box.pbtxt", dir);
    FAIL() << "a 21 m tank in a 20 m ship was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("stabilisers.u_tube_tank"), std::string::npos) << what;
    EXPECT_NE(what.find("reservoir_spacing_m + reservoir_width_m = 21"), std::string::npos) << what;
    EXPECT_NE(what.find("particulars.beam_m 20"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace sas::motion
