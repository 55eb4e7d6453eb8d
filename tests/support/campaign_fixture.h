// The campaign tests' set-up (issue 22): the CLI tests' box barge with a second, less stiff
// loading (KG 3.15 m against 3 m), a tiny hydrodynamic cache of its own ($SAS_CACHE_DIR in a
// temporary folder) and a small campaign of two loadings x Hs {1, 2} m x Tp {6, 8} s x headings
// 0, 90, 180 (mirrored) x speeds 0, 5 kn x 2 realisations of 60 s.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "barge_vessel.h"

namespace sas::test {

/// A folder with the two-loading barge (vessel/) and its cache (cache/).
class CampaignFolder {
 public:
  explicit CampaignFolder(const std::string& tag)
      : dir_(std::filesystem::temp_directory_path() /
             ("sas_campaign_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir_);
    write_barge_vessel(dir_ / "vessel");
    std::ofstream(dir_ / "vessel" / "vessel.pbtxt", std::ios::app)
        << "loading_conditions { name: \"LC2\" even_keel_draught_m: 3 kg_m: 3.15 "
           "roll_radius_of_gyration_m: 3 pitch_radius_of_gyration_m: 10 "
           "yaw_radius_of_gyration_m: 10 }\n";
    std::filesystem::create_directories(dir_ / "cache");
  }
  ~CampaignFolder() { std::filesystem::remove_all(dir_); }
  CampaignFolder(const CampaignFolder&) = delete;
  CampaignFolder& operator=(const CampaignFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  /// For run_sas: the cache of this folder.
  std::string environment() const { return "SAS_CACHE_DIR=" + (dir_ / "cache").string(); }

  /// The small campaign, with `replace` applied (each "old" -> "new" once), written as `name`.
  std::filesystem::path write_campaign(const std::string& name, const std::string& from = "",
                                       const std::string& to = "") const {
    std::string text = small_campaign();
    if (!from.empty()) text.replace(text.find(from), from.size(), to);
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }

  static std::string small_campaign() {
    return "schema_version: 1\n"
           "name: \"barge_test\"\n"
           "vessel_path: \"vessel\"\n"
           "loadings { names: [\"LC1\", \"LC2\"] }\n"
           "sea_states { spectrum: \"jonswap\" hs_m { start: 1 end: 2 step: 1 } "
           "tp_s { values: [6, 8] } spreading: \"long-crested\" components: 11 }\n"
           "relative_heading_deg { start: 0 end: 180 step: 90 }\n"
           "headings_mirrored: true\n"
           "speed_kn { values: [0, 5] }\n"
           "realisations: 2\n"
           "duration_s: 60\n"
           "dt_s: 0.5\n"
           "statistics { exceedance_thresholds_deg: [2, 5] first_exceedance_threshold_deg: 2 }\n"
           "chunks_per_loading: 2\n";
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace sas::test
