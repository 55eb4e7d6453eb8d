// The merge of a campaign: each loading's survey chunks (tools/sas/survey_cluster.h) into that
// loading's polar database with the per-cell statistics (tools/sas/survey_polar.h), its
// fingerprint (vessel, loading and its mass properties, model version and settings, hydrodynamic
// database) and the campaign's axes, all in one campaign database (sas/io/polar_database_file.h),
// written to a temporary file and renamed.
#pragma once

#include <cstddef>
#include <string>

#include "campaign_definition.h"
#include "campaign_manifest.h"

namespace sas::cli {

struct CampaignMergeResult {
  std::size_t polars = 0;
  std::size_t runs = 0;
  std::size_t cells_without_result = 0;  ///< NaN cells (a diverged realisation)
  double max_roll_deg = 0.0;
};

/// Throws sas::InputError naming the chunks not finished, a chunk of another survey, or a
/// database that cannot be written.
CampaignMergeResult merge_campaign(const CampaignManifest& manifest,
                                   const CampaignDefinition& campaign, const std::string& out);

}  // namespace sas::cli
