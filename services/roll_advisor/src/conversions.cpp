#include "sas/roll_advisor/conversions.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "dds_units.h"
#include "sas/core/check.h"
#include "sas/core/constants.h"
#include "sas/core/units.h"
#include "sas/dds_common/topics.h"

namespace sas::roll_advisor {

namespace sd = sas::dds;
using namespace dds_units;  // NOLINT(google-build-using-namespace): the edge's units

namespace {

constexpr double kMaxSpeedKn = 40.0;
// wave_spectrum.idl's sequence bounds.
constexpr std::size_t kMaxPartitions = 4;
constexpr std::size_t kMaxBinnedFrequencies = 128;
constexpr std::size_t kMaxBinnedDirections = 72;
constexpr std::size_t kMaxBinnedDensities = 9216;
constexpr double kStandardGravity = 9.80665;      // [m/s^2]
constexpr double kBreakingSteepness = 1.0 / 7.0;  // H / L of a breaking wave

bool in_range(double value, double low, double high) {
  return std::isfinite(value) && value >= low && value <= high;
}

// Collects the first failure of a sample, prefixed with its topic.
class Checker {
 public:
  explicit Checker(const char* topic) : topic_(topic) {}
  template <typename... Parts>
  void fail(const Parts&... parts) {
    if (reason_.empty()) reason_ = sas::detail::concat(topic_, ": ", parts...);
  }
  template <typename Name>
  void range(const Name& field, double value, double low, double high, const char* unit) {
    if (!in_range(value, low, high)) {
      fail(field, " must be in [", low, ", ", high, "] ", unit, ", got ", value);
    }
  }
  // NaN allowed (not given); otherwise in range.
  template <typename Name>
  void optional_range(const Name& field, double value, double low, double high, const char* unit) {
    if (!std::isnan(value)) range(field, value, low, high, unit);
  }
  void stamp(const char* field, unsigned long long value) {
    if (value == 0 || value > static_cast<unsigned long long>(std::numeric_limits<TimeNs>::max())) {
      fail(field, " must be > 0 ns and fit in 63 bits, got ", value);
    }
  }
  bool ok() const { return reason_.empty(); }
  const std::string& reason() const { return reason_; }

