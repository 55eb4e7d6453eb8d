// A polar campaign's definition (idl/polar_campaign.proto, protobuf text) read, checked and
// expanded: its loadings resolved against the vessel, its axes into values, and, per loading,
// the `sas survey` flags of that loading's survey (a campaign chunk is a chunk of one of these
// surveys: tools/sas/survey_cluster.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sas::cli {

struct CampaignDefinition {
  std::string path;  // absolute
  std::string text;  // the file as read (kept in the database)
  std::string name;
  std::string vessel_path;  // absolute
  std::vector<std::string> loadings;
  std::string spectrum;
  std::string hs_m, tp_s, gamma, heading_deg, speed_kn;  // as survey ranges
  std::vector<double> hs_values, tp_values, gamma_values, heading_values, speed_values;
  bool headings_mirrored = false;
  unsigned realisations = 1;
  unsigned components = 41;
  double duration_s = 0.0;
  double dt_s = 1.0;
  std::uint64_t seed = 1;
  std::vector<double> exceedance_thresholds_deg;
  double first_exceedance_threshold_deg = 25.0;
  unsigned chunks_per_loading = 1;
  unsigned diverged_retries = 0;
  std::string note;

  std::size_t sea_states() const {
    return hs_values.size() * tp_values.size() * gamma_values.size();
  }
  std::size_t runs_per_loading() const {
    return sea_states() * heading_values.size() * speed_values.size() * realisations;
  }
  std::size_t runs() const { return runs_per_loading() * loadings.size(); }
};

/// Reads and checks `path`. Throws sas::InputError naming the file and the field (and value) on
/// a parse error, an empty or inverted range, a value out of its range, an unknown loading, a GM
/// range that selects none, short-crested seas, or mirrored headings beyond 180 deg. Loads the
/// vessel (hydrostatics only) to resolve the loadings.
CampaignDefinition read_campaign(const std::string& path);

/// The `sas survey` flags of `loading`'s survey with results in `out` (absolute paths).
std::vector<std::string> campaign_survey_arguments(const CampaignDefinition& campaign,
                                                   const std::string& loading,
                                                   const std::string& out);

/// The model settings that change results, as the database's fingerprint records them.
std::string campaign_model_settings(const CampaignDefinition& campaign);

}  // namespace sas::cli
