// Polar lookups: the survey's precomputed polar databases (sas/io/polar_database.h, from
// `sas survey`), selected by loading condition, interpolated to the measured sea state and
// laid out on the bridge display's true-heading x speed grid (PolarLookupV1), with the cells the
// live ensemble evaluated filled from it and marked where the two disagree.
//
// SELECTION. A database of the service's vessel whose loading has the name of the current
// loading (the nearest GM among several), else the one with the nearest GM. Within it, the
// polars of the measured spectrum's family (irregular "jonswap" for JONSWAP, "pm" for
// Pierson-Moskowitz, "ittc" for Bretschneider) keyed by (Hs, Tz) when they give Tz, else
// (Hs, Tp); without such polars, regular-wave polars keyed by (wave height, 2 pi / omega),
// looked up with H = Hs and T = Tp (the design-wave proxy: `family` says so).
// INTERPOLATION. Linear in each axis: the sea state between the polars' distinct heights and
// periods (the four corner polars must exist), and inside each polar between its relative
// headings and speeds. Relative headings of a database that covers 0..180 deg only are folded
// (port and starboard alike). NOTHING IS EXTRAPOLATED: a sea state outside the axes, a heading
// or speed outside a polar's, a missing corner or a run that did not finish gives NaN (the
// cell is flagged: no data, provenance none). An axis with one value only matches sea states
// within single_value_tolerance of it (relative).
// LIVE CELLS. Each track of the live ensemble (the current one and the alternatives) fills the
// grid cell nearest to it (within half a grid step) with its expected maximum roll and its
// exceedance probability; live_disagrees is set when it differs from the database's value AT
// THE TRACK (interpolated there, not at the cell centre) by more than the tolerance.
// EXCEEDANCE. A schema-2 database (`sas campaign`) keeps P(max roll > threshold) per cell; the
// lookup's probability is interpolated like the roll where the polars keep the service's roll
// threshold, else NaN.
// GM. A loading whose name no database has is served by the two databases whose GM brackets its
// GM (linear in GM, each interpolated to the sea state first; a cell is NaN where either is).
// Where none brackets it the nearest GM's database is used and the lookup's reason says so.
// STALE DATABASES. A schema-2 database of another model version, or whose fingerprint does not
// match its digest, is refused at load (sas/io/polar_database_file.h polar_database_refusal).
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "sas/io/polar_database.h"
#include "sas/roll_advisor/outputs.h"
#include "sas/roll_advisor/risk_evaluator.h"
#include "sas/roll_advisor/service_config.h"

namespace sas::roll_advisor {

/// Linear interpolation position in an ascending axis: value = (1 - f) axis[i] + f axis[i + 1].
/// For a one-value axis f = 0 and i = 0 when |x - axis[0]| <= tolerance |axis[0]|.
struct AxisPosition {
  bool inside = false;
  std::size_t index = 0;
  double fraction = 0.0;
};
AxisPosition locate(const std::vector<double>& axis, double x, double single_value_tolerance);

/// Bilinear interpolation of a polar's values (row-major by heading, like Polar::max_roll_deg)
/// at relative heading `mu_deg` (0..360, folded when the polar covers 0..180 only) and
/// `speed_kn`. NaN outside the axes or next to a run that did not finish.
double interpolate_polar(const io::Polar& polar, std::span<const double> values, double mu_deg,
                         double speed_kn);

/// The sea state the lookup is for.
struct PolarSeaQuery {
  SpectrumType spectrum_type = SpectrumType::kJonswap;
  double hs_m = 0.0;
  double tp_s = 0.0;
  double tz_s = 0.0;  // of the same spectrum
  double wave_direction_from_rad = 0.0;
};

/// The polars of a database for a sea state, with their interpolation weights.
struct SeaStateBlend {
  std::string family;                    // e.g. "irregular jonswap (Hs, Tz)"
  std::vector<const io::Polar*> polars;  // empty: flagged (reason says why)
  std::vector<double> weights;           // sum 1
  std::string reason;                    // "" when inside
};
SeaStateBlend blend_sea_state(const io::PolarDatabase& db, const PolarSeaQuery& sea,
                              double single_value_tolerance);

/// Expected (mean) and worst maximum roll [deg] at one relative heading and speed, and
/// P(max roll > threshold_deg) where every polar of the blend keeps that threshold; NaN: no data.
struct PolarValue {
  double mean_max_roll_deg = 0.0;
  double worst_max_roll_deg = 0.0;
  double exceedance_probability = 0.0;
};
PolarValue blended_value(const SeaStateBlend& blend, double mu_deg, double speed_kn,
                         double threshold_deg = 0.0);

/// The loaded databases.
class PolarCatalogue {
 public:
  struct Entry {
    std::string name;  // file name
    io::PolarDatabase database;
  };
  /// Reads and checks a database for `vessel`: returns "" when added, else the rejection
  /// (unreadable, invalid, another vessel, more speeds than PolarLookupV1 carries); the
  /// databases loaded before are kept either way.
  std::string load(const std::filesystem::path& path, const std::string& vessel);
  /// As load() for a database in memory. A campaign file adds one entry per loading, named
  /// "FILE (LOADING)"; any loading refused refuses the file.
  std::string add(io::PolarDatabase database, const std::string& name, const std::string& vessel);
  const std::vector<Entry>& entries() const { return entries_; }
  /// See SELECTION; nullptr when there is none.
  const Entry* select(const std::string& loading_name, double gm_m) const;

  /// The databases a loading is served by, with their weights (see GM): the named one; else the
  /// two bracketing `gm_m`; else the nearest (`reason` says it is not interpolated). Empty
  /// without databases.
  struct LoadingBlend {
    std::vector<const Entry*> entries;
    std::vector<double> weights;  // sum 1
    std::string reason;           // "" when named or bracketed
  };
  LoadingBlend blend_loading(const std::string& loading_name, double gm_m) const;

 private:
  std::vector<Entry> entries_;
};

/// The lookup for the current state (see the header comment). `reason` says why the database
/// cells are flagged ("" when they are not).
PolarLookup make_polar_lookup(const PolarCatalogue::Entry& entry, const PolarSeaQuery& sea,
                              const std::vector<LiveTrack>& live, const PolarSettings& settings,
                              std::string* reason = nullptr);

/// The lookup for a loading served by several databases (PolarCatalogue::blend_loading), for
/// the loading `loading_name` of GM `gm_m`. `blend` must not be empty.
PolarLookup make_polar_lookup(const PolarCatalogue::LoadingBlend& blend,
                              const std::string& loading_name, double gm_m,
                              const PolarSeaQuery& sea, const std::vector<LiveTrack>& live,
                              const PolarSettings& settings, std::string* reason = nullptr);

}  // namespace sas::roll_advisor
