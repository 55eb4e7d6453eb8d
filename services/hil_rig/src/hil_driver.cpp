#include "sas/hil_rig/hil_driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "sas/bridge_display/bridge_link.h"
#include "sas/core/check.h"
#include "sas/dds_common/topics.h"
#include "sas/roll_advisor/clock.h"
#include "sas/voyage_tools/cdr_codec.h"
#include "sas/voyage_tools/input_publisher.h"

namespace sas::hil_rig {

namespace {

namespace dc = sas::dds_common;
namespace vt = sas::voyage_tools;
using roll_advisor::TimeNs;
using Steady = std::chrono::steady_clock;

// A recorded nav sample at its source time.
struct NavRecord {
  std::uint64_t time_ns;
  sas::dds::NavStateV1 sample;
};

// Heading [deg] from a to b at fraction f, the short way round, in [0, 360).
double interpolate_heading_deg(double a, double b, double f) {
  double step = std::fmod(b - a + 540.0, 360.0) - 180.0;
  double heading = std::fmod(a + f * step + 360.0, 360.0);
  return heading >= 360.0 ? heading - 360.0 : heading;
}

// The nav sample at source time `t_ns`: the recorded one before it with heading and speed
// interpolated towards the next; held at the ends.
sas::dds::NavStateV1 nav_at(const std::vector<NavRecord>& records, std::uint64_t t_ns) {
  auto next = std::upper_bound(records.begin(), records.end(), t_ns,
                               [](std::uint64_t t, const NavRecord& r) { return t < r.time_ns; });
  if (next == records.begin()) return records.front().sample;
  if (next == records.end()) return records.back().sample;
  const NavRecord& before = *std::prev(next);
  const double f = static_cast<double>(t_ns - before.time_ns) /
                   static_cast<double>(next->time_ns - before.time_ns);
  sas::dds::NavStateV1 sample = before.sample;
  sample.heading_deg(
      interpolate_heading_deg(before.sample.heading_deg(), next->sample.heading_deg(), f));
  sample.speed_through_water_kn(
      before.sample.speed_through_water_kn() +
      f * (next->sample.speed_through_water_kn() - before.sample.speed_through_water_kn()));
  return sample;
}

void validate(const HilOptions& o) {
  SAS_THROW_UNLESS(o.domain_id <= dc::kMaxDomainId, "hil: --domain must be 0..", dc::kMaxDomainId,
                   ", got ", o.domain_id);
  SAS_THROW_UNLESS(std::isfinite(o.rate) && o.rate > 0.0, "hil: --rate must be > 0, got ", o.rate);
  SAS_THROW_UNLESS(std::isfinite(o.nav_hz) && o.nav_hz >= 10.0 && o.nav_hz <= 50.0,
                   "hil: --nav-hz must be in [10, 50] Hz, got ", o.nav_hz);
  SAS_THROW_UNLESS(std::isfinite(o.duration_s) && o.duration_s >= 0.0,
                   "hil: --duration-s must be >= 0 s (0: the whole source), got ", o.duration_s);
  SAS_THROW_UNLESS(std::isfinite(o.grace_s) && o.grace_s >= 0.0,
                   "hil: --grace-s must be >= 0 s, got ", o.grace_s);
  SAS_THROW_UNLESS(std::isfinite(o.nav_deadline_s) && o.nav_deadline_s > 0.0,
                   "hil: nav deadline must be > 0 s, got ", o.nav_deadline_s);
  SAS_THROW_UNLESS(std::isfinite(o.warmup_timeout_s) && o.warmup_timeout_s >= 0.0,
                   "hil: --warmup-timeout-s must be >= 0 s, got ", o.warmup_timeout_s);
  SAS_THROW_UNLESS(std::isfinite(o.window_s) && o.window_s >= 0.0,
                   "hil: --window-s must be >= 0 s (0: no windows), got ", o.window_s);
}

// What the output listeners update, under one lock.
struct Observed {
  std::mutex mutex;
  Steady::time_point start;
  bool started = false;
  FaultJudge judge;
  LatencyTracker latency;
  int risks = 0, alerts = 0, polars = 0, healths = 0;
  std::optional<roll_advisor::HealthReport> first_health, last_health;
  // Simulated clock: input stamps are source time; the wall time each was published by stamp.
  bool simulated = false;
  std::map<TimeNs, TimeNs> nav_published_ns, spectrum_published_ns;
  int risks_unmatched = 0;

