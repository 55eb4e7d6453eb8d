#include "survey_polar.h"

#include <cmath>
#include <limits>

#include "sas/core/units.h"
#include "sas/survey/cell_statistics.h"
#include "sas/survey/run_enumeration.h"

namespace sas::cli {

namespace survey_polar {

io::PolarSeaState polar_sea_state(const survey::SurveySeaState& state,
                                  const survey::SurveySpec& spec, double lpp, const Water& water) {
  io::PolarSeaState out;
  if (state.regular) {
    out.kind = io::PolarSeaState::Kind::regular;
    out.lambda_over_lpp = state.regular->lambda_over_lpp;
    out.wave_height_m = state.regular->height_m;
    // Deep water: omega^2 = g k.
    out.wave_frequency_rad_s =
        std::sqrt(water.gravity * 2.0 * kPi / (state.regular->lambda_over_lpp * lpp));
    return out;
  }
  const survey::IrregularSea& sea = *state.irregular;
  out.kind = io::PolarSeaState::Kind::irregular;
  out.spectrum = sea.spectrum;
  out.hs_m = sea.hs_m;
  out.tz_s = sea.tz_s.value_or(0.0);
  out.tp_s = survey::make_spectrum(sea)->tp();
  out.gamma = sea.spectrum == "jonswap" ? sea.gamma : 0.0;
  out.components = static_cast<std::uint32_t>(sea.components);
  out.realisations = static_cast<std::uint32_t>(spec.realisation_count());
  return out;
}

std::string damping_description(const survey::DampingSettings& d) {
  if (d.model == survey::ViscousDamping::kNone) return "none";
  char text[128];
  if (d.iterate)
    std::snprintf(text, sizeof text, "ikeda iterated %.3g deg%s", rad_to_deg(d.precision),
                  d.first_guesses ? " from table" : "");
  else
    std::snprintf(text, sizeof text, "ikeda at %.3g deg", rad_to_deg(d.amplitude));
  return text;
}

}  // namespace survey_polar

io::PolarDatabase survey_polar_database(const survey::CaseContext& context,
                                        const survey::SurveySpec& spec,
                                        const std::vector<ReportRow>& rows,
                                        const PolarProvenanceInput& provenance,
                                        std::vector<double> exceedance_thresholds_deg) {
  using namespace survey_polar;
  const hull::Vessel& vessel = *context.vessel;
  const hull::ResolvedLoading& loading = *context.loading;
  io::PolarDatabase db;
  db.vessel = vessel.name;
  db.loading = loading.name;
  db.displacement_t = loading.mass.mass / 1000.0;
  db.gm_m = loading.gm;
  db.kg_m = loading.mass.centre_of_gravity.z();
  db.lpp_m = vessel.particulars.lpp;
  db.natural_roll_period_s = 2.0 * kPi / context.roll_frequency;
  io::PolarProvenance& p = db.provenance;
  p.created_utc = utc_now();
  p.software_version = "0.1.0";
  p.command_line = provenance.command_line;
  p.hydro_fingerprint = provenance.hydro_fingerprint;
  p.duration_s = spec.settings.integration.duration;
  p.dt_s = spec.settings.integration.time_step;
  p.damping = damping_description(spec.settings.damping);
  p.damping_multiplier = spec.settings.damping.multiplier;

  const std::size_t headings = spec.heading_deg.size(), speeds = spec.speed_kn.size();
  const std::size_t cells = headings * speeds, realisations = spec.realisation_count();
  const std::size_t states = spec.sea_state_count();
  // The rows of each run index (the report may be in any order).
  std::vector<const ReportRow*> by_index(spec.run_count(), nullptr);
  for (const ReportRow& row : rows)
    if (row.index < by_index.size()) by_index[row.index] = &row;

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double run_threshold_deg = rad_to_deg(spec.settings.integration.threshold);
  if (exceedance_thresholds_deg.empty()) exceedance_thresholds_deg = {run_threshold_deg};
  const std::size_t thresholds = exceedance_thresholds_deg.size();
  const std::vector<survey::SurveySeaState> sea = survey::sea_states(spec);
  for (std::size_t s = 0; s < states; ++s) {
    io::Polar polar;
    polar.sea_state = polar_sea_state(sea[s], spec, vessel.particulars.lpp, vessel.water);
    polar.heading_deg = spec.heading_deg;
    polar.speed_kn = spec.speed_kn;
    polar.max_roll_deg.assign(cells, nan);
    polar.mean_max_roll_deg.assign(cells, nan);
    polar.significant_roll_deg.assign(cells, nan);
    polar.capsized.assign(cells, false);
    polar.p95_max_roll_deg.assign(cells, nan);
    polar.exceedance_threshold_deg = exceedance_thresholds_deg;
    polar.exceedance_probability.assign(thresholds * cells, nan);
    polar.first_exceedance_s.assign(cells, nan);
    polar.first_exceedance_threshold_deg = run_threshold_deg;
    std::vector<double> maxima;
    std::vector<std::optional<double>> first;
    polar.realisations_finished.assign(cells, 0);
    // A capsized realisation counts at the angle of vanishing stability: the integration stops
    // at the first step beyond it, and what that step overshoots is not a roll angle.
    const double capsize_deg = rad_to_deg(context.capsize_roll);
    for (std::size_t cell = 0; cell < cells; ++cell) {
      // The realisations that finished (a diverged one is left out and counted); a missing row
      // leaves the cell unknown.
      const ReportRow* worst = nullptr;
      double worst_value = 0.0;
      bool complete = true;
      maxima.clear();
      first.clear();
      for (std::size_t r = 0; r < realisations; ++r) {
        const ReportRow* row = by_index[(s * cells + cell) * realisations + r];
        if (!row) {
          complete = false;
          break;
        }
        if (row->terminal_state == "diverged" || !std::isfinite(row->max_roll_deg)) continue;
        const bool capsized = row->terminal_state == "capsized";
        maxima.push_back(capsized ? capsize_deg : row->max_roll_deg);
        first.push_back(row->first_exceedance_s);
        if (!worst || maxima.back() > worst_value) {
          worst = row;
          worst_value = maxima.back();
        }
        if (capsized) polar.capsized[cell] = true;
      }
      if (!complete || !worst) continue;
      const survey::CellStatistics stats =
          survey::cell_statistics(maxima, first, exceedance_thresholds_deg);
      polar.realisations_finished[cell] = static_cast<std::uint32_t>(maxima.size());
      polar.max_roll_deg[cell] = stats.max_deg;
      polar.mean_max_roll_deg[cell] = stats.mean_deg;
      polar.significant_roll_deg[cell] = worst->significant_roll_deg;
      polar.p95_max_roll_deg[cell] = stats.p95_deg;
      for (std::size_t k = 0; k < thresholds; ++k)
        polar.exceedance_probability[k * cells + cell] = stats.exceedance_probability[k];
      polar.first_exceedance_s[cell] = stats.first_exceedance_s.value_or(nan);
    }
    db.polars.push_back(std::move(polar));
  }
  return db;
}

}  // namespace sas::cli
