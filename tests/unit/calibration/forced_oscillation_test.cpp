// Forced-oscillation analysis on synthetic heave records made with known coefficients:
// F = (M + A) x'' + B x' + C x exactly for a motion ramped in over three periods, plus a
// decaying start transient and Gaussian noise; a record whose force keeps growing; bad input.
#include "sas/calibration/forced_oscillation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <vector>

#include "sas/core/check.h"
#include "sas/core/units.h"

namespace sas::calibration {
namespace {

// A heave test at full scale: a barge-like body at 2.5 rad/s, where the inertia, damping and
// restoring terms are of one order (C - w^2 (M + A) = -1.84e7 N/m, w B = 7.5e6 N/m).
constexpr double kMass = 5.0e6, kAddedMass = 1.5e6, kDamping = 3.0e6, kRestoring = 2.01e7;
constexpr double kOmega = 2.5, kAmplitude = 0.5;

struct Record {
  std::vector<double> time, motion, force;
};

struct RecordSpec {
  double periods = 40.0;
  double sample_rate_hz = 20.0;
  double transient = 0.3;       // start transient, of the steady force amplitude
  double force_noise = 0.02;    // Gaussian, of the steady force amplitude
  double motion_noise = 0.001;  // of the motion amplitude
  double force_growth = 0.0;    // relative growth of the force over the record (unsettled)
  unsigned seed = 1;
};

Record make_record(const RecordSpec& spec) {
  const double period = 2.0 * kPi / kOmega, ramp = 3.0 * period;
  const double duration = spec.periods * period;
  const double steady_force =
      kAmplitude * std::abs(std::complex<double>(
                       kRestoring - kOmega * kOmega * (kMass + kAddedMass), kOmega * kDamping));
  std::mt19937_64 random(spec.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Record r;
  for (double t = 0.0; t <= duration; t += 1.0 / spec.sample_rate_hz) {
    // Half-cosine ramp r(t) and its derivatives, then x = X r sin(w t) exactly differentiated.
    const double s = kPi / ramp;
    const bool ramping = t < ramp;
    const double g = ramping ? 0.5 * (1.0 - std::cos(s * t)) : 1.0;
    const double g1 = ramping ? 0.5 * s * std::sin(s * t) : 0.0;
    const double g2 = ramping ? 0.5 * s * s * std::cos(s * t) : 0.0;
    const double sn = std::sin(kOmega * t), cs = std::cos(kOmega * t);
    const double x = kAmplitude * g * sn;
    const double v = kAmplitude * (g1 * sn + g * kOmega * cs);
    const double a = kAmplitude * (g2 * sn + 2.0 * g1 * kOmega * cs - g * kOmega * kOmega * sn);
    double f = (kMass + kAddedMass) * a + kDamping * v + kRestoring * x;
    f *= 1.0 + spec.force_growth * t / duration;
    f += spec.transient * steady_force * std::exp(-t / 10.0) * std::cos(1.7 * t);
    r.time.push_back(t);
    r.motion.push_back(x + spec.motion_noise * kAmplitude * gauss(random));
    r.force.push_back(f + spec.force_noise * steady_force * gauss(random));
  }
  return r;
}

ForcedOscillationAnalysis analyse(const Record& r) {
  return analyse_forced_oscillation(r.time, r.motion, r.force, {kMass, kRestoring});
}

TEST(ForcedOscillation, RecoversExactCoefficientsWithoutNoiseOrTransient) {
  RecordSpec spec;
  spec.transient = spec.force_noise = spec.motion_noise = 0.0;
  const ForcedOscillationAnalysis a = analyse(make_record(spec));
  ASSERT_TRUE(a.settled) << a.message;
  // Only the ramp's periods differ, and they are left out: what remains is exact to the
  // least-squares rounding.
  EXPECT_NEAR(a.omega, kOmega, 1e-9 * kOmega);
  EXPECT_NEAR(a.added_mass, kAddedMass, 1e-6 * kAddedMass);
  EXPECT_NEAR(a.damping, kDamping, 1e-6 * kDamping);
  EXPECT_NEAR(a.motion_amplitude, kAmplitude, 1e-9);
  EXPECT_GT(a.force_r_squared, 1.0 - 1e-12);
  // Not inside the ramp (to the crossing's interpolation, within a sample).
  EXPECT_GE(a.window_start, 3.0 * 2.0 * kPi / kOmega - 0.05);
}

TEST(ForcedOscillation, RecoversAddedMassAndDampingWithinOnePercentThroughNoiseAndTransient) {
  double worst_a = 0.0, worst_b = 0.0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    RecordSpec spec;
    spec.seed = seed;
    const ForcedOscillationAnalysis a = analyse(make_record(spec));
    ASSERT_TRUE(a.settled) << a.message;
    const double error_a = std::abs(a.added_mass / kAddedMass - 1.0);
    const double error_b = std::abs(a.damping / kDamping - 1.0);
    worst_a = std::max(worst_a, error_a);
    worst_b = std::max(worst_b, error_b);
    std::printf(
        "seed %u: A %.5g (%.3f %%), B %.5g (%.3f %%), window %.1f-%.1f s (%zu of %zu "
        "periods), R^2 %.5f, drift %.4f\n",
        seed, a.added_mass, 100.0 * error_a, a.damping, 100.0 * error_b, a.window_start,
        a.window_end, a.window_periods, a.record_periods, a.force_r_squared,
        a.force_amplitude_drift);
    // The window starts after the ramp and the worst of the transient (30 % decaying in 10 s:
    // below 1 % of the force after 34 s).
    EXPECT_GT(a.window_start, 20.0);
    EXPECT_GE(a.window_periods, 15u);
    EXPECT_GT(a.force_r_squared, 0.99);
  }
  EXPECT_LT(worst_a, 0.01);
  EXPECT_LT(worst_b, 0.01);
}

TEST(ForcedOscillation, FlagsAForceThatDoesNotSettle) {
  RecordSpec spec;
  spec.force_growth = 0.4;  // 40 % more force at the end than at the start, steadily
  const ForcedOscillationAnalysis a = analyse(make_record(spec));
  EXPECT_FALSE(a.settled);
  EXPECT_LT(a.steady_periods, 5u);
  EXPECT_NE(a.message.find("does not settle"), std::string::npos) << a.message;
  // The same record without the growth settles: the flag is the growth's.
  spec.force_growth = 0.0;
  EXPECT_TRUE(analyse(make_record(spec)).settled);
}

TEST(ForcedOscillation, BadInputIsAClearError) {
  RecordSpec spec;
  spec.periods = 0.8;
  const Record short_record = make_record(spec);
  try {
    analyse(short_record);
    FAIL() << "a record of 0.8 periods was analysed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too short for one period"), std::string::npos)
        << e.what();
  }
  Record r = make_record(RecordSpec{});
  r.time[10] = r.time[9];
  try {
    analyse(r);
    FAIL() << "a repeated time was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("time is not increasing at row 10"), std::string::npos)
        << e.what();
  }
  const Record good = make_record(RecordSpec{});
  EXPECT_THROW(analyse_forced_oscillation(good.time, good.motion, good.force, {-1.0, kRestoring}),
               InputError);
  std::vector<double> flat(good.time.size(), 0.1);
  EXPECT_THROW(analyse_forced_oscillation(good.time, flat, good.force, {kMass, kRestoring}),
               InputError);
}

}  // namespace
}  // namespace sas::calibration