  explicit Observed(FaultJudge j) : judge(std::move(j)) {}

  // Called before the input goes out, so its risk cannot arrive first.
  void note_published(std::map<TimeNs, TimeNs>& published, TimeNs stamp_ns, TimeNs wall_ns) {
    if (!simulated) return;
    std::lock_guard lock(mutex);
    published[stamp_ns] = wall_ns;
    // An evaluation uses the latest inputs: an hour of stamps back is plenty.
    const TimeNs keep_from = stamp_ns - roll_advisor::seconds_to_ns(3600.0);
    published.erase(published.begin(), published.lower_bound(keep_from));
  }

  // The risk with its input stamps as wall publication times; false when the rig did not
  // publish them (a risk from inputs of another run).
  bool to_wall(roll_advisor::RollRisk& risk) const {
    if (!simulated) return true;
    const auto nav = nav_published_ns.find(risk.nav_stamp_ns);
    const auto spectrum = spectrum_published_ns.find(risk.spectrum_stamp_ns);
    if (nav == nav_published_ns.end() || spectrum == spectrum_published_ns.end()) return false;
    risk.nav_stamp_ns = nav->second;
    risk.spectrum_stamp_ns = spectrum->second;
    return true;
  }

  void on(const bridge_display::ReceivedMessage& received) {
    std::lock_guard lock(mutex);
    const double t_s =
        started ? std::chrono::duration<double>(Steady::now() - start).count() : -1.0;
    std::visit(
        [&](const auto& message) {
          using T = std::decay_t<decltype(message)>;
          if constexpr (std::is_same_v<T, roll_advisor::Alert>) {
            ++alerts;
            if (started) {
              judge.on_alert(message, t_s);
              latency.on_alert(message, received.arrival_ns);
            }
          } else if constexpr (std::is_same_v<T, roll_advisor::RollRisk>) {
            ++risks;
            roll_advisor::RollRisk risk = message;
            if (!started) {
              if (to_wall(risk)) latency.on_warmup_risk(risk);
              return;
            }
            if (to_wall(risk)) {
              latency.on_risk(risk, received.arrival_ns);
            } else {
              ++risks_unmatched;
            }
          } else if constexpr (std::is_same_v<T, roll_advisor::PolarLookup>) {
            ++polars;
          } else {
            ++healths;
            if (!started) return;
            if (!first_health) first_health = message;
            last_health = message;
            judge.on_health(message, t_s);
          }
        },
        received.message);
  }
};

unsigned long long nav_deadline_misses_of(const roll_advisor::HealthReport& health) {
  for (const auto& input : health.inputs) {
    if (input.topic == dc::kNavStateTopic) return input.deadline_misses;
  }
  return 0;
}

// The input side: a participant and its publisher, deleted and recreated on a restart fault.
class Inputs {
 public:
  Inputs(const HilOptions& o) : options_(o) { create(); }
  void create() {
    participant_ = dc::make_participant(options_.domain_id, options_.transport, "sas_hil_inputs");
    vt::InputPublisherOptions publisher_options;
    publisher_options.nav_deadline_s = options_.nav_deadline_s;
    publisher_ = std::make_unique<vt::InputPublisher>(*participant_, publisher_options);
  }
  void destroy() {
    publisher_.reset();
    participant_.reset();
  }
  bool up() const { return publisher_ != nullptr; }
  bool wait(std::chrono::milliseconds timeout) const {
    return publisher_->wait_for_readers(timeout, {dc::kNavStateTopic, dc::kWaveSpectrumTopic,
                                                  dc::kLoadingTopic, dc::kAlertCommandTopic});
  }
  vt::InputPublisher& publisher() { return *publisher_; }

