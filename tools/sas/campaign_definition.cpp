#include "campaign_definition.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "hull_context.h"
#include "polar_campaign.pb.h"
#include "sas/core/check.h"
#include "sas/io/text_proto.h"
#include "sas/io/vessel_loader.h"
#include "value_range.h"

namespace sas::cli {

namespace campaign_definition {

namespace fs = std::filesystem;
namespace pb = sas::campaign::v1;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

// A range as the survey's flags take it ("start:end:step" or "a,b,c"), checked: not empty,
// either values or start/end/step, each value finite and within lowest..highest.
std::string range_text(const pb::ValueRange& range, const std::string& where,
                       const std::string& field, double lowest, double highest,
                       std::vector<double>& values) {
  const bool listed = range.values_size() > 0;
  const bool stepped = range.step() != 0.0 || range.start() != 0.0 || range.end() != 0.0;
  SAS_THROW_UNLESS(listed || stepped, where, ": ", field,
                   " is empty (give values or start, end and step)");
  SAS_THROW_UNLESS(!(listed && stepped), where, ": ", field,
                   " gives both values and start/end/step; give one");
  std::string text;
  if (listed) {
    for (int i = 0; i < range.values_size(); ++i) text += (i ? "," : "") + number(range.values(i));
  } else {
    SAS_THROW_UNLESS(range.step() > 0.0 && std::isfinite(range.step()), where, ": ", field,
                     ".step must be > 0, got ", range.step());
    SAS_THROW_UNLESS(range.end() >= range.start(), where, ": ", field, " is empty: end ",
                     range.end(), " is below start ", range.start());
    text = number(range.start()) + ":" + number(range.end()) + ":" + number(range.step());
  }
  values = parse_range(text, where + ": " + field);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end(),
                           [](double a, double b) { return std::abs(a - b) <= 1e-9; }),
               values.end());
  for (double v : values)
    SAS_THROW_UNLESS(v >= lowest && v <= highest, where, ": ", field, " value ", v, " is outside ",
                     lowest, "..", highest);
  return text;
}

std::vector<std::string> resolve_loadings(const pb::LoadingSelection& selection,
                                          const std::string& vessel_path,
                                          const std::string& where) {
  const hull::Vessel vessel = io::load_vessel(vessel_path);
  const bool by_name = selection.names_size() > 0;
  const bool by_gm = selection.gm_min_m() != 0.0 || selection.gm_max_m() != 0.0;
  SAS_THROW_UNLESS(by_name != by_gm, where,
                   ": loadings: give names or gm_min_m and gm_max_m (exactly one of the two)");
  std::vector<std::string> names;
  if (by_name) {
    for (const std::string& name : selection.names()) {
      try {
        vessel.loading(name);
      } catch (const InputError& error) {
        throw InputError(where + ": loadings.names: " + error.what());
      }
      SAS_THROW_UNLESS(std::find(names.begin(), names.end(), name) == names.end(), where,
                       ": loadings.names lists '", name, "' twice");
      names.push_back(name);
    }
    return names;
  }
  SAS_THROW_UNLESS(selection.gm_max_m() >= selection.gm_min_m(), where,
                   ": loadings is empty: gm_max_m ", selection.gm_max_m(), " is below gm_min_m ",
                   selection.gm_min_m());
  std::string seen;
  for (const hull::LoadingCondition& condition : vessel.loading_conditions) {
    HullOptions options;
    options.vessel_path = vessel_path;
    options.loading_name = condition.name;
    const HullContext context = load_hull_context(options);
    const double gm = context.loading->gm;
    seen += (seen.empty() ? "" : ", ") + condition.name + " " + number(gm) + " m";
    if (gm >= selection.gm_min_m() && gm <= selection.gm_max_m()) names.push_back(condition.name);
  }
  SAS_THROW_UNLESS(!names.empty(), where, ": loadings: no loading of vessel '", vessel.name,
                   "' has GM in ", selection.gm_min_m(), "..", selection.gm_max_m(),
                   " m (its loadings: ", seen, ")");
  return names;
}

}  // namespace campaign_definition

