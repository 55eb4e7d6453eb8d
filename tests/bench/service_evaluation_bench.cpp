// The service's evaluation with its shipboard configuration (config/service/default.pbtxt:
// 20 members over 600 s, the +-90 deg fan of alternatives with 10 live; its own worker threads
// and the C11 database of the sas cache, built on first use), on the bundled voyage's storm
// (JONSWAP Hs 7 m, Tp 13 s, gamma 3.3, from the north) at 8 kn: 20 triggers, the ship turning
// from 000 to 095 deg in 5 deg steps as on the voyage's second leg. Per trigger: the time to
// the current condition's risk (the evaluator's early hand-on) and to the complete risk with
// the alternatives; p50 and p99 over the 20 are counters. Without DDS: the evaluation alone
// (tests/bench/roll_advisor_latency_bench.cpp has the transport). Left out of bench_smoke: the
// database may take 10 s to build and one iteration is 20 evaluations.
#ifdef SAS_HAVE_RISK
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "sas/roll_advisor/conversions.h"
#include "sas/roll_advisor/risk_wiring.h"
#include "sas/roll_advisor/service_config.h"

namespace {

using namespace std::chrono_literals;
namespace ra = sas::roll_advisor;
using Clock = std::chrono::steady_clock;

constexpr ra::TimeNs kStamp = 1'768'456'800'000'000'000LL;  // 2026-01-15T06:00Z, the voyage's

ra::NavState nav_at(double heading_deg) {
  sas::dds::NavStateV1 sample;
  sample.stamp_utc_ns(kStamp);
  sample.receive_utc_ns(kStamp);
  sample.source("bench");
  sample.heading_deg(heading_deg);
  sample.heading_valid(true);
  sample.speed_through_water_kn(8.0);
  sample.speed_through_water_valid(true);
  sample.speed_over_ground_kn(8.0);
  sample.course_over_ground_deg(heading_deg);
  sample.over_ground_valid(true);
  sample.roll_deg(std::numeric_limits<double>::quiet_NaN());
  sample.pitch_deg(std::numeric_limits<double>::quiet_NaN());
  return *ra::from_dds(sample).value;
}

ra::WaveSpectrum storm() {
  sas::dds::WaveSpectrumV1 sample;
  sample.stamp_utc_ns(kStamp);
  sample.source_name("bench-radar");
  sample.source(sas::dds::WAVE_SOURCE_RADAR);
  sample.spectrum_type(sas::dds::SPECTRUM_TYPE_JONSWAP);
  sample.window_start_utc_ns(kStamp - 180'000'000'000LL);
  sample.window_end_utc_ns(kStamp);
  sas::dds::WavePartitionV1 sea;
  sea.kind(sas::dds::WAVE_PARTITION_WIND_SEA);
  sea.hs_m(7.0);
  sea.tp_s(13.0);
  sea.mean_direction_from_deg(0.0);
  sea.spreading_exponent(std::numeric_limits<double>::quiet_NaN());
  sea.jonswap_gamma(3.3);
  sample.partitions().push_back(sea);
  sample.binned_valid(false);
  return *ra::from_dds(sample).value;
}

double nearest_rank(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
  return values[std::max<std::size_t>(rank, 1) - 1];
}

void BM_ServiceEvaluationDefaultConfig(benchmark::State& state) {
  const ra::ServiceConfig config =
      ra::load_service_config(std::string(SAS_SOURCE_DIR) + "/config/service/default.pbtxt");
  const std::unique_ptr<ra::RiskWiring> wiring = ra::wire_risk(config);
  ra::RiskEvaluator& evaluator = *wiring->engine;  // the ensemble, without the polar lookup
  const auto until = Clock::now() + 600s;
  while (!evaluator.status().ready && Clock::now() < until) std::this_thread::sleep_for(50ms);
  if (!evaluator.status().ready) {
    state.SkipWithError("no ship model within 600 s");
    return;
  }
  Clock::time_point began, current_at, first_partial_at;
  evaluator.set_current_risk_callback([&](const ra::RollRisk&) { current_at = Clock::now(); });
  evaluator.set_partial_risk_callback([&](const ra::RollRisk&) {
    if (first_partial_at == Clock::time_point{}) first_partial_at = Clock::now();
  });
  ra::EvaluationInputs inputs;
  inputs.now_ns = kStamp;
  inputs.spectrum = storm();
  inputs.loading = config.initial_loading;
  inputs.parameters = config.risk;
  std::vector<double> current_ms, first_partial_ms, complete_ms, alternatives;
  for (auto _ : state) {
    for (int trigger = 0; trigger < 20; ++trigger) {
      inputs.nav = nav_at(5.0 * trigger);
      current_at = {};
      first_partial_at = {};
      began = Clock::now();
      const std::optional<ra::EvaluationResult> result = evaluator.evaluate(inputs, {});
      const Clock::time_point done = Clock::now();
      if (!result) {
        state.SkipWithError("an evaluation gave no result");
        return;
      }
      const auto ms = [&](Clock::time_point t) {
        return std::chrono::duration<double, std::milli>(t - began).count();
      };
      complete_ms.push_back(ms(done));
      current_ms.push_back(current_at == Clock::time_point{} ? ms(done) : ms(current_at));
      first_partial_ms.push_back(first_partial_at == Clock::time_point{} ? ms(done)
                                                                         : ms(first_partial_at));
      alternatives.push_back(result->risk.alternatives_evaluated);
    }
  }
  state.counters["current_p50_ms"] = nearest_rank(current_ms, 0.5);
  state.counters["current_p99_ms"] = nearest_rank(current_ms, 0.99);
  state.counters["first_alternative_p50_ms"] = nearest_rank(first_partial_ms, 0.5);
  state.counters["first_alternative_p99_ms"] = nearest_rank(first_partial_ms, 0.99);
  state.counters["alternatives_p50_ms"] = nearest_rank(complete_ms, 0.5);
  state.counters["alternatives_p99_ms"] = nearest_rank(complete_ms, 0.99);
  state.counters["live_alternatives_min"] =
      *std::min_element(alternatives.begin(), alternatives.end());
  state.counters["triggers"] = static_cast<double>(complete_ms.size());
}
BENCHMARK(BM_ServiceEvaluationDefaultConfig)->Unit(benchmark::kSecond)->Iterations(1);

// Issue 21: a superseded evaluation stops within 50 ms. The same evaluation is stopped 100,
// 300 and 500 ms (inside the current condition's members) and 1, 2 and 4 s after it began (in
// the alternatives'), each 4 times; the time from the stop request to evaluate()'s return,
// p50 and max over the 24, are counters.
void BM_SupersededEvaluationStops(benchmark::State& state) {
  const ra::ServiceConfig config =
      ra::load_service_config(std::string(SAS_SOURCE_DIR) + "/config/service/default.pbtxt");
  const std::unique_ptr<ra::RiskWiring> wiring = ra::wire_risk(config);
  ra::RiskEvaluator& evaluator = *wiring->engine;
  const auto until = Clock::now() + 600s;
  while (!evaluator.status().ready && Clock::now() < until) std::this_thread::sleep_for(50ms);
  if (!evaluator.status().ready) {
    state.SkipWithError("no ship model within 600 s");
    return;
  }
  ra::EvaluationInputs inputs;
  inputs.now_ns = kStamp;
  inputs.spectrum = storm();
  inputs.loading = config.initial_loading;
  inputs.parameters = config.risk;
  inputs.nav = nav_at(0.0);
  std::vector<double> stop_ms;
  for (auto _ : state) {
    for (const auto after : {100ms, 300ms, 500ms, 1000ms, 2000ms, 4000ms}) {
      for (int repeat = 0; repeat < 4; ++repeat) {
        std::stop_source stop;
        Clock::time_point returned;
        std::jthread run([&] {
          (void)evaluator.evaluate(inputs, stop.get_token());
          returned = Clock::now();
        });
        std::this_thread::sleep_for(after);
        const Clock::time_point requested = Clock::now();
        stop.request_stop();
        run.join();
        stop_ms.push_back(std::chrono::duration<double, std::milli>(returned - requested).count());
      }
    }
  }
  state.counters["stop_p50_ms"] = nearest_rank(stop_ms, 0.5);
  state.counters["stop_max_ms"] = *std::max_element(stop_ms.begin(), stop_ms.end());
  state.counters["stops"] = static_cast<double>(stop_ms.size());
}
BENCHMARK(BM_SupersededEvaluationStops)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
#endif  // SAS_HAVE_RISK