 private:
  const HilOptions& options_;
  dc::ParticipantPtr participant_;
  std::unique_ptr<vt::InputPublisher> publisher_;
};

// Publishes a recorded state or command sample, stamped now (windows keep their length).
void publish_restamped(vt::InputPublisher& publisher, const vt::TimedSample& timed, TimeNs now,
                       PublishedCounts& counts) {
  const auto now_ns = static_cast<unsigned long long>(now);
  if (timed.topic == dc::kWaveSpectrumTopic) {
    sas::dds::WaveSpectrumV1 sample = vt::decode<sas::dds::WaveSpectrumV1>(timed);
    const auto shift = [&](unsigned long long t) {
      return t == 0 ? 0ULL : t + (now_ns - sample.stamp_utc_ns());
    };
    sample.window_start_utc_ns(shift(sample.window_start_utc_ns()));
    sample.window_end_utc_ns(shift(sample.window_end_utc_ns()));
    sample.stamp_utc_ns(now_ns);
    publisher.publish(sample);
    ++counts.spectra;
  } else if (timed.topic == dc::kLoadingTopic) {
    sas::dds::LoadingConditionV1 sample = vt::decode<sas::dds::LoadingConditionV1>(timed);
    sample.stamp_utc_ns(now_ns);
    publisher.publish(sample);
    ++counts.loading;
  } else if (timed.topic == dc::kAlertCommandTopic) {
    sas::dds::AlertCommandV1 sample = vt::decode<sas::dds::AlertCommandV1>(timed);
    sample.stamp_utc_ns(now_ns);
    publisher.publish(sample);
    ++counts.commands;
  }
}

// The motion sensor's faults on its samples (fault_schedule.h): a frozen sensor repeats the
// last roll and pitch it gave before the fault; a spiking one puts every 5th roll 30 deg off; a
// drifting one adds kRollDriftDegPerS per second of source time since the fault began.
struct AttitudeFaults {
  TimeNs last_stamp_ns = 0;
  double held_roll_deg = 0.0, held_pitch_deg = 0.0;
  bool holding = false;
  int spike_count = 0;

  void apply(const ActiveFaults& active, double drift_s, sas::dds::AttitudeV1& sample,
             PublishedCounts& counts) {
    if (active.frozen_attitude) {
      if (!holding) {
        holding = true;
        if (counts.attitude == 0) {  // nothing given before: freeze this one
          held_roll_deg = sample.roll_deg();
          held_pitch_deg = sample.pitch_deg();
        }
      }
      sample.roll_deg(held_roll_deg);
      sample.pitch_deg(held_pitch_deg);
      ++counts.attitude_frozen;
    } else {
      holding = false;
    }
    if (active.attitude_spike && spike_count++ % 5 == 0) {
      const double roll = sample.roll_deg();
      sample.roll_deg(roll > 60.0 ? roll - 30.0 : roll + 30.0);
      ++counts.attitude_spikes;
    }
    if (active.roll_drift) {
      sample.roll_deg(std::clamp(sample.roll_deg() + kRollDriftDegPerS * drift_s, -90.0, 90.0));
      ++counts.attitude_drifted;
    }
    if (!active.frozen_attitude) {
      held_roll_deg = sample.roll_deg();
      held_pitch_deg = sample.pitch_deg();
    }
  }
};

// The simulated clock's own participant: a sensor gateway's restart must not stop the ship's time.
class SimulatedClock {
 public:
  explicit SimulatedClock(const HilOptions& o) {
    participant_ = dc::make_participant(o.domain_id, o.transport, "sas_hil_clock");
    vt::InputPublisherOptions publisher_options;
    publisher_options.nav_deadline_s = o.nav_deadline_s;
    publisher_options.clock_source = "sas-hil";
    publisher_ = std::make_unique<vt::InputPublisher>(*participant_, publisher_options);
  }
  ~SimulatedClock() {
    publisher_.reset();
    participant_.reset();
  }
  bool matched(std::chrono::milliseconds timeout) const {
    return publisher_->wait_for_readers(timeout, {dds_common::kSimClockTopic});
  }
  void publish(std::uint64_t now_ns, double rate) { publisher_->publish_clock(now_ns, rate); }