 private:
  const char* topic_;
  std::string reason_;
};

// A sequence longer than the IDL declares: refused (naming the field and both sizes).
bool exceeds_bound(Checker& check, const char* field, std::size_t size, std::size_t bound) {
  if (size <= bound) return false;
  check.fail(field, " holds ", size, " elements, more than the IDL's bound of ", bound);
  return true;
}

template <typename T>
Converted<T> result(const Checker& checker, T&& value) {
  Converted<T> converted;
  if (checker.ok()) {
    converted.value = std::forward<T>(value);
  } else {
    converted.rejection = checker.reason();
  }
  return converted;
}

std::string field(const char* name, std::size_t index, const char* member) {
  return sas::detail::concat(name, "[", index, "].", member);
}

}  // namespace

// --- inputs ---------------------------------------------------------------------------------

Converted<NavState> from_dds(const sd::NavStateV1& sample) {
  Checker check(dds_common::kNavStateTopic);
  NavState nav;
  check.stamp("stamp_utc_ns", sample.stamp_utc_ns());
  nav.stamp_ns = stamp_in(sample.stamp_utc_ns());
  nav.receive_ns = stamp_in(sample.receive_utc_ns());
  nav.source = sample.source();
  if (!sample.heading_valid())
    check.fail("heading_valid is false (heading_deg ", sample.heading_deg(), ")");
  check.range("heading_deg", sample.heading_deg(), 0.0, 360.0, "deg");
  nav.heading_rad = angle_in(sample.heading_deg());
  nav.speed_through_water_m_s = kNaN;
  if (sample.speed_through_water_valid()) {
    check.range("speed_through_water_kn", sample.speed_through_water_kn(), 0.0, kMaxSpeedKn, "kn");
    nav.speed_through_water_m_s = speed_in(sample.speed_through_water_kn());
  }
  nav.speed_over_ground_m_s = kNaN;
  nav.course_over_ground_rad = kNaN;
  if (sample.over_ground_valid()) {
    check.range("speed_over_ground_kn", sample.speed_over_ground_kn(), 0.0, kMaxSpeedKn, "kn");
    check.range("course_over_ground_deg", sample.course_over_ground_deg(), 0.0, 360.0, "deg");
    nav.speed_over_ground_m_s = speed_in(sample.speed_over_ground_kn());
    nav.course_over_ground_rad = angle_in(sample.course_over_ground_deg());
  }
  if (!sample.speed_through_water_valid() && !sample.over_ground_valid()) {
    check.fail("no valid speed: speed_through_water_valid and over_ground_valid are false");
  }
  check.optional_range("roll_deg", sample.roll_deg(), -90.0, 90.0, "deg");
  check.optional_range("pitch_deg", sample.pitch_deg(), -45.0, 45.0, "deg");
  nav.roll_rad = std::isnan(sample.roll_deg()) ? kNaN : sas::deg_to_rad(sample.roll_deg());
  nav.pitch_rad = std::isnan(sample.pitch_deg()) ? kNaN : sas::deg_to_rad(sample.pitch_deg());
  return result(check, std::move(nav));
}

Converted<WaveSpectrum> from_dds(const sd::WaveSpectrumV1& sample) {
  Checker check(dds_common::kWaveSpectrumTopic);
  WaveSpectrum spectrum;
  check.stamp("stamp_utc_ns", sample.stamp_utc_ns());
  spectrum.stamp_ns = stamp_in(sample.stamp_utc_ns());
  spectrum.receive_ns = stamp_in(sample.receive_utc_ns());
  spectrum.source_name = sample.source_name();
  const auto source = static_cast<std::uint32_t>(sample.source());
  if (source == sd::WAVE_SOURCE_UNKNOWN || source > sd::WAVE_SOURCE_ESTIMATED) {
    check.fail("source must be radar, forecast or estimated, got ", source);
  } else {
    spectrum.source = static_cast<WaveSource>(source - 1);
  }
  const auto type = static_cast<std::uint32_t>(sample.spectrum_type());
  if (type > sd::SPECTRUM_TYPE_BINNED) check.fail("spectrum_type out of range, got ", type);
  spectrum.type = static_cast<SpectrumType>(type);
  spectrum.window_start_ns = stamp_in(sample.window_start_utc_ns());
  spectrum.window_end_ns = stamp_in(sample.window_end_utc_ns());
  if (sample.window_start_utc_ns() != 0 && sample.window_end_utc_ns() != 0 &&
      sample.window_end_utc_ns() < sample.window_start_utc_ns()) {
    check.fail("window_end_utc_ns ", sample.window_end_utc_ns(), " is before window_start_utc_ns ",
               sample.window_start_utc_ns());
  }

  // The IDL's bounds (wave_spectrum.idl), enforced on receipt: Fast DDS 2.9 deserialises a
  // longer sequence than declared, and an oversized sample must not reach the store.
  const auto& partitions = sample.partitions();
  const bool oversized =
      exceeds_bound(check, "partitions", partitions.size(), kMaxPartitions) ||
      (sample.binned_valid() &&
       (exceeds_bound(check, "binned.frequencies_rad_s", sample.binned().frequencies_rad_s().size(),
                      kMaxBinnedFrequencies) ||
        exceeds_bound(check, "binned.directions_from_deg",
                      sample.binned().directions_from_deg().size(), kMaxBinnedDirections) ||
        exceeds_bound(check, "binned.density_m2_s_rad2", sample.binned().density_m2_s_rad2().size(),
                      kMaxBinnedDensities)));
  if (oversized) return result(check, std::move(spectrum));

  // Parametric partitions.
  double energy_hs2 = 0.0;
  for (std::size_t i = 0; i < partitions.size(); ++i) {
    const sd::WavePartitionV1& in = partitions[i];
    WavePartition out;
    const auto kind = static_cast<std::uint32_t>(in.kind());
    if (kind > sd::WAVE_PARTITION_SWELL)
      check.fail(field("partitions", i, "kind"), " out of range, got ", kind);
    out.kind = static_cast<WavePartitionKind>(kind);
    check.range(field("partitions", i, "hs_m"), in.hs_m(), 0.0, 30.0, "m");
    check.range(field("partitions", i, "tp_s"), in.tp_s(), 2.0, 30.0, "s");
    check.range(field("partitions", i, "mean_direction_from_deg"), in.mean_direction_from_deg(),
                0.0, 360.0, "deg");
    check.optional_range(field("partitions", i, "spreading_exponent"), in.spreading_exponent(), 0.0,
                         100.0, "");
    check.optional_range(field("partitions", i, "jonswap_gamma"), in.jonswap_gamma(), 1.0, 10.0,
                         "");
    // A sea cannot be steeper than its waves can stand: individual waves break at H / L of
    // about 1/7 (Michell), so no significant height reaches that of the peak wave length
    // L_p = g Tp^2 / (2 pi); measured seas stay below 1/15 (DNV-RP-C205 3.5.5.4).
    const double peak_length = kStandardGravity * in.tp_s() * in.tp_s() / (2.0 * sas::kPi);
    if (std::isfinite(in.hs_m()) && std::isfinite(in.tp_s()) && in.tp_s() > 0.0 &&
        in.hs_m() / peak_length > kBreakingSteepness) {
      check.fail(field("partitions", i, "hs_m"), " ", in.hs_m(), " m at tp_s ", in.tp_s(),
                 " s is steeper than breaking waves: Hs / L_p = ", in.hs_m() / peak_length,
                 " > 1/7 (L_p = ", peak_length, " m)");
    }
    out.hs_m = in.hs_m();
    out.tp_s = in.tp_s();
    out.mean_direction_from_rad = angle_in(in.mean_direction_from_deg());
    out.spreading_exponent = std::isnan(in.spreading_exponent()) ? 0.0 : in.spreading_exponent();
    const double default_gamma = spectrum.type == SpectrumType::kJonswap ? 3.3 : 1.0;
    out.jonswap_gamma = std::isnan(in.jonswap_gamma()) ? default_gamma : in.jonswap_gamma();
    if (std::isfinite(out.hs_m)) energy_hs2 += out.hs_m * out.hs_m;
    spectrum.partitions.push_back(out);
  }

  // Optional binned spectrum.
  bool binned_energy = false;
  if (sample.binned_valid()) {
    const sd::BinnedDirectionalSpectrumV1& in = sample.binned();
    BinnedSpectrum out;
    const std::size_t nf = in.frequencies_rad_s().size();
    const std::size_t nd = in.directions_from_deg().size();
    if (nf == 0 || nd == 0)
      check.fail("binned: frequencies_rad_s and directions_from_deg must not be empty, got ", nf,
                 " x ", nd);
    if (in.density_m2_s_rad2().size() != nf * nd) {
      check.fail("binned.density_m2_s_rad2 must hold ", nf, " x ", nd, " = ", nf * nd,
                 " values, got ", in.density_m2_s_rad2().size());
    }
    for (std::size_t i = 0; i < nf; ++i) {
      const double omega = in.frequencies_rad_s()[i];
      check.range(field("binned.frequencies_rad_s", i, "value"), omega, 1e-3, 20.0, "rad/s");
      if (i > 0 && !(omega > in.frequencies_rad_s()[i - 1])) {
        check.fail("binned.frequencies_rad_s must ascend, got ", omega, " after ",
                   in.frequencies_rad_s()[i - 1]);
      }
      out.frequencies_rad_s.push_back(omega);
    }
    for (std::size_t j = 0; j < nd; ++j) {
      const double direction = in.directions_from_deg()[j];
      check.range(field("binned.directions_from_deg", j, "value"), direction, 0.0, 360.0, "deg");
      if (j > 0 && !(direction > in.directions_from_deg()[j - 1])) {
        check.fail("binned.directions_from_deg must ascend, got ", direction, " after ",
                   in.directions_from_deg()[j - 1]);
      }
      out.directions_from_rad.push_back(angle_in(direction));
    }
    for (std::size_t k = 0; k < in.density_m2_s_rad2().size(); ++k) {
      const double density = in.density_m2_s_rad2()[k];
      if (!(std::isfinite(density) && density >= 0.0)) {
        check.fail("binned.density_m2_s_rad2[", k, "] must be finite and >= 0 m^2 s/rad^2, got ",
                   density);
      }
      binned_energy = binned_energy || density > 0.0;
      out.density_m2_s_rad2.push_back(density);
    }
    spectrum.binned = std::move(out);
  } else if (spectrum.type == SpectrumType::kBinned) {
    check.fail("spectrum_type is binned but binned_valid is false");
  }

  // A sea state must carry energy somewhere.
  if (partitions.empty() && !sample.binned_valid()) {
    check.fail("no energy: no partitions and no binned spectrum");
  } else if (!(energy_hs2 > 0.0) && !binned_energy) {
    check.fail("no energy: every partitions[].hs_m is 0 and no binned density is > 0");
  } else if (!(energy_hs2 > 0.0)) {
    // The ensemble realises a parametric sea (its dominant partition): a spectrum of bins alone
    // would replace the last assessable sea state with one that every evaluation fails on.
    check.fail(
        "no parametric partition with energy (hs_m > 0): a spectrum of bins alone is "
        "not assessed, so the last assessable sea state is kept");
  }
  return result(check, std::move(spectrum));
}

Converted<LoadingCondition> from_dds(const sd::LoadingConditionV1& sample) {
  Checker check(dds_common::kLoadingTopic);
  LoadingCondition loading;
  check.stamp("stamp_utc_ns", sample.stamp_utc_ns());
  loading.stamp_ns = stamp_in(sample.stamp_utc_ns());
  if (sample.name().empty()) check.fail("name must not be empty");
  loading.name = sample.name();
  loading.source = sample.source();
  check.range("displacement_kg", sample.displacement_kg(), 1.0, 1e9, "kg");
  check.optional_range("gm_m", sample.gm_m(), 0.01, 20.0, "m");
  check.optional_range("kg_m", sample.kg_m(), 0.01, 100.0, "m");
  if (std::isnan(sample.gm_m()) && std::isnan(sample.kg_m())) {
    check.fail("gm_m and kg_m are both NaN: one of them is needed");
  }
  check.range("draught_fore_m", sample.draught_fore_m(), 0.01, 30.0, "m");
  check.range("draught_aft_m", sample.draught_aft_m(), 0.01, 30.0, "m");
  check.optional_range("measured_roll_period_s", sample.measured_roll_period_s(), 3.0, 60.0, "s");
  loading.displacement_kg = sample.displacement_kg();
  loading.gm_m = sample.gm_m();
  loading.kg_m = sample.kg_m();
  loading.draught_fore_m = sample.draught_fore_m();
  loading.draught_aft_m = sample.draught_aft_m();
  loading.measured_roll_period_s = sample.measured_roll_period_s();
  return result(check, std::move(loading));
}

Converted<AlertCommand> from_dds(const sd::AlertCommandV1& sample) {
  Checker check(dds_common::kAlertCommandTopic);
  AlertCommand command;
  check.stamp("stamp_utc_ns", sample.stamp_utc_ns());
  command.stamp_ns = stamp_in(sample.stamp_utc_ns());
  const auto type = static_cast<std::uint32_t>(sample.command());
  if (type > sd::ALERT_COMMAND_REQUEST_REPEAT) check.fail("command out of range, got ", type);
  command.type = static_cast<AlertCommandType>(type);
  if (sample.id() < 1 || sample.id() > 9'999'999)
    check.fail("id must be in [1, 9999999], got ", sample.id());
  if (sample.instance() > 999'999)
    check.fail("instance must be in [0, 999999], got ", sample.instance());
  command.id = sample.id();
  command.instance = sample.instance();
  command.source = sample.source();
  return result(check, std::move(command));
}

sd::NavStateV1 to_dds(const NavState& nav) {
  sd::NavStateV1 out;
  out.stamp_utc_ns(stamp_out(nav.stamp_ns));
  out.receive_utc_ns(stamp_out(nav.receive_ns));
  out.source(nav.source);
  out.heading_deg(angle_out(nav.heading_rad));
  out.heading_valid(std::isfinite(nav.heading_rad));
  out.speed_through_water_kn(speed_out(nav.speed_through_water_m_s));
  out.speed_through_water_valid(std::isfinite(nav.speed_through_water_m_s));
  out.speed_over_ground_kn(speed_out(nav.speed_over_ground_m_s));
  out.course_over_ground_deg(angle_out(nav.course_over_ground_rad));
  out.over_ground_valid(std::isfinite(nav.speed_over_ground_m_s) &&
                        std::isfinite(nav.course_over_ground_rad));
  out.roll_deg(std::isnan(nav.roll_rad) ? kNaN : sas::rad_to_deg(nav.roll_rad));
  out.pitch_deg(std::isnan(nav.pitch_rad) ? kNaN : sas::rad_to_deg(nav.pitch_rad));
  return out;
}

sd::WaveSpectrumV1 to_dds(const WaveSpectrum& spectrum) {
  sd::WaveSpectrumV1 out;
  out.stamp_utc_ns(stamp_out(spectrum.stamp_ns));
  out.receive_utc_ns(stamp_out(spectrum.receive_ns));
  out.source_name(spectrum.source_name);
  out.source(static_cast<sd::WaveSourceV1>(static_cast<std::uint32_t>(spectrum.source) + 1));
  out.spectrum_type(enum_cast<sd::SpectrumTypeV1>(spectrum.type));
  out.window_start_utc_ns(stamp_out(spectrum.window_start_ns));
  out.window_end_utc_ns(stamp_out(spectrum.window_end_ns));
  SAS_DEMAND(spectrum.partitions.size() <= 4);
  for (const WavePartition& in : spectrum.partitions) {
    sd::WavePartitionV1 partition;
    partition.kind(enum_cast<sd::WavePartitionKindV1>(in.kind));
    partition.hs_m(in.hs_m);
    partition.tp_s(in.tp_s);
    partition.mean_direction_from_deg(angle_out(in.mean_direction_from_rad));
    partition.spreading_exponent(in.spreading_exponent);
    partition.jonswap_gamma(in.jonswap_gamma);
    out.partitions().push_back(partition);
  }
  out.binned_valid(spectrum.binned.has_value());
  if (spectrum.binned) {
    const BinnedSpectrum& in = *spectrum.binned;
    SAS_DEMAND(in.frequencies_rad_s.size() <= 128 && in.directions_from_rad.size() <= 72);
    out.binned().frequencies_rad_s(in.frequencies_rad_s);
    for (double direction : in.directions_from_rad) {
      out.binned().directions_from_deg().push_back(angle_out(direction));
    }
    out.binned().density_m2_s_rad2(in.density_m2_s_rad2);
  }
  return out;
}

sd::LoadingConditionV1 to_dds(const LoadingCondition& loading) {
  sd::LoadingConditionV1 out;
  out.stamp_utc_ns(stamp_out(loading.stamp_ns));
  out.name(loading.name);
  out.source(loading.source);
  out.displacement_kg(loading.displacement_kg);
  out.gm_m(loading.gm_m);
  out.kg_m(loading.kg_m);
  out.draught_fore_m(loading.draught_fore_m);
  out.draught_aft_m(loading.draught_aft_m);
  out.measured_roll_period_s(loading.measured_roll_period_s);
  return out;
}

sd::AlertCommandV1 to_dds(const AlertCommand& command) {
  sd::AlertCommandV1 out;
  out.stamp_utc_ns(stamp_out(command.stamp_ns));
  out.command(enum_cast<sd::AlertCommandTypeV1>(command.type));
  out.id(command.id);
  out.instance(command.instance);
  out.source(command.source);
  return out;
}

// --- outputs --------------------------------------------------------------------------------

sd::RollRiskV1 to_dds(const RollRisk& risk) {
  sd::RollRiskV1 out;
  out.stamp_utc_ns(stamp_out(risk.stamp_ns));
  out.evaluation_id(risk.evaluation_id);
  sd::EvaluatedConditionV1& condition = out.condition();
  condition.heading_deg(angle_out(risk.condition.heading_rad));
  condition.speed_through_water_kn(speed_out(risk.condition.speed_m_s));
  condition.loading_name(risk.condition.loading_name);
  condition.gm_m(risk.condition.gm_m);
  condition.natural_roll_period_s(risk.condition.natural_roll_period_s);
  condition.hs_m(risk.condition.hs_m);
  condition.tp_s(risk.condition.tp_s);
  condition.wave_direction_from_deg(angle_out(risk.condition.wave_direction_from_rad));
  condition.relative_wave_heading_deg(angle_out(risk.condition.relative_wave_heading_rad));
  condition.encounter_period_s(risk.condition.encounter_period_s);
  out.horizon_s(risk.horizon_s);
  out.expected_max_roll_deg(deg_out(risk.expected_max_roll_rad));
  out.p95_max_roll_deg(deg_out(risk.p95_max_roll_rad));
  SAS_DEMAND(risk.exceedance.size() <= 16);
  for (const RollExceedance& in : risk.exceedance) {
    sd::RollExceedanceV1 exceedance;
    exceedance.threshold_deg(deg_out(in.threshold_rad));
    exceedance.probability(in.probability);
    out.exceedance().push_back(exceedance);
  }
  out.time_to_onset_s(risk.time_to_onset_s);
  out.screening(enum_cast<sd::ScreeningResultV1>(risk.screening));
  out.recommendation_valid(risk.recommendation.has_value());
  out.recommended_heading_deg(risk.recommendation ? angle_out(risk.recommendation->heading_rad)
                                                  : kNaN);
  out.recommended_speed_kn(risk.recommendation ? speed_out(risk.recommendation->speed_m_s) : kNaN);
  out.recommended_p95_max_roll_deg(
      risk.recommendation ? deg_out(risk.recommendation->p95_max_roll_rad) : kNaN);
  out.ensemble_size(risk.ensemble_size);
  out.alternatives_evaluated(risk.alternatives_evaluated);
  out.computation_time_s(risk.computation_time_s);
  out.nav_stamp_utc_ns(stamp_out(risk.nav_stamp_ns));
  out.spectrum_stamp_utc_ns(stamp_out(risk.spectrum_stamp_ns));
  out.loading_stamp_utc_ns(stamp_out(risk.loading_stamp_ns));
  return out;
}

RollRisk risk_from_dds(const sd::RollRiskV1& in) {
  RollRisk risk;
  risk.stamp_ns = stamp_in(in.stamp_utc_ns());
  risk.evaluation_id = in.evaluation_id();
  const sd::EvaluatedConditionV1& condition = in.condition();
  risk.condition.heading_rad = sas::deg_to_rad(condition.heading_deg());
  risk.condition.speed_m_s = speed_in(condition.speed_through_water_kn());
  risk.condition.loading_name = condition.loading_name();
  risk.condition.gm_m = condition.gm_m();
  risk.condition.natural_roll_period_s = condition.natural_roll_period_s();
  risk.condition.hs_m = condition.hs_m();
  risk.condition.tp_s = condition.tp_s();
  risk.condition.wave_direction_from_rad = sas::deg_to_rad(condition.wave_direction_from_deg());
  risk.condition.relative_wave_heading_rad = sas::deg_to_rad(condition.relative_wave_heading_deg());
  risk.condition.encounter_period_s = condition.encounter_period_s();
  risk.horizon_s = in.horizon_s();
  risk.expected_max_roll_rad = sas::deg_to_rad(in.expected_max_roll_deg());
  risk.p95_max_roll_rad = sas::deg_to_rad(in.p95_max_roll_deg());
  for (const sd::RollExceedanceV1& exceedance : in.exceedance()) {
    risk.exceedance.push_back(
        {sas::deg_to_rad(exceedance.threshold_deg()), exceedance.probability()});
  }
  risk.time_to_onset_s = in.time_to_onset_s();
  risk.screening = enum_cast<Screening>(in.screening());
  if (in.recommendation_valid()) {
    risk.recommendation = Recommendation{sas::deg_to_rad(in.recommended_heading_deg()),
                                         speed_in(in.recommended_speed_kn()),
                                         sas::deg_to_rad(in.recommended_p95_max_roll_deg())};
  }
  risk.ensemble_size = in.ensemble_size();
  risk.alternatives_evaluated = in.alternatives_evaluated();
  risk.computation_time_s = in.computation_time_s();
  risk.nav_stamp_ns = stamp_in(in.nav_stamp_utc_ns());
  risk.spectrum_stamp_ns = stamp_in(in.spectrum_stamp_utc_ns());
  risk.loading_stamp_ns = stamp_in(in.loading_stamp_utc_ns());
  return risk;
}

sd::ParametricRollDetectionV1 to_dds(const MotionDetection& d) {
  sd::ParametricRollDetectionV1 out;
  out.stamp_utc_ns(static_cast<std::uint64_t>(d.stamp_ns));
  switch (d.state) {
    case monitor::DetectionState::kInsufficientData:
      out.state(sd::DETECTION_STATE_INSUFFICIENT_DATA);
      break;
    case monitor::DetectionState::kNone:
      out.state(sd::DETECTION_STATE_NONE);
      break;
    case monitor::DetectionState::kDeveloping:
      out.state(sd::DETECTION_STATE_DEVELOPING);
      break;
    case monitor::DetectionState::kEstablished:
      out.state(sd::DETECTION_STATE_ESTABLISHED);
      break;
  }
  out.confidence(d.confidence);
  out.roll_period_s(d.roll_period_s);
  out.pitch_period_s(d.pitch_period_s);
  out.period_ratio(d.period_ratio);
  out.roll_amplitude_deg(rad_to_deg(d.roll_amplitude_rad));
  out.growth_rate_per_s(d.growth_rate_per_s);
  out.phase_locking(d.phase_locking);
  out.attitude_source(d.attitude_source);
  out.samples_refused(d.samples_refused);
  return out;
}

sd::PolarLookupV1 to_dds(const PolarLookup& polar) {
  SAS_DEMAND(polar.speeds_m_s.size() <= 32 && polar.headings_rad.size() <= 180);
  SAS_DEMAND(polar.cells.size() == polar.speeds_m_s.size() * polar.headings_rad.size());
  sd::PolarLookupV1 out;
  out.stamp_utc_ns(stamp_out(polar.stamp_ns));
  out.loading_name(polar.loading_name);
  out.gm_m(polar.gm_m);
  out.natural_roll_period_s(polar.natural_roll_period_s);
  out.hs_m(polar.hs_m);
  out.tp_s(polar.tp_s);
  out.spectrum_type(enum_cast<sd::PolarSpectrumKeyV1>(polar.spectrum_type));
  out.wave_direction_from_deg(angle_out(polar.wave_direction_from_rad));
  out.roll_threshold_deg(deg_out(polar.roll_threshold_rad));
  out.disagreement_tolerance_deg(deg_out(polar.disagreement_tolerance_rad));
  for (double speed : polar.speeds_m_s) out.speeds_kn().push_back(speed_out(speed));
  for (double heading : polar.headings_rad) out.headings_deg().push_back(angle_out(heading));
  out.cells().reserve(polar.cells.size());
  for (const PolarCell& in : polar.cells) {
    sd::PolarCellV1 cell;
    cell.max_roll_deg(deg_out(in.max_roll_rad));
    cell.exceedance_probability(in.exceedance_probability);
    cell.not_recommended(in.not_recommended);
    cell.provenance(enum_cast<sd::PolarProvenanceV1>(in.provenance));
    cell.live_disagrees(in.live_disagrees);
    out.cells().push_back(cell);
  }
  out.database_name(polar.database_name);
  out.source_risk_evaluation_id(polar.source_risk_evaluation_id);
  return out;
}

PolarLookup polar_from_dds(const sd::PolarLookupV1& in) {
  PolarLookup polar;
  polar.stamp_ns = stamp_in(in.stamp_utc_ns());
  polar.loading_name = in.loading_name();
  polar.gm_m = in.gm_m();
  polar.natural_roll_period_s = in.natural_roll_period_s();
  polar.hs_m = in.hs_m();
  polar.tp_s = in.tp_s();
  polar.spectrum_type = enum_cast<SpectrumType>(in.spectrum_type());
  polar.wave_direction_from_rad = sas::deg_to_rad(in.wave_direction_from_deg());
  polar.roll_threshold_rad = sas::deg_to_rad(in.roll_threshold_deg());
  polar.disagreement_tolerance_rad = sas::deg_to_rad(in.disagreement_tolerance_deg());
  for (double speed : in.speeds_kn()) polar.speeds_m_s.push_back(speed_in(speed));
  for (double heading : in.headings_deg()) polar.headings_rad.push_back(sas::deg_to_rad(heading));
  for (const sd::PolarCellV1& cell : in.cells()) {
    polar.cells.push_back({sas::deg_to_rad(cell.max_roll_deg()), cell.exceedance_probability(),
                           cell.not_recommended(), enum_cast<PolarProvenance>(cell.provenance()),
                           cell.live_disagrees()});
  }
  polar.database_name = in.database_name();
  polar.source_risk_evaluation_id = in.source_risk_evaluation_id();
  return polar;
}

sd::AlertV1 to_dds(const Alert& alert) {
  sd::AlertV1 out;
  out.id(alert.id);
  out.instance(alert.instance);
  out.stamp_utc_ns(stamp_out(alert.stamp_ns));
  out.priority(enum_cast<sd::AlertPriorityV1>(alert.priority));
  out.category(enum_cast<sd::AlertCategoryV1>(alert.category));
  out.state(enum_cast<sd::AlertStateV1>(alert.state));
  out.origin(enum_cast<sd::AlertOriginV1>(alert.origin));
  out.revision(alert.revision);
  out.escalation_count(alert.escalation_count);
  out.last_change_utc_ns(stamp_out(alert.last_change_ns));
  out.source(alert.source);
  out.text(alert.text);
  return out;
}

Alert alert_from_dds(const sd::AlertV1& in) {
  Alert alert;
  alert.id = in.id();
  alert.instance = in.instance();
  alert.stamp_ns = stamp_in(in.stamp_utc_ns());
  alert.priority = enum_cast<AlertPriority>(in.priority());
  alert.category = enum_cast<AlertCategory>(in.category());
  alert.state = enum_cast<AlertState>(in.state());
  alert.origin = enum_cast<AlertOrigin>(in.origin());
  alert.revision = in.revision();
  alert.escalation_count = in.escalation_count();
  alert.last_change_ns = stamp_in(in.last_change_utc_ns());
  alert.source = in.source();
  alert.text = in.text();
  return alert;
}

sd::ServiceHealthV1 to_dds(const HealthReport& health) {
  SAS_DEMAND(health.inputs.size() <= 16);
  sd::ServiceHealthV1 out;
  out.service(health.service);
  out.stamp_utc_ns(stamp_out(health.stamp_ns));
  out.state(enum_cast<sd::ServiceStateV1>(health.state));
  out.state_reason(health.state_reason);
  for (const InputHealth& in : health.inputs) {
    sd::InputHealthV1 input;
    input.topic(in.topic);
    input.state(enum_cast<sd::InputStateV1>(in.state));
    input.last_valid_stamp_utc_ns(stamp_out(in.last_valid_stamp_ns));
    input.age_s(in.age_s);
    input.accepted(in.accepted);
    input.rejected(in.rejected);
    input.last_rejection(in.last_rejection);
    input.last_rejection_utc_ns(stamp_out(in.last_rejection_ns));
    input.deadline_misses(in.deadline_misses);
    out.inputs().push_back(input);
  }
  out.queue_depth(health.queue_depth);
  out.evaluations_started(health.evaluations_started);
  out.evaluations_completed(health.evaluations_completed);
  out.evaluations_cancelled(health.evaluations_cancelled);
  out.evaluations_failed(health.evaluations_failed);
  out.deadline_misses(health.deadline_misses);
  out.last_computation_time_s(health.last_computation_time_s);
  out.worker_load(health.worker_load);
  out.resident_memory_bytes(health.resident_memory_bytes);
  return out;
}

HealthReport health_from_dds(const sd::ServiceHealthV1& in) {
  HealthReport health;
  health.service = in.service();
  health.stamp_ns = stamp_in(in.stamp_utc_ns());
  health.state = enum_cast<ServiceState>(in.state());
  health.state_reason = in.state_reason();
  for (const sd::InputHealthV1& input : in.inputs()) {
    InputHealth out;
    out.topic = input.topic();
    out.state = enum_cast<InputState>(input.state());
    out.last_valid_stamp_ns = stamp_in(input.last_valid_stamp_utc_ns());
    out.age_s = input.age_s();
    out.accepted = input.accepted();
    out.rejected = input.rejected();
    out.last_rejection = input.last_rejection();
    out.last_rejection_ns = stamp_in(input.last_rejection_utc_ns());
    out.deadline_misses = input.deadline_misses();
    health.inputs.push_back(out);
  }
  health.queue_depth = in.queue_depth();
  health.evaluations_started = in.evaluations_started();
  health.evaluations_completed = in.evaluations_completed();
  health.evaluations_cancelled = in.evaluations_cancelled();
  health.evaluations_failed = in.evaluations_failed();
  health.deadline_misses = in.deadline_misses();
  health.last_computation_time_s = in.last_computation_time_s();
  health.worker_load = in.worker_load();
  health.resident_memory_bytes = in.resident_memory_bytes();
  return health;
}

}  // namespace sas::roll_advisor
