#include "campaign_merge.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "sas/core/check.h"
#include "sas/io/polar_database_file.h"
#include "survey_cluster.h"
#include "survey_polar.h"
#include "survey_session.h"

namespace sas::cli {

namespace campaign_merge {

std::string loading_properties(const SurveyInputs& inputs) {
  const hull::ResolvedLoading& loading = *inputs.hull.loading;
  const hull::LoadingCondition& config = inputs.hull.vessel->loading(loading.name);
  char text[256];
  std::snprintf(text, sizeof text,
                "displacement %.6g t, GM %.6g m, KG %.6g m, radii of gyration %.6g %.6g %.6g m",
                loading.mass.mass / 1000.0, loading.gm, loading.mass.centre_of_gravity.z(),
                config.roll_radius_of_gyration.value_or(0.0),
                config.pitch_radius_of_gyration.value_or(0.0),
                config.yaw_radius_of_gyration.value_or(0.0));
  return text;
}

}  // namespace campaign_merge

CampaignMergeResult merge_campaign(const CampaignManifest& m, const CampaignDefinition& c,
                                   const std::string& out) {
  using namespace campaign_merge;
  io::PolarCampaignDatabase campaign_db;
  io::PolarCampaignAxes& axes = campaign_db.campaign;
  axes.name = c.name;
  axes.definition = c.text;
  axes.hs_m = c.hs_values;
  axes.tp_s = c.tp_values;
  axes.gamma = c.gamma_values;
  axes.spectrum = c.spectrum;
  axes.headings_mirrored = c.headings_mirrored;
  axes.realisations = c.realisations;
  CampaignMergeResult result;
  for (std::size_t l = 0; l < m.loadings.size(); ++l) {
    const MergedSurvey merged = merged_survey(m.survey_manifest(l));
    const std::unique_ptr<const SurveyInputs> inputs = load_survey_inputs(merged.options);
    io::PolarDatabase db = survey_polar_database(
        inputs->context, merged.spec, merged.rows,
        {"sas campaign merge --manifest " + m.survey_manifest(l), inputs->fingerprint},
        c.exceedance_thresholds_deg);
    io::PolarFingerprint& f = db.fingerprint;
    f.vessel = db.vessel;
    f.loading = db.loading;
    f.model_version = io::kPolarModelVersion;
    f.model_settings = campaign_model_settings(c);
    f.hydro_fingerprint = inputs->fingerprint;
    f.loading_properties = loading_properties(*inputs);
    f.digest = io::polar_fingerprint_digest(f);
    db.campaign = axes;
    campaign_db.vessel = db.vessel;
    result.runs += merged.rows.size();
    for (const io::Polar& polar : db.polars) {
      ++result.polars;
      for (const double roll : polar.max_roll_deg) {
        if (std::isnan(roll))
          ++result.cells_without_result;
        else
          result.max_roll_deg = std::max(result.max_roll_deg, roll);
      }
    }
    campaign_db.loadings.push_back(std::move(db));
  }
  const std::string partial = out + ".partial";
  io::write_polar_campaign_database(partial, campaign_db);
  std::filesystem::rename(partial, out);
  return result;
}

}  // namespace sas::cli