 private:
  dc::ParticipantPtr participant_;
  std::unique_ptr<vt::InputPublisher> publisher_;
};

// Closes the windows of source time as the drive passes them (HilOptions::window_s).
class WindowCloser {
 public:
  WindowCloser(const HilOptions& o, Observed& observed) : options_(o), observed_(observed) {}

  // Closes the window that `source_offset_s` left (or, with `last`, the one it is in).
  void at(double source_offset_s, double wall_s, bool last, std::vector<HilWindow>& windows) {
    if (options_.window_s <= 0.0) return;
    const double end_s = window_start_s_ + options_.window_s;
    if (!last && source_offset_s < end_s) return;
    if (last && source_offset_s <= window_start_s_) return;
    HilWindow window;
    window.source_start_s = window_start_s_;
    window.source_end_s = last ? source_offset_s : end_s;
    window.wall_end_s = wall_s;
    {
      std::lock_guard lock(observed_.mutex);
      window.risk_latency = observed_.latency.risk_latency_since(first_risk_);
      window.first_risk = first_risk_;
      first_risk_ = observed_.latency.risk_count();
      if (observed_.last_health) {
        const roll_advisor::HealthReport& health = *observed_.last_health;
        if (window_health_) {
          window.evaluations_completed =
              health.evaluations_completed - window_health_->evaluations_completed;
          window.deadline_misses = health.deadline_misses - window_health_->deadline_misses;
        } else if (observed_.first_health) {
          window.evaluations_completed =
              health.evaluations_completed - observed_.first_health->evaluations_completed;
          window.deadline_misses = health.deadline_misses - observed_.first_health->deadline_misses;
        }
        window_health_ = health;
      }
    }
    // /proc is read outside the lock: the listeners keep going.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    window.memory = options_.memory_probe ? options_.memory_probe() : MemorySample{nan, nan};
    windows.push_back(window);
    window_start_s_ = window.source_end_s;
  }

