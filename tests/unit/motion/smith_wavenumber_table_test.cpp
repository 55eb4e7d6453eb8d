// The Smith table from a series in the wave number (smith_wavenumber_table.h) against the
// exact closed-form integrals of each component's own (the pressure model without the series,
// itself checked against a brute-force pressure integral in hull_pressure_model_test.cpp):
// loads from 41 random components, heeled to 40 deg, in head and oblique seas.
#include "sas/motion/smith_wavenumber_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

#include "analytic_hulls.h"
#include "sas/core/check.h"
#include "sas/core/units.h"

namespace sas::motion {
namespace {

constexpr double kLength = 100.0, kBeam = 20.0, kDepth = 14.0, kDraught = 6.0;
const Water kWater{};
constexpr double kOmegaMin = 0.2, kOmegaMax = 2.0;  // the ensemble's band [rad/s]

double wave_number(double omega) { return omega * omega / kWater.gravity; }

// 41 components, one per band, at random frequencies within it and random phases, as an
// ensemble member draws them; all at relative heading `mu`.
std::vector<EncounteredComponent> member_waves(double mu, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<EncounteredComponent> waves;
  const double d_omega = (kOmegaMax - kOmegaMin) / 41.0;
  for (int n = 0; n < 41; ++n) {
    const double omega = kOmegaMin + (n + unit(random)) * d_omega;
    const double amplitude = 0.3 * std::exp(-std::pow(omega - 0.6, 2) / 0.05);
    waves.push_back({amplitude, omega, wave_number(omega), mu, omega,
                     std::polar(amplitude, 2.0 * kPi * unit(random))});
  }
  return waves;
}

TEST(SmithWavenumberTable, LoadsEqualThoseOfEachComponentsOwnIntegrals) {
  const hull::Hull hull = test::make_wigley(kLength, kBeam, kDraught, kDepth, 21, 25);
  const HullPressureOptions options;
  const double scale = kWater.density * kWater.gravity * 0.44 * kLength * kBeam * kDraught;
  double largest = 0.0, smith_size = 0.0;
  for (double heading_deg : {180.0, 150.0, 100.0}) {
    const double mu = deg_to_rad(heading_deg);
    const auto table = std::make_shared<const SmithWavenumberTable>(
        hull, kDraught, std::sin(mu), wave_number(kOmegaMin), wave_number(kOmegaMax), options);
    // The remainder bound on this 20 m beam hull (radius 11.7 m, half band 0.2 rad/m).
    EXPECT_GE(table->degree(), 10u);
    EXPECT_LE(table->degree(), 40u);
    for (unsigned seed : {1u, 2u}) {
      const auto waves = member_waves(mu, seed);
      const HullPressureModel direct(hull, kDraught, kWater, waves, options);
      const HullPressureModel series(hull, kDraught, kWater, waves, options, table);
      HullPressureOptions without = options;
      without.smith_effect = false;
      const HullPressureModel hydrostatic(hull, kDraught, kWater, waves, without);
      std::vector<std::complex<double>> rotors(waves.size());
      for (double roll_deg : {0.0, -12.0, 25.0, 40.0}) {
        for (double time : {0.0, 7.0}) {
          for (std::size_t n = 0; n < waves.size(); ++n)
            rotors[n] = std::polar(1.0, -waves[n].omega_e * time);
          Vector6d eta = Vector6d::Zero();
          eta[2] = 0.3;
          eta[3] = deg_to_rad(roll_deg);
          eta[4] = deg_to_rad(1.0);
          const Vector6d a = direct.evaluate(eta, rotors), b = series.evaluate(eta, rotors);
          // The series' remainder is under 1e-13 of the contour's weight: what is left is
          // rounding, here allowed 1e-10 of the displacement (forces) and of the displacement
          // times 1 m (moments).
          for (int m = 1; m < 6; ++m) {
            EXPECT_NEAR(a[m], b[m], 1e-10 * scale)
                << "mode " << m << " heading " << heading_deg << " roll " << roll_deg;
            largest = std::max(largest, std::abs(a[m] - b[m]) / scale);
          }
          smith_size =
              std::max(smith_size, std::abs(a[3] - hydrostatic.evaluate(eta, rotors)[3]) / scale);
        }
      }
    }
  }
  // The Smith part itself is some 1e-3 of the scale: the test sees a wrong series.
  EXPECT_GT(smith_size, 1e-5);
  std::printf("largest difference %.1e of the displacement; Smith roll moment up to %.1e\n",
              largest, smith_size);
}

TEST(SmithWavenumberTable, AModelRefusesATableOfAnotherHeadingOrBand) {
  const hull::Hull hull = test::make_wigley(kLength, kBeam, kDraught, kDepth, 11, 13);
  const HullPressureOptions options;
  const auto waves = member_waves(deg_to_rad(150.0), 3);
  const auto head = std::make_shared<const SmithWavenumberTable>(
      hull, kDraught, std::sin(kPi), wave_number(kOmegaMin), wave_number(kOmegaMax), options);
  EXPECT_THROW(HullPressureModel(hull, kDraught, kWater, waves, options, head), InputError);
  const auto narrow = std::make_shared<const SmithWavenumberTable>(
      hull, kDraught, std::sin(deg_to_rad(150.0)), wave_number(0.5), wave_number(kOmegaMax),
      options);
  EXPECT_THROW(HullPressureModel(hull, kDraught, kWater, waves, options, narrow), InputError);
  const auto deeper = std::make_shared<const SmithWavenumberTable>(
      hull, kDraught + 0.5, std::sin(deg_to_rad(150.0)), wave_number(kOmegaMin),
      wave_number(kOmegaMax), options);
  EXPECT_THROW(HullPressureModel(hull, kDraught, kWater, waves, options, deeper), InputError);
}

TEST(SmithWavenumberTable, ABandTooWideForTheSeriesIsRefusedByName) {
  const hull::Hull hull = test::make_wigley(kLength, kBeam, kDraught, kDepth, 11, 13);
  try {
    SmithWavenumberTable(hull, kDraught, 0.0, 0.01, 20.0, HullPressureOptions{});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too wide for a series of degree 64"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(SmithWavenumberTable(hull, kDraught, 0.0, 0.3, 0.2, HullPressureOptions{}),
               InputError);
  EXPECT_THROW(SmithWavenumberTable(hull, kDraught, 1.5, 0.1, 0.2, HullPressureOptions{}),
               InputError);
}

}  // namespace
}  // namespace sas::motion
