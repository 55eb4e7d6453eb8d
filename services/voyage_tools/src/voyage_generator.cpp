#include "sas/voyage_tools/voyage_generator.h"

#include <algorithm>
#include <cmath>

#include "alert_command.h"
#include "loading_condition.h"
#include "sas/core/check.h"
#include "sas/core/constants.h"
#include "sas/core/units.h"
#include "sas/io/text_proto.h"
#include "sas/voyage_tools/cdr_codec.h"
#include "sas/voyage_tools/utc_time.h"
#include "voyage_script.pb.h"

namespace sas::voyage_tools {

namespace {

double required(const std::string& origin, const std::string& field, bool present, double value,
                double low, double high, const char* unit) {
  SAS_THROW_UNLESS(present, origin, ": ", field, " is missing");
  SAS_THROW_UNLESS(std::isfinite(value) && value >= low && value <= high, origin, ": ", field,
                   " must be in [", low, ", ", high, "] ", unit, ", got ", value);
  return value;
}

// 0 at x <= 0, 1 at x >= 1, a raised cosine in between (smooth build and fade).
double raised_cosine(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  return 0.5 - 0.5 * std::cos(kPi * x);
}

int command_type(const std::string& origin, const std::string& field, const std::string& text) {
  if (text == "acknowledge") return sas::dds::ALERT_COMMAND_ACKNOWLEDGE;
  if (text == "silence") return sas::dds::ALERT_COMMAND_SILENCE;
  if (text == "transfer_responsibility") return sas::dds::ALERT_COMMAND_TRANSFER_RESPONSIBILITY;
  if (text == "request_repeat") return sas::dds::ALERT_COMMAND_REQUEST_REPEAT;
  throw InputError(detail::concat(origin, ": ", field, " must be acknowledge, silence, ",
                                  "transfer_responsibility or request_repeat, got \"", text, "\""));
}

}  // namespace

double VoyageScript::duration_s() const {
  double total = 0.0;
  for (const VoyageLeg& leg : legs) total += leg.duration_s;
  return total;
}

VoyageScript parse_voyage_script(const std::string& text, const std::string& origin,
                                 const std::filesystem::path& folder) {
  sas::voyage::v1::VoyageScript message;
  io::parse_text_proto(text, origin, message);
  SAS_THROW_UNLESS(message.has_schema_version() && message.schema_version() == 1, origin,
                   ": schema_version must be 1, got ",
                   message.has_schema_version() ? std::to_string(message.schema_version())
                                                : std::string("none"));
  VoyageScript script;
  script.name = message.name();
  SAS_THROW_UNLESS(!script.name.empty(), origin, ": name is missing");
  SAS_THROW_UNLESS(!message.start_utc().empty(), origin, ": start_utc is missing");
  script.start_ns = parse_utc_ns(message.start_utc(), origin + ": start_utc");
  script.nav_period_s = required(origin, "nav_period_s", message.has_nav_period_s(),
                                 message.nav_period_s(), 0.02, 60.0, "s");
  script.spectrum_period_s = required(origin, "spectrum_period_s", message.has_spectrum_period_s(),
                                      message.spectrum_period_s(), 10.0, 3600.0, "s");

  SAS_THROW_UNLESS(message.has_loading(), origin, ": loading is missing");
  const auto& loading = message.loading();
  script.loading_name = loading.name();
  SAS_THROW_UNLESS(!script.loading_name.empty(), origin, ": loading.name is missing");
  script.displacement_kg =
      1000.0 * required(origin, "loading.displacement_t", loading.has_displacement_t(),
                        loading.displacement_t(), 1.0, 1e7, "t");
  script.gm_m =
      required(origin, "loading.gm_m", loading.has_gm_m(), loading.gm_m(), 1e-3, 20.0, "m");
  script.draught_fore_m = required(origin, "loading.draught_fore_m", loading.has_draught_fore_m(),
                                   loading.draught_fore_m(), 0.1, 40.0, "m");
  script.draught_aft_m = required(origin, "loading.draught_aft_m", loading.has_draught_aft_m(),
                                  loading.draught_aft_m(), 0.1, 40.0, "m");
  script.measured_roll_period_s = loading.has_measured_roll_period_s()
                                      ? required(origin, "loading.measured_roll_period_s", true,
                                                 loading.measured_roll_period_s(), 3.0, 60.0, "s")
                                      : kNaN;

  SAS_THROW_UNLESS(message.legs_size() > 0, origin, ": legs: at least one leg is needed");
  for (int i = 0; i < message.legs_size(); ++i) {
    const auto& in = message.legs(i);
    const std::string field = "legs[" + std::to_string(i) + "].";
    VoyageLeg leg;
    leg.duration_s = required(origin, field + "duration_s", in.has_duration_s(), in.duration_s(),
                              1e-3, 30.0 * 86400.0, "s");
    leg.heading_deg = required(origin, field + "heading_deg", in.has_heading_deg(),
                               in.heading_deg(), 0.0, 360.0, "deg");
    leg.speed_kn =
        required(origin, field + "speed_kn", in.has_speed_kn(), in.speed_kn(), 0.0, 40.0, "kn");
    leg.turn_s = in.has_turn_s() ? required(origin, field + "turn_s", true, in.turn_s(), 0.0,
                                            leg.duration_s, "s")
                                 : 0.0;
    script.legs.push_back(leg);
  }

  SAS_THROW_UNLESS(message.has_storm(), origin, ": storm is missing");
  const auto& storm = message.storm();
  VoyageStorm& s = script.storm;
  s.wave_direction_from_deg =
      required(origin, "storm.wave_direction_from_deg", storm.has_wave_direction_from_deg(),
               storm.wave_direction_from_deg(), 0.0, 360.0, "deg");
  s.hs_initial_m = required(origin, "storm.hs_initial_m", storm.has_hs_initial_m(),
                            storm.hs_initial_m(), 1e-3, 30.0, "m");
  s.hs_peak_m = required(origin, "storm.hs_peak_m", storm.has_hs_peak_m(), storm.hs_peak_m(), 1e-3,
                         30.0, "m");
  s.tp_initial_s = required(origin, "storm.tp_initial_s", storm.has_tp_initial_s(),
                            storm.tp_initial_s(), 2.0, 30.0, "s");
  s.tp_peak_s =
      required(origin, "storm.tp_peak_s", storm.has_tp_peak_s(), storm.tp_peak_s(), 2.0, 30.0, "s");
  const double duration = script.duration_s();
  s.build_start_s = required(origin, "storm.build_start_s", storm.has_build_start_s(),
                             storm.build_start_s(), 0.0, duration, "s");
  s.peak_start_s = required(origin, "storm.peak_start_s", storm.has_peak_start_s(),
                            storm.peak_start_s(), s.build_start_s, duration, "s");
  s.peak_end_s = required(origin, "storm.peak_end_s", storm.has_peak_end_s(), storm.peak_end_s(),
                          s.peak_start_s, duration, "s");
  s.fade_end_s = required(origin, "storm.fade_end_s", storm.has_fade_end_s(), storm.fade_end_s(),
                          s.peak_end_s, duration, "s");
  s.jonswap_gamma = required(origin, "storm.jonswap_gamma", storm.has_jonswap_gamma(),
                             storm.jonswap_gamma(), 1.0, 10.0, "");
  s.spreading_exponent =
      required(origin, "storm.spreading_exponent", storm.has_spreading_exponent(),
               storm.spreading_exponent(), 0.0, 100.0, "");

  for (int i = 0; i < message.commands_size(); ++i) {
    const auto& in = message.commands(i);
    const std::string field = "commands[" + std::to_string(i) + "].";
    VoyageCommand command;
    command.at_s = required(origin, field + "at_s", in.has_at_s(), in.at_s(), 0.0, duration, "s");
    command.command = command_type(origin, field + "command", in.command());
    command.alert_id = static_cast<std::uint32_t>(
        required(origin, field + "alert_id", in.has_alert_id(), in.alert_id(), 1.0, 9999999.0, ""));
    command.instance = static_cast<std::uint32_t>(
        required(origin, field + "instance", in.has_instance(), in.instance(), 0.0, 999999.0, ""));
    command.source = in.source();
    SAS_THROW_UNLESS(!command.source.empty(), origin, ": ", field, "source is missing");
    script.commands.push_back(command);
  }

  if (message.has_attitude()) {
    const auto& in = message.attitude();
    SAS_THROW_UNLESS(!in.record_csv().empty(), origin, ": attitude.record_csv is missing");
    SAS_THROW_UNLESS(!in.sensor().empty(), origin, ": attitude.sensor is missing");
    VoyageAttitude attitude;
    attitude.record = folder / in.record_csv();
    attitude.start_s =
        required(origin, "attitude.start_s", in.has_start_s(), in.start_s(), 0.0, duration, "s");
    attitude.roll_noise_deg = required(origin, "attitude.roll_noise_deg", in.has_roll_noise_deg(),
                                       in.roll_noise_deg(), 0.0, 1.0, "deg");
    attitude.pitch_noise_deg =
        required(origin, "attitude.pitch_noise_deg", in.has_pitch_noise_deg(), in.pitch_noise_deg(),
                 0.0, 1.0, "deg");
    attitude.noise_seed =
        static_cast<std::uint32_t>(required(origin, "attitude.noise_seed", in.has_noise_seed(),
                                            in.noise_seed(), 0.0, 4294967295.0, ""));
    read_attitude_record(attitude, origin);
    script.attitude = std::move(attitude);
    script.attitude_sensor = in.sensor();
  }
  return script;
}

VoyageScript load_voyage_script(const std::filesystem::path& path) {
  return parse_voyage_script(io::read_text_file(path.string(), "voyage script"), path.string(),
                             path.parent_path());
}

NavPoint nav_at(const VoyageScript& script, double offset_s) {
  double leg_start = 0.0;
  for (std::size_t i = 0; i < script.legs.size(); ++i) {
    const VoyageLeg& leg = script.legs[i];
    const bool last = i + 1 == script.legs.size();
    if (offset_s < leg_start + leg.duration_s || last) {
      NavPoint point{leg.heading_deg, leg.speed_kn};
      const double into = offset_s - leg_start;
      if (i > 0 && leg.turn_s > 0.0 && into < leg.turn_s) {
        // Turn the short way round from the previous leg's heading, speed linearly.
        const VoyageLeg& previous = script.legs[i - 1];
        const double fraction = std::max(0.0, into / leg.turn_s);
        const double change =
            std::remainder(leg.heading_deg - previous.heading_deg, 360.0) * fraction;
        point.heading_deg = std::fmod(previous.heading_deg + change + 360.0, 360.0);
        point.speed_kn = previous.speed_kn + (leg.speed_kn - previous.speed_kn) * fraction;
      }
      return point;
    }
    leg_start += leg.duration_s;
  }
  return {};
}

SeaState sea_at(const VoyageScript& script, double offset_s) {
  const VoyageStorm& s = script.storm;
  double level = 0.0;  // 0 = initial sea, 1 = peak
  if (offset_s >= s.peak_start_s && offset_s <= s.peak_end_s) {
    level = 1.0;
  } else if (offset_s < s.peak_start_s) {
    const double span = s.peak_start_s - s.build_start_s;
    level = span > 0.0 ? raised_cosine((offset_s - s.build_start_s) / span)
                       : (offset_s >= s.build_start_s ? 1.0 : 0.0);
  } else {
    const double span = s.fade_end_s - s.peak_end_s;
    level = span > 0.0 ? 1.0 - raised_cosine((offset_s - s.peak_end_s) / span) : 0.0;
  }
  SeaState sea;
  sea.hs_m = s.hs_initial_m + (s.hs_peak_m - s.hs_initial_m) * level;
  sea.tp_s = s.tp_initial_s + (s.tp_peak_s - s.tp_initial_s) * level;
  sea.direction_from_deg = s.wave_direction_from_deg;
  sea.jonswap_gamma = s.jonswap_gamma;
  sea.spreading_exponent = s.spreading_exponent;
  return sea;
}

std::vector<TimedSample> render_voyage(const VoyageScript& script) {
  const std::string source = "voyage:" + script.name;
  const double duration = script.duration_s();
  const auto at = [&](double offset_s) {
    return script.start_ns + static_cast<std::uint64_t>(std::llround(offset_s * 1e9));
  };
  std::vector<TimedSample> samples;
  // Loading first: at equal times the order below is kept (stable sort).
  sas::dds::LoadingConditionV1 loading;
  loading.stamp_utc_ns(script.start_ns);
  loading.name(script.loading_name);
  loading.source(source);
  loading.displacement_kg(script.displacement_kg);
  loading.gm_m(script.gm_m);
  loading.kg_m(kNaN);
  loading.draught_fore_m(script.draught_fore_m);
  loading.draught_aft_m(script.draught_aft_m);
  loading.measured_roll_period_s(script.measured_roll_period_s);
  samples.push_back(timed_sample(loading, script.start_ns));
  const auto spectra = static_cast<std::size_t>(std::floor(duration / script.spectrum_period_s));
  for (std::size_t k = 0; k <= spectra; ++k) {
    const double offset = static_cast<double>(k) * script.spectrum_period_s;
    samples.push_back(
        timed_sample(make_spectrum(at(offset), sea_at(script, offset), sas::dds::WAVE_SOURCE_RADAR,
                                   source, script.spectrum_period_s),
                     at(offset)));
  }
  const auto navs = static_cast<std::size_t>(std::floor(duration / script.nav_period_s + 1e-9));
  for (std::size_t k = 0; k <= navs; ++k) {
    const double offset = static_cast<double>(k) * script.nav_period_s;
    const NavPoint point = nav_at(script, offset);
    samples.push_back(
        timed_sample(make_nav(at(offset), point.heading_deg, point.speed_kn, source), at(offset)));
  }
  for (const VoyageCommand& scripted : script.commands) {
    sas::dds::AlertCommandV1 command;
    command.stamp_utc_ns(at(scripted.at_s));
    command.command(static_cast<sas::dds::AlertCommandTypeV1>(scripted.command));
    command.id(scripted.alert_id);
    command.instance(scripted.instance);
    command.source(scripted.source);
    samples.push_back(timed_sample(command, at(scripted.at_s)));
  }
  if (script.attitude) {
    for (TimedSample& sample : render_attitude(*script.attitude, script.start_ns, duration,
                                               source + ":" + script.attitude_sensor))
      samples.push_back(std::move(sample));
  }
  std::stable_sort(samples.begin(), samples.end(), [](const TimedSample& a, const TimedSample& b) {
    return a.log_time_ns < b.log_time_ns;
  });
  return samples;
}

}  // namespace sas::voyage_tools
