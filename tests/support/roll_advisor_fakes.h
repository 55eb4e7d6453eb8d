// Test doubles of the roll advisor's collaborators (a controllable risk evaluator, sinks that
// record what the service publishes, a minimal alert logic) and valid DDS input samples. Shared
// by the unit and the integration tests of the service.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sas/roll_advisor/roll_advisor.h"
#include "synthetic_parametric_roll.h"

namespace sas::roll_advisor::test {

/// Returns a risk made from the inputs after `delay_ms`, polling the stop token every ms.
class FakeEvaluator final : public RiskEvaluator {
 public:
  std::optional<EvaluationResult> evaluate(const EvaluationInputs& inputs,
                                           std::stop_token stop) override {
    calls.fetch_add(1);
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(delay_ms.load());
    while (std::chrono::steady_clock::now() < until) {
      if (stop.stop_requested()) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (fail.load()) throw std::runtime_error("fake evaluator failure");
    EvaluationResult result;
    RollRisk& risk = result.risk;
    risk.condition.heading_rad = inputs.nav.heading_rad;
    risk.condition.speed_m_s = inputs.nav.speed_m_s();
    risk.condition.loading_name = inputs.loading.name;
    risk.condition.gm_m = inputs.loading.gm_m;
    risk.condition.hs_m = inputs.spectrum.total_hs_m();
    risk.horizon_s = inputs.parameters.horizon_s;
    risk.expected_max_roll_rad = 0.1 * risk.condition.hs_m;
    risk.p95_max_roll_rad = 0.15 * risk.condition.hs_m;
    for (double threshold : inputs.parameters.roll_thresholds_rad) {
      risk.exceedance.push_back({threshold, risk.p95_max_roll_rad > threshold ? 0.5 : 0.01});
    }
    risk.time_to_onset_s = std::numeric_limits<double>::quiet_NaN();
    risk.screening = Screening::kMarginal;
    risk.recommendation =
        Recommendation{inputs.nav.heading_rad + 0.5, inputs.nav.speed_m_s(), 0.05};
    risk.ensemble_size = inputs.parameters.ensemble_size;
    risk.initial_loading_assessed = initial_loading_assessed.load();
    risk.from_measured_roll = inputs.measured_roll.has_value();  // as the ensemble starts
    if (progressive.load()) {
      // The current condition first (no advice, no alternatives), then the complete risk.
      RollRisk current = risk;
      current.recommendation.reset();
      current.advice = AdviceStatus::kPending;
      current.stage = RiskStage::kCurrentCondition;
      current.alternatives_evaluated = 0;
      current.alternatives_planned = static_cast<unsigned>(partial_stages.load()) + 1;
      while (hold_current.load()) {  // the current condition's phase, held while set
        if (stop.stop_requested()) return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      std::function<void(const RollRisk&)> hand_on;
      {
        std::lock_guard lock(callback_mutex);
        hand_on = on_current;
      }
      if (hand_on) hand_on(current);
      // Then the alternatives one at a time (all but the last: the complete risk brings it).
      std::function<void(const RollRisk&)> hand_on_partial;
      {
        std::lock_guard lock(callback_mutex);
        hand_on_partial = on_partial;
      }
      for (int k = 1; k <= partial_stages.load() && hand_on_partial; ++k) {
        RollRisk partial = current;
        partial.stage = RiskStage::kAlternativesPartial;
        partial.alternatives_evaluated = static_cast<unsigned>(k);
        partial.alternatives.assign(static_cast<std::size_t>(k),
                                    AlternativeRisk{0.0, 1.0, 0.01, 0.02, {}});
        hand_on_partial(partial);
      }
      // The alternatives' phase: held while hold_alternatives, until stopped.
      while (hold_alternatives.load()) {
        if (stop.stop_requested()) return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      risk.alternatives_planned = current.alternatives_planned;
      risk.alternatives_evaluated = current.alternatives_planned;
    }
    if (with_polar) {
      PolarLookup polar;
      polar.loading_name = inputs.loading.name;
      polar.hs_m = risk.condition.hs_m;
      polar.speeds_m_s = {0.0, 5.0};
      polar.headings_rad = {0.0, 3.0};
      polar.cells.assign(4, PolarCell{0.2, 0.3, true, PolarProvenance::kLiveEnsemble, false});
      result.polar = polar;
    }
    return result;
  }
  void set_current_risk_callback(std::function<void(const RollRisk&)> current) override {
    std::lock_guard lock(callback_mutex);
    on_current = std::move(current);
  }
  void set_partial_risk_callback(std::function<void(const RollRisk&)> partial) override {
    std::lock_guard lock(callback_mutex);
    on_partial = std::move(partial);
  }
  std::atomic<int> delay_ms{0};
  std::atomic<bool> fail{false};
  std::atomic<bool> with_polar{false};
  std::atomic<bool> progressive{false};        // hand the current risk on before the complete one
  std::atomic<bool> hold_alternatives{false};  // progressive: no complete risk while set
  std::atomic<bool> hold_current{false};       // progressive: no current risk while set
  std::atomic<int> partial_stages{0};          // progressive: alternatives handed on one by one
  std::atomic<bool> initial_loading_assessed{false};  // as a ship still on the config's loading
  std::atomic<int> calls{0};
  std::mutex callback_mutex;
  std::function<void(const RollRisk&)> on_current;
  std::function<void(const RollRisk&)> on_partial;
};

/// Records every output; wait_for_* block until a condition holds or a timeout.
class RecordingSink final : public OutputSink, public AlertSink {
 public:
  void publish_risk(const RollRisk& risk) override { add(risks, risk); }
  void publish_polar(const PolarLookup& polar) override { add(polars, polar); }
  void publish_health(const HealthReport& health) override { add(healths, health); }
  void publish(const Alert& alert) override { add(alerts, alert); }
  void publish_detection(const MotionDetection& detection) override { add(detections, detection); }

  template <typename Predicate>
  bool wait_until(Predicate predicate,
                  std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    std::unique_lock lock(mutex);
    return changed.wait_for(lock, timeout, [&] { return predicate(*this); });
  }
  template <typename T>
  std::vector<T> copy(const std::vector<T>& values) {
    std::lock_guard lock(mutex);
    return values;
  }
  /// The latest revision published of alert `id`.`instance`, if any.
  std::optional<Alert> latest_alert(std::uint32_t id, std::uint32_t instance) {
    std::optional<Alert> found;
    for (const Alert& alert : copy(alerts)) {
      if (alert.id == id && alert.instance == instance) found = alert;
    }
    return found;
  }

  std::mutex mutex;
  std::condition_variable changed;
  std::vector<RollRisk> risks;
  std::vector<PolarLookup> polars;
  std::vector<HealthReport> healths;
  std::vector<Alert> alerts;
  std::vector<MotionDetection> detections;

 private:
  template <typename T>
  void add(std::vector<T>& values, const T& value) {
    {
      std::lock_guard lock(mutex);
      values.push_back(value);
    }
    changed.notify_all();
  }
};

/// Raises one roll alert (id 3100) while p95 exceeds the first threshold; acknowledges it on
/// command. Enough to drive the DDS alert and command paths; the real logic is libs/risk's.
class FakeAlertLogic final : public AlertLogic {
 public:
  void on_advice(const RollRisk& /*risk*/, TimeNs, AlertSink&) override { advices.fetch_add(1); }
  void on_risk(const RollRisk& risk, TimeNs now, AlertSink& sink) override {
    assessments.fetch_add(1);
    const bool active =
        !risk.exceedance.empty() && risk.p95_max_roll_rad > risk.exceedance.front().threshold_rad;
    if (active && alert_.state == AlertState::kNormal)
      change(AlertState::kActiveUnacknowledged, now, sink);
    if (!active && alert_.state != AlertState::kNormal) change(AlertState::kNormal, now, sink);
  }
  void on_system_conditions(const std::vector<SystemCondition>& conditions, TimeNs,
                            AlertSink&) override {
    std::lock_guard lock(mutex);
    last_conditions = conditions;
  }
  void on_command(const AlertCommand& command, TimeNs now, AlertSink& sink) override {
    commands.fetch_add(1);
    if (command.type == AlertCommandType::kAcknowledge && command.id == alert_.id &&
        alert_.state == AlertState::kActiveUnacknowledged) {
      change(AlertState::kActiveAcknowledged, now, sink);
    }
  }
  void on_tick(TimeNs, AlertSink&) override { ticks.fetch_add(1); }

  std::mutex mutex;
  std::vector<SystemCondition> last_conditions;
  std::atomic<int> commands{0};
  std::atomic<int> ticks{0};
  std::atomic<int> assessments{0};  // on_risk calls
  std::atomic<int> advices{0};      // on_advice calls

 private:
  void change(AlertState state, TimeNs now, AlertSink& sink) {
    alert_.state = state;
    alert_.stamp_ns = now;
    alert_.last_change_ns = now;
    ++alert_.revision;
    sink.publish(alert_);
  }
  Alert alert_{3100,
               1,
               0,
               AlertPriority::kWarning,
               AlertCategory::kA,
               AlertState::kNormal,
               AlertOrigin::kRoll,
               0,
               0,
               0,
               "SAS-PRR",
               "Parametric roll risk"};
};

/// 2026-12-13 12:00:00 UTC [ns].
inline constexpr TimeNs kTestEpoch = 1'797'163'200'000'000'000LL;

/// A motion sensor's sample: roll and pitch [deg] at `stamp`, valid, from "mru1".
inline sas::dds::AttitudeV1 attitude_sample(TimeNs stamp, double roll_deg, double pitch_deg,
                                            const std::string& source = "mru1") {
  sas::dds::AttitudeV1 sample;
  sample.stamp_utc_ns(static_cast<std::uint64_t>(stamp));
  sample.receive_utc_ns(static_cast<std::uint64_t>(stamp));
  sample.source(source);
  sample.roll_deg(roll_deg);
  sample.pitch_deg(pitch_deg);
  sample.heave_m(std::numeric_limits<double>::quiet_NaN());
  sample.roll_rate_deg_s(std::numeric_limits<double>::quiet_NaN());
  sample.pitch_rate_deg_s(std::numeric_limits<double>::quiet_NaN());
  sample.roll_sigma_deg(0.02);
  sample.valid(true);
  return sample;
}

/// synthetic_parametric_roll.h's roll with a last-digit dither of 0.01 deg, so no two samples
/// of an MRU are equal, and its pitch.
inline double developing_roll_deg(double t) {
  return sas::testing::synthetic_roll_deg(t) +
         0.01 * static_cast<double>(static_cast<long>(t * 10.0) % 3 - 1);
}
inline double sea_pitch_deg(double t) { return sas::testing::synthetic_pitch_deg(t); }

inline sas::dds::NavStateV1 nav_sample(TimeNs stamp, double heading_deg, double speed_kn) {
  sas::dds::NavStateV1 sample;
  sample.stamp_utc_ns(static_cast<unsigned long long>(stamp));
  sample.receive_utc_ns(static_cast<unsigned long long>(stamp));
  sample.source("test");
  sample.heading_deg(heading_deg);
  sample.heading_valid(true);
  sample.speed_through_water_kn(speed_kn);
  sample.speed_through_water_valid(true);
  sample.speed_over_ground_kn(std::numeric_limits<double>::quiet_NaN());
  sample.course_over_ground_deg(std::numeric_limits<double>::quiet_NaN());
  sample.over_ground_valid(false);
  sample.roll_deg(std::numeric_limits<double>::quiet_NaN());
  sample.pitch_deg(std::numeric_limits<double>::quiet_NaN());
  return sample;
}

/// An acknowledgement of alert (id, instance) from the claimed `source`.
inline sas::dds::AlertCommandV1 acknowledge_sample(TimeNs stamp, std::uint32_t id,
                                                   std::uint32_t instance,
                                                   const std::string& source) {
  sas::dds::AlertCommandV1 command;
  command.stamp_utc_ns(static_cast<unsigned long long>(stamp));
  command.command(sas::dds::ALERT_COMMAND_ACKNOWLEDGE);
  command.id(id);
  command.instance(instance);
  command.source(source);
  return command;
}

inline sas::dds::WaveSpectrumV1 spectrum_sample(TimeNs stamp, double hs_m, double tp_s = 12.0) {
  sas::dds::WaveSpectrumV1 sample;
  sample.stamp_utc_ns(static_cast<unsigned long long>(stamp));
  sample.source_name("test-radar");
  sample.source(sas::dds::WAVE_SOURCE_RADAR);
  sample.spectrum_type(sas::dds::SPECTRUM_TYPE_JONSWAP);
  sample.window_start_utc_ns(static_cast<unsigned long long>(stamp - 180'000'000'000LL));
  sample.window_end_utc_ns(static_cast<unsigned long long>(stamp));
  sas::dds::WavePartitionV1 swell;
  swell.kind(sas::dds::WAVE_PARTITION_SWELL);
  swell.hs_m(hs_m);
  swell.tp_s(tp_s);
  swell.mean_direction_from_deg(0.0);
  swell.spreading_exponent(std::numeric_limits<double>::quiet_NaN());
  swell.jonswap_gamma(std::numeric_limits<double>::quiet_NaN());
  sample.partitions().push_back(swell);
  sample.binned_valid(false);
  return sample;
}

inline sas::dds::LoadingConditionV1 loading_sample(TimeNs stamp, double gm_m = 1.973) {
  sas::dds::LoadingConditionV1 sample;
  sample.stamp_utc_ns(static_cast<unsigned long long>(stamp));
  sample.name("LC1");
  sample.source("test");
  sample.displacement_kg(8.76e7);  // what config/vessels/c11 displaces at 12.34 m
  sample.gm_m(gm_m);
  sample.kg_m(std::numeric_limits<double>::quiet_NaN());
  sample.draught_fore_m(12.34);
  sample.draught_aft_m(12.34);
  sample.measured_roll_period_s(std::numeric_limits<double>::quiet_NaN());
  return sample;
}

}  // namespace sas::roll_advisor::test
