// The polar database in memory: the survey's maximum roll over heading x speed for one vessel
// and loading condition, one polar per sea state (idl/polar_database.proto, schema
// sas.polar.v1). Plain data: written by `sas survey`, drawn by `sas polar`, looked up by the
// onboard service. Units in the names where they are not SI.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sas::io {

struct PolarSeaState {
  enum class Kind { regular, irregular };
  Kind kind = Kind::regular;
  // Regular waves.
  double lambda_over_lpp = 0.0;
  double wave_height_m = 0.0;  // crest to trough
  double wave_frequency_rad_s = 0.0;
  // Irregular seas.
  std::string spectrum;  // "jonswap", "ittc", "pm"
  double hs_m = 0.0;
  double tz_s = 0.0;  // 0 when Tp was given
  double tp_s = 0.0;
  double gamma = 0.0;
  std::uint32_t components = 0;
  std::uint32_t realisations = 0;
};

struct PolarProvenance {
  std::string created_utc;  // ISO 8601
  std::string software_version;
  std::string command_line;
  std::string hydro_fingerprint;
  double duration_s = 0.0;
  double dt_s = 0.0;
  std::string damping;
  double damping_multiplier = 1.0;
};

/// One polar. Values row-major by heading: index = ih * speed_kn.size() + is. Relative heading:
/// 180 deg head seas, 0 following. NaN: the run did not finish.
struct Polar {
  PolarSeaState sea_state;
  std::vector<double> heading_deg;
  std::vector<double> speed_kn;
  std::vector<double> max_roll_deg;          // worst over realisations
  std::vector<double> mean_max_roll_deg;     // mean over realisations
  std::vector<double> significant_roll_deg;  // of the worst realisation
  std::vector<bool> capsized;
  // Schema 2 (each empty or headings x speeds values; see idl/polar_database.proto).
  std::vector<double> p95_max_roll_deg;          // 95th percentile of the maximum
  std::vector<double> exceedance_threshold_deg;  // increasing, > 0
  std::vector<double> exceedance_probability;    // thresholds x cells, row-major by threshold
  std::vector<double> first_exceedance_s;        // earliest over realisations; NaN: never
  double first_exceedance_threshold_deg = 0.0;
  std::vector<std::uint32_t> realisations_finished;  // per cell; a diverged one is left out

  double at(std::size_t heading_index, std::size_t speed_index) const {
    return max_roll_deg[heading_index * speed_kn.size() + speed_index];
  }
};

/// The simulator's model version a schema-2 database was computed with; a reader refuses a
/// database of another version (its polars are stale). Change it when a model change alters the
/// survey's rolls.
inline constexpr const char* kPolarModelVersion = "sas-roll-2026-12-24";

/// What a database was computed for (schema 2); all empty in a schema-1 file.
struct PolarFingerprint {
  std::string vessel;
  std::string loading;
  std::string model_version;
  std::string model_settings;
  std::string hydro_fingerprint;
  std::string loading_properties;
  std::string digest;  // 16 hex digits over the fields above (polar_fingerprint_digest)
};

/// The campaign a database came from (schema 2; empty name: not from a campaign).
struct PolarCampaignAxes {
  std::string name;
  std::string definition;
  std::vector<double> hs_m, tp_s, gamma;
  std::string spectrum;
  bool headings_mirrored = false;
  std::uint32_t realisations = 0;
};

struct PolarDatabase {
  static constexpr std::uint32_t kSchemaVersion = 2;
  static constexpr std::uint32_t kOldestSchemaVersion = 1;
  std::string vessel;
  std::string loading;
  double displacement_t = 0.0;
  double gm_m = 0.0;
  double kg_m = 0.0;
  double lpp_m = 0.0;
  double natural_roll_period_s = 0.0;
  PolarProvenance provenance;
  std::vector<Polar> polars;
  PolarFingerprint fingerprint;
  PolarCampaignAxes campaign;
};

/// A campaign database: one PolarDatabase per loading of one vessel, in one file.
struct PolarCampaignDatabase {
  std::string vessel;
  PolarCampaignAxes campaign;
  std::vector<PolarDatabase> loadings;
};

}  // namespace sas::io