CampaignDefinition read_campaign(const std::string& path) {
  using namespace campaign_definition;
  CampaignDefinition c;
  c.path = fs::absolute(path).lexically_normal().string();
  c.text = io::read_text_file(path, "campaign");
  const std::string where = "campaign " + path;
  pb::Campaign m;
  io::parse_text_proto(c.text, where, m);
  SAS_THROW_UNLESS(m.schema_version() == 1, where, ": schema_version must be 1, got ",
                   m.schema_version());
  SAS_THROW_UNLESS(!m.name().empty(), where, ": name is empty");
  c.name = m.name();
  SAS_THROW_UNLESS(!m.vessel_path().empty(), where, ": vessel_path is empty");
  c.vessel_path = (fs::path(c.path).parent_path() / m.vessel_path()).lexically_normal().string();
  SAS_THROW_UNLESS(fs::exists(c.vessel_path), where, ": vessel_path ", c.vessel_path,
                   " does not exist");

  const pb::SeaStateGrid& sea = m.sea_states();
  c.spectrum = sea.spectrum();
  SAS_THROW_UNLESS(c.spectrum == "jonswap" || c.spectrum == "ittc" || c.spectrum == "pm", where,
                   ": sea_states.spectrum must be jonswap, ittc or pm, got '", c.spectrum, "'");
  SAS_THROW_UNLESS(sea.spreading().empty() || sea.spreading() == "long-crested", where,
                   ": sea_states.spreading '", sea.spreading(),
                   "' is not supported: the survey simulator runs long-crested seas only");
  const double inf = HUGE_VAL;
  c.hs_m = range_text(sea.hs_m(), where, "sea_states.hs_m", 1e-9, inf, c.hs_values);
  c.tp_s = range_text(sea.tp_s(), where, "sea_states.tp_s", 1e-9, inf, c.tp_values);
  if (sea.gamma().values_size() == 0 && sea.gamma().step() == 0.0) {
    c.gamma = "3.3";
    c.gamma_values = {3.3};
  } else {
    c.gamma = range_text(sea.gamma(), where, "sea_states.gamma", 1.0, 10.0, c.gamma_values);
  }
  c.components = sea.components() == 0 ? 41 : sea.components();
  SAS_THROW_UNLESS(c.components <= 100000, where,
                   ": sea_states.components must be within "
                   "1..100000, got ",
                   c.components);

  c.headings_mirrored = m.headings_mirrored();
  c.heading_deg = range_text(m.relative_heading_deg(), where, "relative_heading_deg", 0.0,
                             c.headings_mirrored ? 180.0 : 360.0, c.heading_values);
  c.speed_kn = range_text(m.speed_kn(), where, "speed_kn", 0.0, 60.0, c.speed_values);
  SAS_THROW_UNLESS(m.realisations() >= 1, where, ": realisations must be >= 1, got ",
                   m.realisations());
  c.realisations = m.realisations();
  SAS_THROW_UNLESS(std::isfinite(m.duration_s()) && m.duration_s() > 0.0, where,
                   ": duration_s must be > 0 s, got ", m.duration_s());
  c.duration_s = m.duration_s();
  c.dt_s = m.dt_s() == 0.0 ? 1.0 : m.dt_s();
  SAS_THROW_UNLESS(std::isfinite(c.dt_s) && c.dt_s > 0.0 && c.dt_s < c.duration_s, where,
                   ": dt_s must be > 0 s and below duration_s, got ", c.dt_s);
  c.seed = m.seed() == 0 ? 1 : m.seed();
  c.exceedance_thresholds_deg.assign(m.statistics().exceedance_thresholds_deg().begin(),
                                     m.statistics().exceedance_thresholds_deg().end());
  SAS_THROW_UNLESS(!c.exceedance_thresholds_deg.empty(), where,
                   ": statistics.exceedance_thresholds_deg is empty");
  for (std::size_t i = 0; i < c.exceedance_thresholds_deg.size(); ++i)
    SAS_THROW_UNLESS(
        c.exceedance_thresholds_deg[i] > 0.0 && c.exceedance_thresholds_deg[i] < 90.0 &&
            (i == 0 || c.exceedance_thresholds_deg[i] > c.exceedance_thresholds_deg[i - 1]),
        where, ": statistics.exceedance_thresholds_deg[", i,
        "] must be within 0..90 deg and increasing, got ", c.exceedance_thresholds_deg[i]);
  c.first_exceedance_threshold_deg = m.statistics().first_exceedance_threshold_deg() == 0.0
                                         ? 25.0
                                         : m.statistics().first_exceedance_threshold_deg();
  SAS_THROW_UNLESS(
      c.first_exceedance_threshold_deg > 0.0 && c.first_exceedance_threshold_deg < 90.0, where,
      ": statistics.first_exceedance_threshold_deg must be within 0..90 deg, "
      "got ",
      c.first_exceedance_threshold_deg);
  c.chunks_per_loading = m.chunks_per_loading() == 0 ? 1 : m.chunks_per_loading();
  c.note = m.note();
  SAS_THROW_UNLESS(m.diverged_retries() <= 4, where, ": diverged_retries must be within 0..4, got ",
                   m.diverged_retries());
  c.diverged_retries = m.diverged_retries();
  c.loadings = resolve_loadings(m.loadings(), c.vessel_path, where);
  return c;
}

std::vector<std::string> campaign_survey_arguments(const CampaignDefinition& c,
                                                   const std::string& loading,
                                                   const std::string& out) {
  using campaign_definition::number;
  std::vector<std::string> flags{"--vessel",
                                 c.vessel_path,
                                 "--loading",
                                 loading,
                                 "--spectrum",
                                 c.spectrum,
                                 "--hs",
                                 c.hs_m,
                                 "--tp",
                                 c.tp_s,
                                 "--gamma",
                                 c.gamma,
                                 "--components",
                                 std::to_string(c.components),
                                 "--realisations",
                                 std::to_string(c.realisations),
                                 "--seed",
                                 std::to_string(c.seed),
                                 "--heading",
                                 c.heading_deg,
                                 "--speed-kn",
                                 c.speed_kn,
                                 "--duration",
                                 number(c.duration_s),
                                 "--dt",
                                 number(c.dt_s),
                                 "--threshold",
                                 number(c.first_exceedance_threshold_deg),
                                 "--retry-diverged",
                                 std::to_string(c.diverged_retries),
                                 "--out",
                                 out};
  // A survey of more than a million runs is refused without --force (a mistyped step); a
  // campaign's size is its definition's.
  if (c.runs_per_loading() > 1000000) flags.push_back("--force");
  return flags;
}

std::string campaign_model_settings(const CampaignDefinition& c) {
  using campaign_definition::number;
  return "duration " + number(c.duration_s) + " s, dt " + number(c.dt_s) +
         " s, ikeda damping at 10 deg, " + std::to_string(c.components) + " components, " +
         c.spectrum + ", seed " + std::to_string(c.seed) + ", " + std::to_string(c.realisations) +
         " realisations, diverged runs retried " + std::to_string(c.diverged_retries) +
         " times at dt / 4";
}

}  // namespace sas::cli
