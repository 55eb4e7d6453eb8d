// The campaign's manifest (JSON, schema "sas.campaign.manifest.v1"), written by `sas campaign
// plan` beside one survey manifest per loading (DIR/<loading>/manifest.json,
// tools/sas/survey_cluster.h). Campaign chunk I is survey chunk I mod chunks_per_loading of
// loading I / chunks_per_loading: one index over every loading for a Slurm array or an Indexed
// Job. The campaign file's digest is kept, so that a run or merge against an edited campaign is
// refused instead of mixing two campaigns in one database.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace sas::cli {

struct CampaignManifest {
  std::string campaign_path;  // absolute
  std::string campaign_digest;
  std::string out;  // absolute
  std::vector<std::string> loadings;
  std::size_t chunks_per_loading = 1;
  std::size_t runs = 0;

  std::size_t chunks() const { return loadings.size() * chunks_per_loading; }
  std::string survey_manifest(std::size_t loading) const;  ///< out/<loading>/manifest.json
};

/// FNV-1a 64 of a campaign file's text, 16 hex digits.
std::string campaign_digest(const std::string& text);

void write_campaign_manifest(const std::string& path, const CampaignManifest& manifest);

/// Throws sas::InputError naming the file and the key on a missing or malformed manifest.
CampaignManifest read_campaign_manifest(const std::string& path);

/// Throws sas::InputError when the campaign file is gone or its text no longer has the
/// manifest's digest.
void check_campaign_unchanged(const CampaignManifest& manifest, const std::string& manifest_path);

}  // namespace sas::cli
