// The roll-risk ensemble on the C11 proxy (LC1): one member (a 600 s horizon at 1 s steps, 41
// wave components, the model built for its own realisation and run), and an ensemble on two
// threads, from which the ensemble size that fits a 1 s and a 10 s budget on two cores
// follows. A member's cost is the hull pressure model's force evaluation (4 per step: the
// decay factors, the Smith sums and one clip per station) and the Smith-correction table
// rows its roll reaches (evaluated for its own components from the heading's shared series in
// the wave number, integrated once per heading: the repeated member here finds them made).
#include <benchmark/benchmark.h>

#include <atomic>
#include <optional>
#include <thread>

#include "sas/core/units.h"
#include "sas/hull/loading.h"
#include "sas/io/vessel_loader.h"
#include "sas/risk/roll_ensemble.h"

namespace {

using namespace sas;

struct C11Risk {
  hull::Vessel vessel = io::load_vessel(std::string(SAS_SOURCE_DIR) + "/config/vessels/c11");
  hull::ResolvedLoading loading = hull::resolve_loading(vessel, vessel.loading("LC1"));
  strip::HydroDatabase db = [this] {
    strip::HydroGrid grid;
    for (double w = 0.2; w <= 1.21; w += 0.1) grid.omega.push_back(w);
    grid.speeds = {0.0, kn_to_m_s(8.0)};
    grid.headings = {0.0, kPi};
    grid.heels = {0.0};
    grid.frank.panels_per_arc = 12;
    return strip::build_hydro_database(vessel, loading, vessel.loading("LC1"), grid, 2);
  }();
  risk::AssessedShip ship{vessel, loading, vessel.loading("LC1"), db};
};

const C11Risk& c11() {
  static const C11Risk instance;
  return instance;
}

// The parametric-roll head sea of tests/unit/risk/c11_parametric_risk_test.cpp.
risk::AssessedCondition head_sea() {
  risk::MeasuredSea sea;
  sea.hs = 8.0;
  sea.tp = 13.0;
  sea.gamma = 7.0;
  return {sea, {0.0, kn_to_m_s(5.6)}};
}

risk::EnsembleSettings settings(std::size_t members) {
  risk::EnsembleSettings s;
  s.horizon = 600.0;
  s.time_step = 1.0;
  s.members = members;
  return s;
}

void BM_RollRiskMember600s(benchmark::State& state) {
  const std::vector<risk::EnsembleJob> jobs =
      risk::plan_ensemble(c11().ship, head_sea(), settings(1));
  for (auto _ : state) benchmark::DoNotOptimize(jobs[0].run());
  // Members are independent: two cores run two at a time.
  state.counters["members_in_1s_on_2_cores"] =
      benchmark::Counter(2.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["members_in_10s_on_2_cores"] =
      benchmark::Counter(20.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RollRiskMember600s)->Unit(benchmark::kMillisecond)->UseRealTime();

// Four members on two threads: checks that two cores give twice the members.
void BM_RollRiskEnsembleOf4On2Threads(benchmark::State& state) {
  const std::vector<risk::EnsembleJob> jobs =
      risk::plan_ensemble(c11().ship, head_sea(), settings(4));
  for (auto _ : state) {
    std::jthread a([&] {
      benchmark::DoNotOptimize(jobs[0].run());
      benchmark::DoNotOptimize(jobs[2].run());
    });
    std::jthread b([&] {
      benchmark::DoNotOptimize(jobs[1].run());
      benchmark::DoNotOptimize(jobs[3].run());
    });
  }
  state.counters["members_per_s"] =
      benchmark::Counter(4.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RollRiskEnsembleOf4On2Threads)->Unit(benchmark::kMillisecond)->UseRealTime();

// The current condition as default.pbtxt asks for it: 20 members of 600 s on two threads, on a
// heading the ship has not assessed before (a new AssessedShip, so its Smith wave-number table
// is integrated within the iteration, as after a course change) or has (arg 1: the table
// kept from the last iteration, as for a new spectrum on a steady course).
void BM_RollRiskCurrentCondition20MembersOn2Threads(benchmark::State& state) {
  const bool warm = state.range(0) == 1;
  const C11Risk& c = c11();
  std::optional<risk::AssessedShip> ship;
  ship.emplace(c.vessel, c.loading, c.vessel.loading("LC1"), c.db);
  for (auto _ : state) {
    if (!warm) {
      state.PauseTiming();
      ship.emplace(c.vessel, c.loading, c.vessel.loading("LC1"), c.db);
      state.ResumeTiming();
    }
    const std::vector<risk::EnsembleJob> jobs =
        risk::plan_ensemble(*ship, head_sea(), settings(20));
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      for (std::size_t i; (i = next.fetch_add(1)) < jobs.size();)
        benchmark::DoNotOptimize(jobs[i].run());
    };
    std::jthread a(work), b(work);
  }
}
BENCHMARK(BM_RollRiskCurrentCondition20MembersOn2Threads)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
