// The hydrostatic and Froude-Krylov load on the instantaneous hull against analytic results
// (wall-sided box), the independent linear Froude-Krylov integration of sas::strip, and a brute
// force integration of the exact pressure over the instantaneous wetted contour.
#include "sas/motion/hull_pressure_model.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <complex>

#include "analytic_hulls.h"
#include "sas/core/units.h"
#include "sas/hull/section_clip.h"
#include "sas/strip/froude_krylov.h"

namespace sas::motion {
namespace {

constexpr double kLength = 100.0, kBeam = 20.0, kDepth = 14.0, kDraught = 6.0;
const Water kWater{};

// Every point kept: these tests check the integration against exact references.
HullPressureOptions exact(FroudeKrylovModel model = FroudeKrylovModel::kNonlinear) {
  HullPressureOptions o;
  o.froude_krylov = model;
  o.simplify_tolerance = 0.0;
  return o;
}

std::vector<EncounteredComponent> one_wave(double amplitude, double omega, double heading) {
  const double k = omega * omega / kWater.gravity;
  return {{amplitude, omega, k, heading, omega, std::complex<double>(amplitude, 0.0)}};
}

Vector6d pose(double heave, double roll, double pitch = 0.0) {
  Vector6d eta = Vector6d::Zero();
  eta[2] = heave;
  eta[3] = roll;
  eta[4] = pitch;
  return eta;
}

TEST(HullPressureModel, HeeledBoxMeetsTheWallSidedFormulaExactly) {
  const hull::Hull box = test::make_box(kLength, kBeam, kDepth);
  const HullPressureModel model(box, kDraught, kWater, {}, exact());
  const double volume = kLength * kBeam * kDraught;
  for (double heel_deg : {5.0, 15.0, 25.0}) {
    const double phi = deg_to_rad(heel_deg);
    const Vector6d load = model.evaluate(pose(0.0, phi), {});
    // Wall-sided: about the waterline centre the volume is unchanged and B moves towards the
    // immersed (starboard, -y) side: y' = -B^2 tan(phi) / (12 T), and up to
    // z' = T/2 + B^2 tan^2(phi) / (24 T) above the keel.
    const double yb = -kBeam * kBeam * std::tan(phi) / (12.0 * kDraught);
    const double zb = kDraught / 2.0 +
                      kBeam * kBeam * std::tan(phi) * std::tan(phi) / (24.0 * kDraught) - kDraught;
    const double horizontal = yb * std::cos(phi) - zb * std::sin(phi);
    const double rho_g_v = kWater.density * kWater.gravity * volume;
    // Exact polygon integrals and a constant section: only rounding remains.
    EXPECT_NEAR(load[2], rho_g_v, 1e-10 * rho_g_v) << heel_deg;
    EXPECT_NEAR(load[3], rho_g_v * horizontal, 1e-9 * rho_g_v) << heel_deg;
    EXPECT_NEAR(load[4], 0.0, 1e-9 * rho_g_v * kLength) << heel_deg;
  }
}

TEST(HullPressureModel, ObliqueWaveOnABoxMeetsTheClosedFormSectionIntegrals) {
  // Linear Froude-Krylov on a box: per section, the bottom gives B e^{-kT} sinc(ks B / 2) in
  // heave and the two sides -2i sin(ks B / 2) (1 - e^{-kT}) / k in sway, times the hull's own
  // longitudinal sum S = sum_i w_i e^{i kc x_i}. The section integrals are closed forms along
  // each edge, so only rounding remains.
  const hull::Hull box = test::make_box(kLength, kBeam, kDepth);
  const double amplitude = 0.7, omega = 0.8, mu = deg_to_rad(135.0);
  const HullPressureModel model(box, kDraught, kWater, one_wave(amplitude, omega, mu),
                                exact(FroudeKrylovModel::kLinear));
  const double k = omega * omega / kWater.gravity;
  const double kc = k * std::cos(mu), ks = k * std::sin(mu);
  std::complex<double> s{};
  for (std::size_t i = 0; i < box.sections().size(); ++i)
    s += box.weights()[i] * std::polar(1.0, kc * box.sections()[i].x);
  const double rho_g_a = kWater.density * kWater.gravity * amplitude;
  const std::complex<double> heave =
      rho_g_a * kBeam * std::exp(-k * kDraught) * std::sin(ks * kBeam / 2) / (ks * kBeam / 2) * s;
  const std::complex<double> sway = rho_g_a * std::complex<double>(0.0, -2.0) *
                                    std::sin(ks * kBeam / 2) * (1.0 - std::exp(-k * kDraught)) / k *
                                    s;
  // Roll about O: the sides' -Z N_Y with int_{-T}^0 Z e^{kZ} dZ, the bottom's Y N_Z with
  // int_{-b}^{b} y e^{i ks y} dy = 2i (sin(ks b) / ks^2 - b cos(ks b) / ks), b = B / 2.
  const double b = kBeam / 2, t = kDraught;
  const double z_moment = -1.0 / (k * k) + std::exp(-k * t) * (t / k + 1.0 / (k * k));
  const std::complex<double> roll =
      rho_g_a *
      (std::complex<double>(0.0, 2.0) * std::sin(ks * b) * z_moment +
       std::exp(-k * t) * std::complex<double>(0.0, 2.0) *
           (std::sin(ks * b) / (ks * ks) - b * std::cos(ks * b) / ks)) *
      s;
  const Vector6cd f = model.linear_excitation()[0];
  EXPECT_LT(std::abs(f[2] - heave), 1e-12 * std::abs(heave));
  EXPECT_LT(std::abs(f[1] - sway), 1e-12 * std::abs(sway));
  EXPECT_LT(std::abs(f[3] - roll), 1e-12 * std::abs(roll));
}

// The complex amplitude F of the wave part of the load, F(t) = Re{F r}, from two rotors.
Vector6cd wave_amplitude(const HullPressureModel& model, const Vector6d& eta) {
  const std::complex<double> one{1.0, 0.0}, minus_i{0.0, -1.0}, zero{0.0, 0.0};
  const Vector6d calm = model.evaluate(eta, std::span(&zero, 1));
  const Vector6d re = model.evaluate(eta, std::span(&one, 1)) - calm;
  const Vector6d im = model.evaluate(eta, std::span(&minus_i, 1)) - calm;
  return re.cast<std::complex<double>>() +
         std::complex<double>(0.0, 1.0) * im.cast<std::complex<double>>();
}

class SmallWaveLoads : public ::testing::TestWithParam<double> {};

TEST_P(SmallWaveLoads, MatchTheLinearFroudeKrylovOfStripTheory) {
  const hull::Hull hull = test::make_wigley(kLength, kBeam, kDraught, kDepth, 21, 17);
  const double mu = deg_to_rad(GetParam()), omega = 0.8, amplitude = 1e-3;
  const auto waves = one_wave(amplitude, omega, mu);
  const HullPressureModel nonlinear(hull, kDraught, kWater, waves, exact());
  const HullPressureModel linear(hull, kDraught, kWater, waves, exact(FroudeKrylovModel::kLinear));

  const auto sections =
      strip::froude_krylov_sections(hull, kDraught, {omega, mu, 0.0}, kWater.gravity);
  const strip::Vector6cd reference =
      strip::froude_krylov_forces(hull, sections, kWater).conjugate() * amplitude;
  const Vector6cd from_nonlinear = wave_amplitude(nonlinear, Vector6d::Zero());
  const Vector6cd from_linear = linear.linear_excitation()[0];
  const double scale = reference.cwiseAbs().maxCoeff();
  for (int j = 1; j < 6; ++j) {
    // The nonlinear load differs from the linear one by O(k a) = 7e-5 relative.
    EXPECT_LT(std::abs(from_nonlinear[j] - reference[j]), 2e-4 * scale) << "mode " << j + 1;
    // Same integral by another quadrature.
    EXPECT_LT(std::abs(from_linear[j] - reference[j]), 1e-6 * scale) << "mode " << j + 1;
  }
}

INSTANTIATE_TEST_SUITE_P(Headings, SmallWaveLoads, ::testing::Values(180.0, 135.0, 90.0, 30.0));

// Brute force: the exact pressure -rho g Z + rho g Re{c e^{i k (X cos mu + Y sin mu)} e^{kZ}}
// integrated over each station's instantaneous wetted contour, edges cut into 2 cm pieces,
// wet where Z < zeta(X, Y) with zeta evaluated at the piece.
Vector6d brute_force_load(const hull::Hull& hull, const Vector6d& eta,
                          const EncounteredComponent& w) {
  const Eigen::Matrix3d r = attitude_matrix(eta);
  const double rho_g = kWater.density * kWater.gravity;
  const double kc = w.wave_number * std::cos(w.heading), ks = w.wave_number * std::sin(w.heading);
  Vector6d load = Vector6d::Zero();
  const auto sections = hull.sections();
  for (std::size_t i = 0; i < sections.size(); ++i) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
    for (const hull::SectionLoop& loop : sections[i].loops) {
      for (std::size_t v = 0; v < loop.size(); ++v) {
        const hull::SectionPoint& a = loop[v];
        const hull::SectionPoint& b = loop[(v + 1) % loop.size()];
        const double length = std::hypot(b.y - a.y, b.z - a.z);
        const int pieces = std::max(1, static_cast<int>(length / 0.02));
        // Inward normal in the section plane (counter-clockwise loop), to the frame.
        const Eigen::Vector3d normal = r * Eigen::Vector3d(0.0, -(b.z - a.z), b.y - a.y) / length;
        for (int p = 0; p < pieces; ++p) {
          const double t = (p + 0.5) / pieces;
          const Eigen::Vector3d body(sections[i].x, a.y + t * (b.y - a.y),
                                     a.z + t * (b.z - a.z) - kDraught);
          const Eigen::Vector3d point = r * body + Eigen::Vector3d(eta[0], eta[1], eta[2]);
          const std::complex<double> phase =
              w.complex_amplitude * std::polar(1.0, kc * point.x() + ks * point.y());
          const double zeta = phase.real();
          if (point.z() >= zeta) continue;
          const double incident =
              rho_g * (phase * std::exp(w.wave_number * std::min(point.z(), 0.0))).real();
          const double pressure = -rho_g * point.z() + incident;
          const Eigen::Vector3d df = pressure * normal * (length / pieces);
          f += df;
          m += (point - Eigen::Vector3d(eta[0], eta[1], eta[2])).cross(df);
        }
      }
    }
    load.head<3>() += hull.weights()[i] * f;
    load.tail<3>() += hull.weights()[i] * m;
  }
  return load;
}

TEST(HullPressureModel, SteepWaveLoadsAgreeWithTheExactPressureIntegral) {
  // A wave as steep, for this hull, as the C11 basin's steepest (H/lambda = 8/262 and
  // H/T = 8/12.34: lambda = L, H = 3.05 m here), on the Wigley hull heeled and heaved:
  // the split of the pressure into the exact local-hydrostatic clip and the tabulated Smith
  // correction against the exact pressure on the exact wetted contour. The split's error is
  // the correction applied on the band between the calm surface and a trough, of order
  // rho g k zeta^3 times the flare: it grows as the cube of the amplitude (at H = 6 m on this
  // hull it reaches 1 % of the displacement).
  const hull::Hull hull = test::make_wigley(kLength, kBeam, kDraught, kDepth, 21, 25);
  const double lambda = kLength, k = 2.0 * kPi / lambda, omega = std::sqrt(k * kWater.gravity);
  for (double heading_deg : {180.0, 150.0}) {
    const auto waves = one_wave(1.525, omega, deg_to_rad(heading_deg));
    const HullPressureModel model(hull, kDraught, kWater, waves, exact());
    for (double roll_deg : {0.0, 12.0, 25.0}) {
      // No pitch here: pitched, the brute force's section normals tilt with the hull and give a
      // spurious longitudinal buoyancy (a strip model has no end faces), which the Gauss form
      // of the model does not.
      const Vector6d eta = pose(0.4, deg_to_rad(roll_deg));
      for (double phase : {0.0, 1.3, 2.6}) {
        const std::complex<double> rotor = std::polar(1.0, phase);
        const Vector6d fast = model.evaluate(eta, std::span(&rotor, 1));
        EncounteredComponent w = waves[0];
        w.complex_amplitude *= rotor;
        const Vector6d exact = brute_force_load(hull, eta, w);
        const double rho_g_v = kWater.density * kWater.gravity * 0.44 * kLength * kBeam * kDraught;
        // Scales: the displacement for forces; displacement times a tenth of the beam (roll)
        // and of the length (pitch) for moments, i.e. 0.1 m of GZ and 1 % of Lpp of trim lever.
        // Tolerance 0.3 % of those scales; the printed errors are the measured ones.
        EXPECT_NEAR(fast[2], exact[2], 0.003 * rho_g_v)
            << heading_deg << " " << roll_deg << " " << phase;
        EXPECT_NEAR(fast[1], exact[1], 0.003 * rho_g_v)
            << heading_deg << " " << roll_deg << " " << phase;
        EXPECT_NEAR(fast[3], exact[3], 0.003 * rho_g_v * 0.1 * kBeam)
            << heading_deg << " " << roll_deg;
        EXPECT_NEAR(fast[4], exact[4], 0.003 * rho_g_v * 0.1 * kLength)
            << heading_deg << " " << roll_deg;
        std::printf(
            "mu %.0f roll %4.1f phase %.1f: heave %.4f roll %.4f pitch %.4f (relative to scales)\n",
            heading_deg, roll_deg, phase, (fast[2] - exact[2]) / rho_g_v,
            (fast[3] - exact[3]) / (rho_g_v * 0.1 * kBeam),
            (fast[4] - exact[4]) / (rho_g_v * 0.1 * kLength));
      }
    }
  }
}

}  // namespace
}  // namespace sas::motion
