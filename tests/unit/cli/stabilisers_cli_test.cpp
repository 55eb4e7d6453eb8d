// The roll stabilisers through sas simulate and sas survey on the CLI tests' box barge (natural
// roll period about 11 s) given a U-tube tank tuned near 11 s and a pair of fins: beam-sea
// synchronous roll falls with each, --no-tank --no-fins is the bare barge to the last digit,
// fins at rest change nothing, and a tank wider than the ship is an error naming the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "barge_vessel.h"
#include "sas_cli_runner.h"

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using sas::test::CliResult;
using sas::test::parse_one_object;
using sas::test::run_sas;

// h_r + W w_r / (2 h_d) = 2.98 + 6.5 / 0.24 = 30.06 m = g (11 s / 2 pi)^2.
std::string stabilisers_block(double reservoir_spacing_m) {
  return "stabilisers {\n"
         "  u_tube_tank { length_m: 1.5 reservoir_width_m: 1.0 reservoir_spacing_m: " +
         std::to_string(reservoir_spacing_m) +
         " duct_height_m: 0.12 duct_centre_z_m: 2.5 fluid_height_m: 2.98 "
         "fluid_density_kg_m3: 1025 damping_ratio: 0.15 }\n"
         "  fins { area_m2: 1.5 lift_slope_per_rad: 3.0 arm_m: 3.5 max_angle_deg: 25 "
         "max_rate_deg_s: 20 roll_rate_gain_s: 3 servo_time_constant_s: 0.2 }\n"
         "}\n";
}

class StabilisersCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("sas_stabilisers_" + std::to_string(::getpid()));
    sas::test::write_barge_vessel(root_ / "bare");
    sas::test::write_barge_vessel(root_ / "stabilised");
    std::ofstream(root_ / "stabilised" / "vessel.pbtxt", std::ios::app) << stabilisers_block(6.5);
    db_ = root_ / "barge.hydro";
    const CliResult r = run_sas("hydro --vessel " + (root_ / "bare").string() +
                                " --loading LC1 --omega 0.3:1.5:0.1 --speed-kn 0:10:5 "
                                "--heading 0:180:90 --heel 0 --out " +
                                db_.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  // A regular beam sea at the barge's roll period (lambda = g T^2 / (2 pi) = 4.72 Lpp).
  static google::protobuf::Struct simulate(const std::string& vessel, const std::string& flags) {
    const CliResult r = run_sas("simulate --vessel " + (root_ / vessel).string() +
                                " --loading LC1 --db " + db_.string() +
                                " --heading 90 --lambda-over-lpp 4.72 --height 1 "
                                "--initial-roll 0 --duration 400 --dt 0.25 --json " +
                                flags);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return parse_one_object(r.out);
  }
  static double max_roll(const google::protobuf::Struct& o) {
    return o.fields().at("max_roll_deg").number_value();
  }

  static fs::path root_, db_;
};

fs::path StabilisersCli::root_;
fs::path StabilisersCli::db_;

TEST_F(StabilisersCli, TankAndFinsReduceBeamSeaRollAndOffIsTheBareHull) {
  const auto bare = simulate("bare", "--speed-kn 5");
  const auto off = simulate("stabilised", "--speed-kn 5 --no-tank --no-fins");
  const auto tank = simulate("stabilised", "--speed-kn 5 --no-fins");
  const auto fins = simulate("stabilised", "--speed-kn 5 --no-tank");
  const auto both = simulate("stabilised", "--speed-kn 5");
  std::printf(
      "barge, beam sea at its roll period, 5 kn: bare %.3f deg, tank %.3f, fins %.3f, "
      "both %.3f (tank natural period %.2f s, largest tank angle %.2f deg, fin angle "
      "%.2f deg)\n",
      max_roll(bare), max_roll(tank), max_roll(fins), max_roll(both),
      tank.fields().at("tank_natural_period_s").number_value(),
      tank.fields().at("max_tank_angle_deg").number_value(),
      fins.fields().at("max_fin_angle_deg").number_value());
  EXPECT_EQ(max_roll(off), max_roll(bare));  // to the last digit
  EXPECT_EQ(off.fields().at("max_heave_m").number_value(),
            bare.fields().at("max_heave_m").number_value());
  EXPECT_FALSE(off.fields().at("u_tube_tank").bool_value());
  EXPECT_TRUE(tank.fields().at("u_tube_tank").bool_value());
  EXPECT_TRUE(fins.fields().at("fins").bool_value());
  EXPECT_NEAR(tank.fields().at("tank_natural_period_s").number_value(), 11.0, 0.01);
  EXPECT_LT(max_roll(tank), 0.8 * max_roll(bare));
  EXPECT_LT(max_roll(fins), 0.9 * max_roll(bare));
  EXPECT_LT(max_roll(both), std::min(max_roll(tank), max_roll(fins)));
}

TEST_F(StabilisersCli, FinsAtRestChangeNothing) {
  const auto with = simulate("stabilised", "--speed-kn 0 --no-tank");
  const auto without = simulate("stabilised", "--speed-kn 0 --no-tank --no-fins");
  EXPECT_EQ(max_roll(with), max_roll(without));
  EXPECT_GT(with.fields().at("max_fin_angle_deg").number_value(), 0.1);  // they moved
}

TEST_F(StabilisersCli, SurveyTakesThemAndTheFlagsLeaveThemOut) {
  const auto survey = [&](const std::string& vessel, const std::string& flags,
                          const std::string& out) {
    const CliResult r = run_sas("survey --vessel " + (root_ / vessel).string() +
                                " --loading LC1 --db " + db_.string() +
                                " --lambda-over-lpp 4.72 --height 1 --heading 90 --speed-kn 5 "
                                "--initial-roll 0 --duration 400 --dt 0.25 --threads 1 --json "
                                "--out " +
                                (root_ / out).string() + " " + flags);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return parse_one_object(r.out).fields().at("max_roll_deg").number_value();
  };
  const double stabilised = survey("stabilised", "", "survey_on");
  const double off = survey("stabilised", "--no-tank --no-fins", "survey_off");
  EXPECT_EQ(off, survey("bare", "", "survey_bare"));
  EXPECT_LT(stabilised, 0.8 * off);
}

TEST_F(StabilisersCli, ATankWiderThanTheShipIsAnErrorNamingTheField) {
  const fs::path dir = root_ / "too_wide";
  sas::test::write_barge_vessel(dir);
  std::ofstream(dir / "vessel.pbtxt", std::ios::app) << stabilisers_block(7.5);
  const CliResult r = run_sas("simulate --vessel " + dir.string() + " --loading LC1 --db " +
                              db_.string() + " --heading 90 --lambda-over-lpp 4.72 --height 0.4");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("stabilisers.u_tube_tank"));
  EXPECT_THAT(r.err, HasSubstr("reservoir_spacing_m + reservoir_width_m = 8.5 m"));
  EXPECT_THAT(r.err, HasSubstr("particulars.beam_m 8 m"));
}

}  // namespace
