// sas decay --write-loading: a decay record of the CLI tests' barge with known damping is
// written into its loading as the measured roll damping (energy method, less the strip-theory
// radiation B44), the file keeps its other lines and comments, a second write replaces the
// first, and sas simulate then uses it in place of Ikeda.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "barge_vessel.h"
#include "sas_cli_runner.h"

namespace {

using sas::test::parse_one_object;
using sas::test::run_sas;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

// phi'' + b1 phi' + b2 phi'|phi'| + w^2 phi = 0 from 15 deg by RK4 at 1 ms, sampled at 0.1 s.
std::string write_decay(const fs::path& path, double period, double b1, double b2) {
  std::ofstream out(path);
  out << "time_s,roll_deg\n";
  const double w2 = std::pow(2.0 * kPi / period, 2);
  double phi = 15.0 * kPi / 180.0, p = 0.0;
  const auto acc = [&](double x, double v) { return -b1 * v - b2 * v * std::abs(v) - w2 * x; };
  const double h = 1e-3;
  for (int step = 0; step <= 150000; ++step) {
    if (step % 100 == 0) out << step * h << ',' << phi * 180.0 / kPi << '\n';
    const double k1x = p, k1v = acc(phi, p);
    const double k2x = p + 0.5 * h * k1v, k2v = acc(phi + 0.5 * h * k1x, p + 0.5 * h * k1v);
    const double k3x = p + 0.5 * h * k2v, k3v = acc(phi + 0.5 * h * k2x, p + 0.5 * h * k2v);
    const double k4x = p + h * k3v, k4v = acc(phi + h * k3x, p + h * k3v);
    phi += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    p += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return path.string();
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(DecayWriteLoadingCli, WritesTheMeasuredDampingAndTheSimulatorUsesIt) {
  const fs::path dir =
      fs::temp_directory_path() / ("sas_decay_write_" + std::to_string(::getpid()));
  sas::test::write_barge_vessel(dir);
  std::ofstream(dir / "vessel.pbtxt", std::ios::app) << "# a comment that must survive\n";
  const std::string environment = "SAS_CACHE_DIR=" + (dir / "cache").string();
  const double period = 11.0, b1 = 2.0 * 0.08 * 2.0 * kPi / period;
  const std::string record = write_decay(dir / "decay.csv", period, b1, 0.3);
  const std::string decay = "decay --record " + record + " --vessel " + dir.string() +
                            " --loading LC1 --write-loading " + (dir / "vessel.pbtxt").string() +
                            " --json";
  const auto r = run_sas(decay, environment);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto o = parse_one_object(r.out);
  const auto& w = o.fields().at("written_loading").struct_value().fields();
  const double inertia = o.fields().at("roll_inertia_kg_m2").number_value();
  const double total = w.at("total_B1_N_m_s").number_value();
  const double radiation = w.at("radiation_B44_N_m_s").number_value();
  const double written = w.at("B1_N_m_s").number_value();
  std::printf(
      "barge decay: total B1 %.4g N m s (true %.4g), radiation B44 %.4g, written %.4g; "
      "B2 %.4g N m s^2 (true %.4g)\n",
      total, b1 * inertia, radiation, written, w.at("B2_N_m_s2").number_value(), 0.3 * inertia);
  EXPECT_NEAR(total, b1 * inertia, 0.03 * b1 * inertia);  // the energy method's 2-3 %
  EXPECT_GT(radiation, 0.0);
  EXPECT_NEAR(written, total - radiation, 1e-9 * total);
  const std::string text = read_text(dir / "vessel.pbtxt");
  EXPECT_THAT(text, HasSubstr("# a comment that must survive"));
  EXPECT_EQ(count(text, "measured_roll_damping {"), 1u);

  // Again: the block is replaced, not added.
  ASSERT_EQ(run_sas(decay, environment).exit_code, 0);
  EXPECT_EQ(count(read_text(dir / "vessel.pbtxt"), "measured_roll_damping {"), 1u);

  const auto s = run_sas("simulate --vessel " + dir.string() +
                             " --loading LC1 --heading 90 --lambda-over-lpp 2 --height 0.5 "
                             "--duration 30 --json",
                         environment);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto simulated = parse_one_object(s.out);
  const auto& sim = simulated.fields();
  EXPECT_EQ(sim.at("roll_damping_source").string_value(), "measured");
  EXPECT_NEAR(sim.at("roll_damping_linear_N_m_s").number_value(), written, 1e-8 * written);
  EXPECT_NEAR(sim.at("roll_damping_quadratic_N_m_s2").number_value(),
              w.at("B2_N_m_s2").number_value(), 1e-8 * w.at("B2_N_m_s2").number_value());

  // Another folder is refused (the hull file is named relative to the vessel's).
  const auto elsewhere =
      run_sas("decay --record " + record + " --vessel " + dir.string() +
                  " --loading LC1 --write-loading " + (dir / "cache" / "v.pbtxt").string(),
              environment);
  EXPECT_NE(elsewhere.exit_code, 0);
  EXPECT_THAT(elsewhere.err, HasSubstr("must be in the vessel's folder"));
  fs::remove_all(dir);
}

}  // namespace
