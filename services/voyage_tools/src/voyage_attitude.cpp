#include "sas/voyage_tools/voyage_attitude.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "attitude.h"
#include "sas/core/check.h"
#include "sas/core/constants.h"
#include "sas/io/numeric_csv.h"
#include "sas/voyage_tools/cdr_codec.h"

namespace sas::voyage_tools {

namespace {

// rt/nav/attitude's valid ranges (idl/attitude.idl).
constexpr double kMaxRollDeg = 90.0, kMaxPitchDeg = 45.0, kMaxHeaveM = 30.0;
// A motion sensor's rates: 10-50 Hz.
constexpr double kMinStepS = 0.02, kMaxStepS = 0.1;

}  // namespace

void read_attitude_record(VoyageAttitude& attitude, const std::string& origin) {
  const std::string file = attitude.record.string();
  const io::NumericTable table = io::read_numeric_csv(file);
  attitude.time_s = table.column({"time_s"});
  attitude.roll_deg = table.column({"roll_deg"});
  attitude.pitch_deg = table.column({"pitch_deg"});
  attitude.heave_m.clear();
  if (std::find(table.names.begin(), table.names.end(), "heave_m") != table.names.end())
    attitude.heave_m = table.column({"heave_m"});
  const std::vector<double>& t = attitude.time_s;
  SAS_THROW_UNLESS(t.size() >= 2, origin, ": attitude.record_csv ", file,
                   " has fewer than two rows");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0) {
      const double step = t[i] - t[i - 1];
      SAS_THROW_UNLESS(step >= kMinStepS - 1e-9 && step <= kMaxStepS + 1e-9, origin,
                       ": attitude.record_csv ", file, " row ", i + 1, ": time_s steps by ", step,
                       " s, outside a motion sensor's 0.02-0.1 s (10-50 Hz)");
    }
    SAS_THROW_UNLESS(std::abs(attitude.roll_deg[i]) <= kMaxRollDeg, origin,
                     ": attitude.record_csv ", file, " row ", i + 1, ": roll_deg ",
                     attitude.roll_deg[i], " is outside [-90, 90]");
    SAS_THROW_UNLESS(std::abs(attitude.pitch_deg[i]) <= kMaxPitchDeg, origin,
                     ": attitude.record_csv ", file, " row ", i + 1, ": pitch_deg ",
                     attitude.pitch_deg[i], " is outside [-45, 45]");
    SAS_THROW_UNLESS(attitude.heave_m.empty() || std::abs(attitude.heave_m[i]) <= kMaxHeaveM,
                     origin, ": attitude.record_csv ", file, " row ", i + 1, ": heave_m ",
                     attitude.heave_m.empty() ? 0.0 : attitude.heave_m[i], " is outside [-30, 30]");
  }
}

std::vector<TimedSample> render_attitude(const VoyageAttitude& attitude, std::uint64_t start_ns,
                                         double duration_s, const std::string& source) {
  std::mt19937_64 random(attitude.noise_seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<TimedSample> samples;
  samples.reserve(attitude.time_s.size());
  for (std::size_t i = 0; i < attitude.time_s.size(); ++i) {
    const double offset = attitude.start_s + attitude.time_s[i];
    if (offset < 0.0) continue;
    if (offset > duration_s + 1e-9) break;
    const std::uint64_t stamp = start_ns + static_cast<std::uint64_t>(std::llround(offset * 1e9));
    sas::dds::AttitudeV1 sample;
    sample.stamp_utc_ns(stamp);
    sample.receive_utc_ns(stamp);
    sample.source(source);
    // Both draws every row, so the pitch noise does not depend on whether roll has any.
    const double roll_noise = attitude.roll_noise_deg * unit(random);
    const double pitch_noise = attitude.pitch_noise_deg * unit(random);
    sample.roll_deg(std::clamp(attitude.roll_deg[i] + roll_noise, -kMaxRollDeg, kMaxRollDeg));
    sample.pitch_deg(std::clamp(attitude.pitch_deg[i] + pitch_noise, -kMaxPitchDeg, kMaxPitchDeg));
    sample.heave_m(attitude.heave_m.empty() ? kNaN : attitude.heave_m[i]);
    sample.roll_rate_deg_s(kNaN);
    sample.pitch_rate_deg_s(kNaN);
    sample.roll_sigma_deg(attitude.roll_noise_deg > 0.0 ? attitude.roll_noise_deg : kNaN);
    sample.valid(true);
    samples.push_back(timed_sample(sample, stamp));
  }
  return samples;
}

}  // namespace sas::voyage_tools
