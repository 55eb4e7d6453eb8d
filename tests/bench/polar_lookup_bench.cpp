// The onboard lookup of a campaign database (issue 22; target < 10 ms for a full polar): the
// sea-state blend, interpolation and layout of every true heading (5 deg) x speed of the bundled
// campaign's dimensions (LC1 and LC2, JONSWAP Hs 2-10 m x Tp 8-18 s, 19 relative headings x 11
// speeds, with P(exceed)), for a loading served by name and for one interpolated in GM between
// the two; and the bundled file itself when it is there (config/polars/c11_sea_states.pb). The
// databases are made in memory (bilinear values), so the bench runs without the artefact.
#if __has_include("sas/roll_advisor/polar_guidance.h")
#include <benchmark/benchmark.h>

#include <filesystem>

#include "sas/core/units.h"
#include "sas/roll_advisor/polar_guidance.h"

namespace {

using namespace sas;
using namespace sas::roll_advisor;

io::PolarDatabase campaign_loading(const std::string& loading, double gm) {
  io::PolarDatabase db;
  db.vessel = "c11";
  db.loading = loading;
  db.gm_m = gm;
  for (double hs = 2.0; hs <= 10.0; hs += 2.0) {
    for (double tp = 8.0; tp <= 18.0; tp += 2.0) {
      io::Polar polar;
      polar.sea_state.kind = io::PolarSeaState::Kind::irregular;
      polar.sea_state.spectrum = "jonswap";
      polar.sea_state.hs_m = hs;
      polar.sea_state.tp_s = tp;
      for (double mu = 0.0; mu <= 180.0; mu += 10.0) polar.heading_deg.push_back(mu);
      for (double u = 0.0; u <= 20.0; u += 2.0) polar.speed_kn.push_back(u);
      polar.exceedance_threshold_deg = {15.0, 25.0, 35.0};
      for (double mu : polar.heading_deg)
        for (double u : polar.speed_kn)
          polar.max_roll_deg.push_back(hs * (1.0 + mu / 90.0) + 0.1 * u + tp / 10.0);
      polar.mean_max_roll_deg = polar.max_roll_deg;
      for (int k = 0; k < 3; ++k)
        for (double v : polar.max_roll_deg) polar.exceedance_probability.push_back(v / 60.0);
      db.polars.push_back(std::move(polar));
    }
  }
  return db;
}

const PolarCatalogue& catalogue() {
  static const PolarCatalogue instance = [] {
    PolarCatalogue c;
    c.add(campaign_loading("LC1", 1.973), "bench (LC1)", "c11");
    c.add(campaign_loading("LC2", 0.987), "bench (LC2)", "c11");
    return c;
  }();
  return instance;
}

PolarSettings settings() {
  PolarSettings s;
  s.roll_threshold_rad = deg_to_rad(25.0);
  s.disagreement_tolerance_rad = deg_to_rad(5.0);
  s.heading_step_rad = deg_to_rad(5.0);
  s.single_value_tolerance = 0.05;
  return s;
}

PolarSeaQuery storm() {
  PolarSeaQuery q;
  q.hs_m = 7.0;
  q.tp_s = 13.0;
  q.wave_direction_from_rad = 0.3;
  return q;
}

void run(benchmark::State& state, const PolarCatalogue& c, const std::string& loading, double gm) {
  std::size_t cells = 0;
  for (auto _ : state) {
    const PolarCatalogue::LoadingBlend blend = c.blend_loading(loading, gm);
    const PolarLookup lookup = make_polar_lookup(blend, loading, gm, storm(), {}, settings());
    cells = lookup.cells.size();
    benchmark::DoNotOptimize(lookup.cells.data());
  }
  state.counters["cells"] = static_cast<double>(cells);
}

void FullPolarLookupByName(benchmark::State& state) { run(state, catalogue(), "LC1", 1.973); }
BENCHMARK(FullPolarLookupByName)->Unit(benchmark::kMillisecond);

void FullPolarLookupInterpolatedInGm(benchmark::State& state) {
  run(state, catalogue(), "intermediate", 1.5);
}
BENCHMARK(FullPolarLookupInterpolatedInGm)->Unit(benchmark::kMillisecond);

void FullPolarLookupOfTheBundledCampaign(benchmark::State& state) {
  static PolarCatalogue bundled;
  static const std::string refusal = bundled.load(
      std::filesystem::path(SAS_SOURCE_DIR) / "config/polars/c11_sea_states.pb", "c11");
  if (!refusal.empty()) {
    state.SkipWithError(refusal.c_str());
    return;
  }
  run(state, bundled, "LC1", 1.973);
}
BENCHMARK(FullPolarLookupOfTheBundledCampaign)->Unit(benchmark::kMillisecond);

}  // namespace
#endif
