// sas forced-oscillation end to end: a synthetic heave record (known A and B, ramped in, with a
// start transient) recovered through the JSON, a roll record in degrees with a moment column,
// a force that never settles flagged, and bad records named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "sas_cli_runner.h"

namespace {

using sas::test::parse_one_object;
using sas::test::run_sas;
using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;

// x = X r(t) sin(w t) with a half-cosine ramp r over three periods, F = A x'' + B x' + C x (the
// hydrodynamic part only) times (1 + growth t / duration), plus a transient decaying in 8 s.
std::string write_record(const std::string& name, const std::string& header, double scale_x,
                         double a, double b, double c, double omega, double duration,
                         double growth = 0.0) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream out(path);
  out << header << '\n';
  const double ramp = 3.0 * 2.0 * kPi / omega, s = kPi / ramp, x_a = 0.4;
  for (double t = 0.0; t <= duration; t += 0.05) {
    const bool ramping = t < ramp;
    const double g = ramping ? 0.5 * (1.0 - std::cos(s * t)) : 1.0;
    const double g1 = ramping ? 0.5 * s * std::sin(s * t) : 0.0;
    const double g2 = ramping ? 0.5 * s * s * std::cos(s * t) : 0.0;
    const double sn = std::sin(omega * t), cs = std::cos(omega * t);
    const double x = x_a * g * sn, v = x_a * (g1 * sn + g * omega * cs);
    const double acc = x_a * (g2 * sn + 2.0 * g1 * omega * cs - g * omega * omega * sn);
    double f = (a * acc + b * v + c * x) * (1.0 + growth * t / duration);
    f += 0.2 * x_a * std::hypot(c - a * omega * omega, b * omega) * std::exp(-t / 8.0) *
         std::cos(1.3 * omega * t);
    out << t << ',' << x * scale_x << ',' << f << '\n';
  }
  return path.string();
}

TEST(ForcedOscillationCli, JsonRecoversAddedMassAndDampingAndReportsTheWindow) {
  const std::string path = write_record("sas_forced_heave.csv", "time_s,motion_m,force_N", 1.0,
                                        1.5e6, 3.0e6, 2.01e7, 2.5, 120.0);
  const auto r = run_sas("forced-oscillation --record " + path +
                         " --mode heave --speed-kn 4 --restoring 2.01e7 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto o = parse_one_object(r.out);
  const auto& f = o.fields();
  EXPECT_NEAR(f.at("added_mass_kg").number_value(), 1.5e6, 0.01 * 1.5e6);
  EXPECT_NEAR(f.at("damping_N_s_per_m").number_value(), 3.0e6, 0.01 * 3.0e6);
  EXPECT_NEAR(f.at("omega_rad_s").number_value(), 2.5, 1e-6);
  EXPECT_TRUE(f.at("settled").bool_value());
  EXPECT_GT(f.at("window_start_s").number_value(), 3.0 * 2.0 * kPi / 2.5);
  EXPECT_GT(f.at("force_r_squared").number_value(), 0.999);
  EXPECT_EQ(f.at("speed_kn").number_value(), 4.0);
  for (const char* key : {"in_phase_force_N", "quadrature_force_N", "window_end_s",
                          "window_periods", "record_periods", "force_amplitude_drift"})
    EXPECT_TRUE(f.contains(key)) << key;
}

TEST(ForcedOscillationCli, RollInDegreesWithAMomentColumn) {
  const std::string path = write_record("sas_forced_roll.csv", "time_s,roll_deg,moment_N_m",
                                        180.0 / kPi, 4.0e9, 2.0e9, 3.4e9, 0.6, 400.0);
  const auto r =
      run_sas("forced-oscillation --record " + path + " --mode roll --restoring 3.4e9 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto o = parse_one_object(r.out);
  const auto& f = o.fields();
  EXPECT_NEAR(f.at("added_mass_kg_m2").number_value(), 4.0e9, 0.01 * 4.0e9);
  EXPECT_NEAR(f.at("damping_N_m_s").number_value(), 2.0e9, 0.01 * 2.0e9);
  EXPECT_NEAR(f.at("motion_amplitude_deg").number_value(), 0.4 * 180.0 / kPi, 1e-3);
}

TEST(ForcedOscillationCli, AForceThatDoesNotSettleIsFlagged) {
  const std::string path = write_record("sas_forced_growing.csv", "time_s,motion_m,force_N", 1.0,
                                        1.5e6, 3.0e6, 2.01e7, 2.5, 120.0, 0.5);
  const auto r = run_sas("forced-oscillation --record " + path + " --restoring 2.01e7 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(parse_one_object(r.out).fields().at("settled").bool_value());
  EXPECT_THAT(r.err, HasSubstr("does not settle"));
}

TEST(ForcedOscillationCli, BadRecordsAreClearErrors) {
  const std::string short_record = write_record("sas_forced_short.csv", "time_s,motion_m,force_N",
                                                1.0, 1.5e6, 3.0e6, 2.01e7, 2.5, 2.0);
  const auto too_short = run_sas("forced-oscillation --record " + short_record + " --restoring 1");
  EXPECT_NE(too_short.exit_code, 0);
  EXPECT_THAT(too_short.err, HasSubstr("too short for one period"));
  const auto path = std::filesystem::temp_directory_path() / "sas_forced_order.csv";
  {
    std::ofstream out(path);
    out << "time_s,motion_m,force_N\n";
    for (int i = 0; i < 40; ++i) out << (i == 20 ? 0.5 : 0.1 * i) << ',' << std::sin(i) << ",1\n";
  }
  const auto disordered =
      run_sas("forced-oscillation --record " + path.string() + " --restoring 1");
  EXPECT_NE(disordered.exit_code, 0);
  EXPECT_THAT(disordered.err, HasSubstr("time is not increasing at row 20"));
  const auto no_restoring = run_sas("forced-oscillation --record " + short_record);
  EXPECT_THAT(no_restoring.err, HasSubstr("--restoring"));
  const auto bad_mode = run_sas("forced-oscillation --record " + short_record + " --mode twist");
  EXPECT_THAT(bad_mode.err, HasSubstr("--mode must be"));
}

}  // namespace