 private:
  const HilOptions& options_;
  Observed& observed_;
  double window_start_s_ = 0.0;
  std::size_t first_risk_ = 0;
  std::optional<roll_advisor::HealthReport> window_health_;
};

// Each fault counted in the window its start fell in (wall time).
void count_faults_by_window(const std::vector<FaultOutcome>& faults,
                            std::vector<HilWindow>& windows) {
  for (const FaultOutcome& outcome : faults) {
    for (HilWindow& window : windows) {
      if (outcome.fault.start_s < window.wall_end_s || &window == &windows.back()) {
        ++window.faults_injected;
        window.faults_reported += outcome.reported;
        break;
      }
    }
  }
}

}  // namespace

HilReport run_hil(const vt::ReplaySource& source, const std::string& source_name,
                  const HilOptions& options, std::stop_token stop) {
  validate(options);
  SAS_THROW_UNLESS(!source.empty(), "hil: ", source_name, " has no input samples");
  std::vector<NavRecord> navs;
  std::vector<const vt::TimedSample*> attitudes;
  std::vector<const vt::TimedSample*> others;
  for (const vt::TimedSample& timed : source.samples()) {
    if (timed.topic == dc::kNavStateTopic) {
      navs.push_back({timed.log_time_ns, vt::decode<sas::dds::NavStateV1>(timed)});
    } else if (timed.topic == dc::kAttitudeTopic) {
      attitudes.push_back(&timed);
    } else {
      others.push_back(&timed);
    }
  }
  SAS_THROW_UNLESS(!navs.empty(), "hil: ", source_name, " has no rt/nav/state samples to drive");
  const double source_s = source.duration_s();
  const double drive_s = options.duration_s > 0.0 ? options.duration_s : source_s / options.rate;
  SAS_THROW_UNLESS(drive_s > 0.0, "hil: ", source_name,
                   " spans no time; give --duration-s to drive it");
  const std::vector<Fault> schedule = checked_schedule(options.faults, drive_s);

  Observed observed(FaultJudge(schedule, options.grace_s));
  observed.simulated = options.simulated_clock;
  bridge_display::BridgeLink outputs(
      options.domain_id, options.transport, "sas_hil_outputs",
      [&](const bridge_display::ReceivedMessage& received) { observed.on(received); });
  std::unique_ptr<SimulatedClock> sim_clock;
  if (options.simulated_clock) sim_clock = std::make_unique<SimulatedClock>(options);
  Inputs inputs(options);
  const auto startup =
      std::chrono::milliseconds(static_cast<long>(options.startup_timeout_s * 1e3));
  const auto matched_until = Steady::now() + startup;
  const auto all_matched = [&] {
    // The service awaits its first time before it reads inputs: give it the source's start.
    if (sim_clock) sim_clock->publish(source.start_ns(), options.rate);
    return inputs.wait(std::chrono::milliseconds(100)) && outputs.matched() &&
           (!sim_clock || sim_clock->matched(std::chrono::milliseconds(0)));
  };
  while (!all_matched()) {
    if (Steady::now() > matched_until || stop.stop_requested()) {
      // Not a bug: the service is not there (sas prints this without "internal error").
      throw sas::InputError(sas::detail::concat(
          "hil: the roll advisor did not match in DDS domain ", options.domain_id, " within ",
          options.startup_timeout_s, " s (is it running on the same transport",
          options.simulated_clock ? ", with --clock dds?)" : "?)"));
    }
  }

  HilReport report;
  report.source = source_name;
  report.source_duration_s = source_s;
  report.rate = options.rate;
  report.nav_hz = options.nav_hz;
  report.simulated_clock = options.simulated_clock;
  PublishedCounts& counts = report.published;
  const roll_advisor::SystemClock clock;
  const auto period = std::chrono::duration_cast<Steady::duration>(
      std::chrono::duration<double>(1.0 / options.nav_hz));
  // The time inputs are stamped with at rig second t_s: source time or the system clock.
  const auto stamp_at = [&](double t_s) -> TimeNs {
    if (!options.simulated_clock) return clock.now();
    return static_cast<TimeNs>(source.start_ns()) + roll_advisor::seconds_to_ns(t_s * options.rate);
  };
  const auto publish_nav = [&](sas::dds::NavStateV1 nav, TimeNs stamp_ns) {
    nav.stamp_utc_ns(static_cast<unsigned long long>(stamp_ns));
    nav.receive_utc_ns(static_cast<unsigned long long>(stamp_ns));
    observed.note_published(observed.nav_published_ns, stamp_ns, clock.now());
    inputs.publisher().publish(nav);
    ++counts.nav;
    return nav;
  };
  const auto publish_other = [&](const vt::TimedSample& timed, TimeNs stamp_ns) {
    if (timed.topic == dc::kWaveSpectrumTopic)
      observed.note_published(observed.spectrum_published_ns, stamp_ns, clock.now());
    publish_restamped(inputs.publisher(), timed, stamp_ns, counts);
  };

  // The service reads inputs once its advisor runs, which its first health report shows (on
  // --clock dds only after our first time): inputs before it would be lost.
  const auto has_health = [&] {
    std::lock_guard lock(observed.mutex);
    return observed.healths > 0;
  };
  while (!has_health()) {
    if (Steady::now() > matched_until || stop.stop_requested()) {
      throw sas::InputError(sas::detail::concat("hil: the roll advisor in DDS domain ",
                                                options.domain_id, " sent no health within ",
                                                options.startup_timeout_s, " s"));
    }
    if (sim_clock) sim_clock->publish(source.start_ns(), options.rate);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }

  // Warm-up: the source's first state and nav until the first risk (the service may still be
  // loading its ship model); the simulated clock stands at the source's start meanwhile.
  const auto warmup_start = Steady::now();
  std::size_t next_other = 0;
  for (; next_other < others.size() && others[next_other]->log_time_ns <= navs.front().time_ns;
       ++next_other) {
    publish_other(*others[next_other], stamp_at(0.0));
  }
  TimeNs last_nav_stamp_ns = publish_nav(navs.front().sample, stamp_at(0.0)).stamp_utc_ns();
  const auto first_risk = [&] {
    std::lock_guard lock(observed.mutex);
    return observed.risks > 0;
  };
  const auto warmup_until =
      warmup_start + std::chrono::milliseconds(static_cast<long>(options.warmup_timeout_s * 1e3));
  while (!stop.stop_requested() && !(report.service_ready_before_drive = first_risk()) &&
         Steady::now() < warmup_until) {
    if (sim_clock) {
      sim_clock->publish(source.start_ns(), options.rate);
    } else {
      last_nav_stamp_ns = publish_nav(navs.front().sample, stamp_at(0.0)).stamp_utc_ns();
    }
    std::this_thread::sleep_for(period);
  }
  report.warmup_s = std::chrono::duration<double>(Steady::now() - warmup_start).count();

  const auto start = Steady::now();
  {
    std::lock_guard lock(observed.mutex);
    observed.start = start;
    observed.started = true;
  }
  WindowCloser windows(options, observed);
  int invalid_toggle = 0;
  std::size_t next_attitude = 0;
  while (next_attitude < attitudes.size() &&
         attitudes[next_attitude]->log_time_ns <= navs.front().time_ns)
    ++next_attitude;  // the warm-up's past: a motion sensor has no state to catch up
  AttitudeFaults attitude_faults;
  auto tick = start;
  double t_s = 0.0;
  double source_offset_s = 0.0;
  while (!stop.stop_requested() &&
         (t_s = std::chrono::duration<double>(Steady::now() - start).count()) <
             drive_s + options.grace_s) {
    const ActiveFaults active = active_faults(schedule, t_s);
    // Source time now; held at the end during the grace time (the simulated clock runs on).
    source_offset_s = std::min(t_s * options.rate, source_s);
    const std::uint64_t source_ns =
        source.start_ns() + static_cast<std::uint64_t>(source_offset_s * 1e9);
    const TimeNs stamp_ns = stamp_at(t_s);
    if (sim_clock) sim_clock->publish(static_cast<std::uint64_t>(stamp_ns), options.rate);
    if (t_s < drive_s) windows.at(source_offset_s, t_s, false, report.windows);

    if (active.publisher_down && inputs.up()) {
      inputs.destroy();
      ++counts.restarts;
    } else if (!active.publisher_down && !inputs.up()) {
      inputs.create();
      inputs.wait(std::chrono::milliseconds(5000));
    }
    // Recorded state and commands that came due.
    for (; next_other < others.size() && others[next_other]->log_time_ns <= source_ns;
         ++next_other) {
      const vt::TimedSample& timed = *others[next_other];
      if (!inputs.up()) {
        ++counts.lost_in_restart;
      } else if (active.spectra_stopped && timed.topic == dc::kWaveSpectrumTopic) {
        ++counts.spectra_withheld;
      } else {
        publish_other(timed, stamp_at(t_s));
      }
    }
    // The motion sensor's samples that came due, at their own times, with its faults.
    for (; next_attitude < attitudes.size() && attitudes[next_attitude]->log_time_ns <= source_ns;
         ++next_attitude) {
      if (!inputs.up()) {
        ++counts.lost_in_restart;
        continue;
      }
      const vt::TimedSample& timed = *attitudes[next_attitude];
      // Simulated time: the sample's own; system time: now, less its lag behind the source.
      const TimeNs lag_ns = roll_advisor::seconds_to_ns(
          1e-9 * static_cast<double>(source_ns - timed.log_time_ns) / options.rate);
      const TimeNs stamp =
          options.simulated_clock ? static_cast<TimeNs>(timed.log_time_ns) : stamp_ns - lag_ns;
      sas::dds::AttitudeV1 sample = vt::decode<sas::dds::AttitudeV1>(timed);
      const double since_s =
          active.roll_drift ? (t_s - active.roll_drift_since_s) * options.rate : 0.0;
      attitude_faults.apply(active, since_s, sample, counts);
      if (stamp <= attitude_faults.last_stamp_ns) continue;  // not newer: a sensor never resends
      attitude_faults.last_stamp_ns = stamp;
      sample.stamp_utc_ns(static_cast<unsigned long long>(stamp));
      sample.receive_utc_ns(static_cast<unsigned long long>(stamp));
      inputs.publisher().publish(sample);
      ++counts.attitude;
    }
    // Navigation, interpolated, with the nav faults; a stamp not newer than the last (the
    // first tick after the warm-up in simulated time) is not sent.
    if (inputs.up() && stamp_ns > last_nav_stamp_ns) {
      sas::dds::NavStateV1 nav = nav_at(navs, source_ns);
      if (active.invalid_heading) {
        nav.heading_deg((invalid_toggle++ % 2) == 0 ? std::numeric_limits<double>::quiet_NaN()
                                                    : 400.0);
        ++counts.invalid_heading;
      }
      nav = publish_nav(nav, stamp_ns);
      last_nav_stamp_ns = stamp_ns;
      if (active.duplicate) {
        inputs.publisher().publish(nav);
        ++counts.duplicates;
      }
      if (active.out_of_order) {
        sas::dds::NavStateV1 older = nav;
        older.stamp_utc_ns(static_cast<unsigned long long>(stamp_ns) - 50'000'000ULL);
        older.receive_utc_ns(static_cast<unsigned long long>(stamp_ns) - 50'000'000ULL);
        inputs.publisher().publish(older);
        ++counts.out_of_order;
      }
    } else if (!inputs.up()) {
      ++counts.lost_in_restart;
    }
    tick += period;
    const auto now = Steady::now();
    if (now > tick + period) {
      ++report.late_ticks;
      tick = now;  // catch up instead of bursting
    }
    std::this_thread::sleep_until(tick);
  }
  report.driven_s = std::min(t_s, drive_s);
  // The grace time is no window of its own: the last one ends with the drive.
  windows.at(std::min(source_offset_s, report.driven_s * options.rate), report.driven_s, true,
             report.windows);

  std::lock_guard lock(observed.mutex);
  observed.started = false;
  report.risk_updates = observed.risks;
  report.risks_unmatched = observed.risks_unmatched;
  report.alerts_received = observed.alerts;
  report.polar_updates = observed.polars;
  report.health_reports = observed.healths;
  report.risk_latency = observed.latency.risk_latency();
  report.alternatives_latency = observed.latency.alternatives_latency();
  report.risk_latencies_ms = observed.latency.risk_latencies_ms();
  report.input_to_alert_latency = observed.latency.input_to_alert_latency();
  report.roll_alert_raises = observed.latency.roll_alert_raises();
  report.spectrum_triggered_risks = observed.latency.spectrum_triggered();
  report.nav_triggered_risks = observed.latency.nav_triggered();
  if (observed.first_health && observed.last_health) {
    const auto& first = *observed.first_health;
    const auto& last = *observed.last_health;
    report.deadline_misses = last.deadline_misses - first.deadline_misses;
    report.nav_deadline_misses = nav_deadline_misses_of(last) - nav_deadline_misses_of(first);
    report.evaluations_completed = last.evaluations_completed - first.evaluations_completed;
    report.evaluations_failed = last.evaluations_failed - first.evaluations_failed;
  }
  report.faults = observed.judge.outcomes();
  for (const FaultOutcome& outcome : report.faults) report.faults_reported += outcome.reported;
  count_faults_by_window(report.faults, report.windows);
  return report;
}

io::JsonObject to_json(const HilReport& r) {
  const auto latency = [](io::JsonObject& json, const std::string& name, const LatencySummary& s) {
    json.set(name + "_count", s.count);
    json.set(name + "_p50_ms", s.count > 0 ? std::optional<double>(s.p50_ms) : std::nullopt);
    json.set(name + "_p99_ms", s.count > 0 ? std::optional<double>(s.p99_ms) : std::nullopt);
    json.set(name + "_max_ms", s.count > 0 ? std::optional<double>(s.max_ms) : std::nullopt);
  };
  io::JsonObject json;
  json.set("source", r.source);
  json.set("source_duration_s", r.source_duration_s);
  json.set("driven_s", r.driven_s);
  json.set("rate", r.rate);
  json.set("nav_rate_hz", r.nav_hz);
  json.set("clock", r.simulated_clock ? "simulated (rt/sys/clock)" : "system");
  json.set("latency_clock", "wall (system clock, publication to arrival)");
  json.set("warmup_s", r.warmup_s);
  json.set("service_ready_before_drive", r.service_ready_before_drive);
  json.set("late_nav_ticks", r.late_ticks);
  io::JsonObject published;
  published.set("nav", r.published.nav);
  published.set("spectra", r.published.spectra);
  published.set("loading", r.published.loading);
  published.set("commands", r.published.commands);
  published.set("duplicates", r.published.duplicates);
  published.set("out_of_order", r.published.out_of_order);
  published.set("invalid_heading", r.published.invalid_heading);
  published.set("spectra_withheld", r.published.spectra_withheld);
  published.set("lost_in_restart", r.published.lost_in_restart);
  published.set("publisher_restarts", r.published.restarts);
  published.set("attitude", r.published.attitude);
  published.set("attitude_frozen", r.published.attitude_frozen);
  published.set("attitude_spikes", r.published.attitude_spikes);
  published.set("attitude_drifted", r.published.attitude_drifted);
  json.set("published", published);
  json.set("risk_updates", r.risk_updates);
  json.set("risks_unmatched", r.risks_unmatched);
  json.set("alerts_received", r.alerts_received);
  json.set("polar_updates", r.polar_updates);
  json.set("health_reports", r.health_reports);
  latency(json, "risk_latency", r.risk_latency);
  latency(json, "alternatives_latency", r.alternatives_latency);
  latency(json, "input_to_alert_latency", r.input_to_alert_latency);
  json.set("roll_alert_raises", r.roll_alert_raises);
  json.set("spectrum_triggered_risks", r.spectrum_triggered_risks);
  json.set("nav_triggered_risks", r.nav_triggered_risks);
  json.set("deadline_misses", static_cast<double>(r.deadline_misses));
  json.set("nav_deadline_misses", static_cast<double>(r.nav_deadline_misses));
  json.set("evaluations_completed", static_cast<double>(r.evaluations_completed));
  json.set("evaluations_failed", static_cast<double>(r.evaluations_failed));
  std::vector<io::JsonObject> faults;
  for (const FaultOutcome& outcome : r.faults) {
    io::JsonObject fault;
    fault.set("kind", fault_name(outcome.fault.kind));
    fault.set("start_s", outcome.fault.start_s);
    fault.set("duration_s", outcome.fault.duration_s);
    fault.set("reported", outcome.reported);
    fault.set("detected_after_s",
              outcome.reported ? std::optional<double>(outcome.detected_after_s) : std::nullopt);
    fault.set("health_evidence", outcome.health_evidence);
    fault.set("alert_evidence", outcome.alert_evidence);
    faults.push_back(fault);
  }
  json.set("faults", faults);
  json.set("faults_injected", static_cast<int>(r.faults.size()));
  json.set("faults_reported", r.faults_reported);
  json.set("all_faults_reported", r.faults_reported == static_cast<int>(r.faults.size()));
  if (!r.windows.empty()) {
    std::vector<io::JsonObject> windows;
    for (const HilWindow& w : r.windows) {
      io::JsonObject window;
      window.set("source_start_s", w.source_start_s);
      window.set("source_end_s", w.source_end_s);
      window.set("wall_end_s", w.wall_end_s);
      latency(window, "risk_latency", w.risk_latency);
      window.set("evaluations_completed", static_cast<double>(w.evaluations_completed));
      window.set("deadline_misses", static_cast<double>(w.deadline_misses));
      window.set("faults_injected", w.faults_injected);
      window.set("faults_reported", w.faults_reported);
      window.set("rss_mb", w.memory.rss_mb);
      window.set("peak_rss_mb", w.memory.peak_mb);
      windows.push_back(window);
    }
    json.set("windows", windows);
  }
  return json;
}

}  // namespace sas::hil_rig
