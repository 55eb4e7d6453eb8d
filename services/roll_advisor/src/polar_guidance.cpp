#include "sas/roll_advisor/polar_guidance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "sas/core/check.h"
#include "sas/core/constants.h"
#include "sas/core/conventions.h"
#include "sas/core/units.h"
#include "sas/io/polar_database_file.h"

namespace sas::roll_advisor {

namespace {

constexpr std::size_t kMaxSpeeds = 32;     // PolarLookupV1 speeds_kn bound
constexpr std::size_t kMaxHeadings = 180;  // PolarLookupV1 headings_deg bound

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

const char* family_spectrum(SpectrumType type) {
  switch (type) {
    case SpectrumType::kJonswap:
      return "jonswap";
    case SpectrumType::kPiersonMoskowitz:
      return "pm";
    case SpectrumType::kBretschneider:
      return "ittc";
    case SpectrumType::kBinned:
      break;
  }
  return "";
}

// A polar's key in the sea-state plane: (height, period) for its family.
struct Key {
  double height = 0.0;
  double period = 0.0;
};

}  // namespace

AxisPosition locate(const std::vector<double>& axis, double x, double single_value_tolerance) {
  AxisPosition out;
  if (axis.empty() || !std::isfinite(x)) return out;
  if (axis.size() == 1) {
    out.inside = std::abs(x - axis[0]) <= single_value_tolerance * std::abs(axis[0]);
    return out;
  }
  if (x < axis.front() || x > axis.back()) return out;
  // The bracket [axis[i], axis[i + 1]] holding x; the top end belongs to the last bracket.
  const auto upper = std::upper_bound(axis.begin(), axis.end(), x);
  std::size_t i = static_cast<std::size_t>(upper - axis.begin());
  i = std::min(i == 0 ? 0 : i - 1, axis.size() - 2);
  out.inside = true;
  out.index = i;
  out.fraction = (x - axis[i]) / (axis[i + 1] - axis[i]);
  return out;
}

double interpolate_polar(const io::Polar& polar, std::span<const double> values, double mu_deg,
                         double speed_kn) {
  if (values.size() != polar.heading_deg.size() * polar.speed_kn.size()) return kNaN;
  double mu = std::fmod(mu_deg, 360.0);
  if (mu < 0.0) mu += 360.0;
  if (polar.heading_deg.back() <= 180.0 && mu > 180.0) mu = 360.0 - mu;  // port = starboard
  // Exact axis values only on one-value axes (no tolerance inside the polar).
  const AxisPosition h = locate(polar.heading_deg, mu, 0.0);
  const AxisPosition s = locate(polar.speed_kn, speed_kn, 0.0);
  if (!h.inside || !s.inside) return kNaN;
  const std::size_t n_speed = polar.speed_kn.size();
  const auto at = [&](std::size_t ih, std::size_t is) { return values[ih * n_speed + is]; };
  const std::size_t h1 = polar.heading_deg.size() > 1 ? h.index + 1 : h.index;
  const std::size_t s1 = n_speed > 1 ? s.index + 1 : s.index;
  // Corners with zero weight do not count, so a NaN next to an exact hit does not spoil it.
  double sum = 0.0;
  for (const auto& [ih, is, w] :
       {std::tuple{h.index, s.index, (1.0 - h.fraction) * (1.0 - s.fraction)},
        std::tuple{h1, s.index, h.fraction * (1.0 - s.fraction)},
        std::tuple{h.index, s1, (1.0 - h.fraction) * s.fraction},
        std::tuple{h1, s1, h.fraction * s.fraction}}) {
    if (w == 0.0) continue;
    const double v = at(ih, is);
    if (std::isnan(v)) return kNaN;
    sum += w * v;
  }
  return sum;
}

SeaStateBlend blend_sea_state(const io::PolarDatabase& db, const PolarSeaQuery& sea,
                              double single_value_tolerance) {
  SeaStateBlend out;
  // The family: irregular polars of the spectrum's name, else regular ones.
  const std::string spectrum = family_spectrum(sea.spectrum_type);
  std::vector<const io::Polar*> family;
  for (const io::Polar& polar : db.polars) {
    if (polar.sea_state.kind == io::PolarSeaState::Kind::irregular &&
        polar.sea_state.spectrum == spectrum)
      family.push_back(&polar);
  }
  bool regular = false;
  if (family.empty()) {
    for (const io::Polar& polar : db.polars) {
      if (polar.sea_state.kind == io::PolarSeaState::Kind::regular) family.push_back(&polar);
    }
    regular = true;
  }
  if (family.empty()) {
    out.reason = "no polar of the " + (spectrum.empty() ? std::string("binned") : spectrum) +
                 " spectrum or of regular waves";
    return out;
  }
  // Keys: irregular by Tz when the polars give it (tz_s > 0), else Tp; regular by 2 pi / omega.
  const bool by_tz = !regular && family.front()->sea_state.tz_s > 0.0;
  const auto key = [&](const io::Polar& polar) {
    const io::PolarSeaState& s = polar.sea_state;
    if (regular) return Key{s.wave_height_m, 2.0 * kPi / s.wave_frequency_rad_s};
    return Key{s.hs_m, by_tz ? s.tz_s : s.tp_s};
  };
  out.family = regular ? "regular waves (H = Hs, T = Tp)"
                       : "irregular " + spectrum + (by_tz ? " (Hs, Tz)" : " (Hs, Tp)");
  const Key query{sea.hs_m, by_tz ? sea.tz_s : sea.tp_s};
  std::vector<double> heights, periods;
  for (const io::Polar* polar : family) {
    heights.push_back(key(*polar).height);
    periods.push_back(key(*polar).period);
  }
  for (std::vector<double>* axis : {&heights, &periods}) {
    std::sort(axis->begin(), axis->end());
    axis->erase(std::unique(axis->begin(), axis->end()), axis->end());
  }
  const AxisPosition h = locate(heights, query.height, single_value_tolerance);
  const AxisPosition t = locate(periods, query.period, single_value_tolerance);
  const char* period_name = regular ? "T" : (by_tz ? "Tz" : "Tp");
  if (!h.inside || !t.inside) {
    out.reason = std::string("sea state outside the database (") + out.family +
                 "): " + (regular ? "H " : "Hs ") + number(query.height) + " m, " + period_name +
                 " " + number(query.period) + " s; the database has " + number(heights.front()) +
                 ".." + number(heights.back()) + " m, " + number(periods.front()) + ".." +
                 number(periods.back()) + " s";
    return out;
  }
  const auto find = [&](double height, double period) -> const io::Polar* {
    for (const io::Polar* polar : family) {
      if (key(*polar).height == height && key(*polar).period == period) return polar;
    }
    return nullptr;
  };
  const std::size_t h1 = heights.size() > 1 ? h.index + 1 : h.index;
  const std::size_t t1 = periods.size() > 1 ? t.index + 1 : t.index;
  for (const auto& [ih, it, w] :
       {std::tuple{h.index, t.index, (1.0 - h.fraction) * (1.0 - t.fraction)},
        std::tuple{h1, t.index, h.fraction * (1.0 - t.fraction)},
        std::tuple{h.index, t1, (1.0 - h.fraction) * t.fraction},
        std::tuple{h1, t1, h.fraction * t.fraction}}) {
    if (w == 0.0) continue;
    const io::Polar* polar = find(heights[ih], periods[it]);
    if (polar == nullptr) {
      out.polars.clear();
      out.weights.clear();
      out.reason = "the database has no polar at " + number(heights[ih]) + " m, " + period_name +
                   " " + number(periods[it]) + " s (its sea states are not a full grid there)";
      return out;
    }
    out.polars.push_back(polar);
    out.weights.push_back(w);
  }
  return out;
}

namespace {

// The polar's P(max roll > threshold_deg) per cell; empty when it does not keep that threshold.
std::span<const double> exceedance_of(const io::Polar& polar, double threshold_deg) {
  const std::size_t cells = polar.heading_deg.size() * polar.speed_kn.size();
  for (std::size_t k = 0; k < polar.exceedance_threshold_deg.size(); ++k) {
    if (std::abs(polar.exceedance_threshold_deg[k] - threshold_deg) <= 1e-6 &&
        polar.exceedance_probability.size() >= (k + 1) * cells)
      return std::span<const double>(polar.exceedance_probability).subspan(k * cells, cells);
  }
  return {};
}

}  // namespace

PolarValue blended_value(const SeaStateBlend& blend, double mu_deg, double speed_kn,
                         double threshold_deg) {
  const double start = blend.polars.empty() ? kNaN : 0.0;
  PolarValue out{start, start, start};
  for (std::size_t i = 0; i < blend.polars.size(); ++i) {
    const io::Polar& polar = *blend.polars[i];
    const std::vector<double>& mean =
        polar.mean_max_roll_deg.empty() ? polar.max_roll_deg : polar.mean_max_roll_deg;
    out.mean_max_roll_deg += blend.weights[i] * interpolate_polar(polar, mean, mu_deg, speed_kn);
    out.worst_max_roll_deg +=
        blend.weights[i] * interpolate_polar(polar, polar.max_roll_deg, mu_deg, speed_kn);
    const std::span<const double> exceedance = exceedance_of(polar, threshold_deg);
    out.exceedance_probability +=
        exceedance.empty()
            ? kNaN
            : blend.weights[i] * interpolate_polar(polar, exceedance, mu_deg, speed_kn);
  }
  return out;
}

std::string PolarCatalogue::load(const std::filesystem::path& path, const std::string& vessel) {
  std::vector<io::PolarDatabase> databases;
  try {
    databases = io::read_polar_databases(path.string());
  } catch (const std::exception& error) {
    return std::string("polar database rejected: ") + error.what();
  }
  const std::string file = path.filename().string();
  if (databases.size() == 1) return add(std::move(databases.front()), file, vessel);
  // A campaign file: every loading or none, so that a half-loaded campaign never serves.
  const std::size_t before = entries_.size();
  for (io::PolarDatabase& database : databases) {
    const std::string name = file + " (" + database.loading + ")";
    if (std::string refusal = add(std::move(database), name, vessel); !refusal.empty()) {
      entries_.resize(before);
      return refusal;
    }
  }
  return "";
}

std::string PolarCatalogue::add(io::PolarDatabase database, const std::string& name,
                                const std::string& vessel) {
  const std::string where = "polar database " + name + " rejected: ";
  try {
    io::validate_polar_database(database, name);
  } catch (const std::exception& error) {
    return where + error.what();
  }
  if (database.vessel != vessel) {
    return where + "vessel is '" + database.vessel + "', the service's vessel is '" + vessel + "'";
  }
  if (const std::string refusal = io::polar_database_refusal(database, vessel); !refusal.empty())
    return where + refusal;
  if (!(database.gm_m > 0.0)) return where + "gm_m must be > 0 m, got " + number(database.gm_m);
  for (std::size_t p = 0; p < database.polars.size(); ++p) {
    const io::Polar& polar = database.polars[p];
    if (polar.speed_kn.size() > kMaxSpeeds) {
      return where + "polar " + std::to_string(p) + " has " +
             std::to_string(polar.speed_kn.size()) + " speeds, rt/prr/polar carries at most " +
             std::to_string(kMaxSpeeds);
    }
    const io::PolarSeaState& s = polar.sea_state;
    const bool keyed = s.kind == io::PolarSeaState::Kind::regular
                           ? s.wave_height_m > 0.0 && s.wave_frequency_rad_s > 0.0
                           : s.hs_m > 0.0 && (s.tz_s > 0.0 || s.tp_s > 0.0);
    if (!keyed) {
      return where + "polar " + std::to_string(p) +
             " has no sea-state key (height and period must be > 0)";
    }
  }
  entries_.push_back({name, std::move(database)});
  return "";
}

const PolarCatalogue::Entry* PolarCatalogue::select(const std::string& loading_name,
                                                    double gm_m) const {
  const Entry* best = nullptr;
  bool best_named = false;
  for (const Entry& entry : entries_) {
    const bool named = !loading_name.empty() && entry.database.loading == loading_name;
    const double distance = std::abs(entry.database.gm_m - gm_m);
    const bool better =
        best == nullptr || (named && !best_named) ||
        (named == best_named &&
         (std::isnan(gm_m) ? false : distance < std::abs(best->database.gm_m - gm_m)));
    if (better) {
      best = &entry;
      best_named = named;
    }
  }
  return best;
}

PolarCatalogue::LoadingBlend PolarCatalogue::blend_loading(const std::string& loading_name,
                                                           double gm_m) const {
  LoadingBlend out;
  for (const Entry& entry : entries_) {
    if (!loading_name.empty() && entry.database.loading == loading_name) {
      out.entries = {select(loading_name, gm_m)};  // the nearest GM among that name's
      out.weights = {1.0};
      return out;
    }
  }
  // The nearest GM at or below and the nearest above.
  const Entry* lower = nullptr;
  const Entry* upper = nullptr;
  if (!std::isnan(gm_m)) {
    for (const Entry& entry : entries_) {
      const double gm = entry.database.gm_m;
      if (gm <= gm_m && (lower == nullptr || gm > lower->database.gm_m)) lower = &entry;
      if (gm > gm_m && (upper == nullptr || gm < upper->database.gm_m)) upper = &entry;
    }
  }
  if (lower != nullptr && upper != nullptr) {
    const double f = (gm_m - lower->database.gm_m) / (upper->database.gm_m - lower->database.gm_m);
    out.entries = {lower, upper};
    out.weights = {1.0 - f, f};
    return out;
  }
  if (const Entry* nearest = select(loading_name, gm_m); nearest != nullptr) {
    out.entries = {nearest};
    out.weights = {1.0};
    double low = nearest->database.gm_m, high = low;
    for (const Entry& entry : entries_) {
      low = std::min(low, entry.database.gm_m);
      high = std::max(high, entry.database.gm_m);
    }
    out.reason = "loading '" + loading_name + "' GM " + number(gm_m) +
                 " m is not between two databases' GM (" + number(low) + ".." + number(high) +
                 " m): not interpolated in GM, the nearest loading '" + nearest->database.loading +
                 "' (GM " + number(nearest->database.gm_m) + " m) is shown";
  }
  return out;
}

PolarLookup make_polar_lookup(const PolarCatalogue::LoadingBlend& loadings,
                              const std::string& loading_name, double gm_m,
                              const PolarSeaQuery& sea, const std::vector<LiveTrack>& live,
                              const PolarSettings& settings, std::string* reason) {
  SAS_DEMAND(!loadings.entries.empty() && loadings.entries.size() == loadings.weights.size());
  const io::PolarDatabase& first = loadings.entries.front()->database;
  std::vector<SeaStateBlend> blends;
  std::string why = loadings.reason;
  for (const PolarCatalogue::Entry* entry : loadings.entries) {
    blends.push_back(blend_sea_state(entry->database, sea, settings.single_value_tolerance));
    if (!blends.back().reason.empty() && why.find(blends.back().reason) == std::string::npos)
      why += (why.empty() ? "" : "; ") + blends.back().reason;
  }
  if (reason != nullptr) *reason = why;
  PolarLookup out;
  const bool one = loadings.entries.size() == 1;
  out.loading_name = one ? first.loading : loading_name;
  out.gm_m = one ? first.gm_m : gm_m;
  double period = 0.0;
  for (std::size_t e = 0; e < loadings.entries.size(); ++e) {
    const double t = loadings.entries[e]->database.natural_roll_period_s;
    period += loadings.weights[e] * (t > 0.0 ? t : kNaN);
  }
  out.natural_roll_period_s = period;
  out.hs_m = sea.hs_m;
  out.tp_s = sea.tp_s;
  out.spectrum_type = sea.spectrum_type;
  out.wave_direction_from_rad = sea.wave_direction_from_rad;
  out.roll_threshold_rad = settings.roll_threshold_rad;
  out.disagreement_tolerance_rad = settings.disagreement_tolerance_rad;
  out.database_name = loadings.entries.front()->name;
  for (std::size_t e = 1; e < loadings.entries.size(); ++e)
    out.database_name += " + " + loadings.entries[e]->name;

  // The grid: the speeds of the first polar of the family (or of the database), true headings
  // every heading_step from north.
  const io::Polar& axes =
      blends.front().polars.empty() ? first.polars.front() : *blends.front().polars.front();
  for (double speed_kn : axes.speed_kn) out.speeds_m_s.push_back(kn_to_m_s(speed_kn));
  const auto n_headings = std::min(
      kMaxHeadings, static_cast<std::size_t>(std::lround(2.0 * kPi / settings.heading_step_rad)));
  for (std::size_t j = 0; j < n_headings; ++j)
    out.headings_rad.push_back(static_cast<double>(j) * settings.heading_step_rad);
  const double threshold_deg = rad_to_deg(settings.roll_threshold_rad);
  const auto mu_deg = [&](double heading_rad) {
    return rad_to_deg(relative_wave_heading(heading_rad, sea.wave_direction_from_rad));
  };
  // The databases' value at a relative heading and speed, blended in GM (NaN where any is).
  const auto database_value = [&](double mu, double speed_kn) {
    PolarValue v{0.0, 0.0, 0.0};
    for (std::size_t e = 0; e < blends.size(); ++e) {
      const PolarValue one_value = blended_value(blends[e], mu, speed_kn, threshold_deg);
      v.mean_max_roll_deg += loadings.weights[e] * one_value.mean_max_roll_deg;
      v.worst_max_roll_deg += loadings.weights[e] * one_value.worst_max_roll_deg;
      v.exceedance_probability += loadings.weights[e] * one_value.exceedance_probability;
    }
    return v;
  };
  for (std::size_t i = 0; i < out.speeds_m_s.size(); ++i) {
    for (std::size_t j = 0; j < n_headings; ++j) {
      const PolarValue v = database_value(mu_deg(out.headings_rad[j]), axes.speed_kn[i]);
      PolarCell cell;
      cell.max_roll_rad = deg_to_rad(v.mean_max_roll_deg);
      // NaN where the databases keep no probability at this threshold (schema 1).
      cell.exceedance_probability =
          std::isnan(v.mean_max_roll_deg) ? kNaN : v.exceedance_probability;
      cell.not_recommended = v.worst_max_roll_deg > threshold_deg;
      cell.provenance =
          std::isnan(v.mean_max_roll_deg) ? PolarProvenance::kNone : PolarProvenance::kDatabase;
      out.cells.push_back(cell);
    }
  }

  // Live cells: the nearest grid cell within half a step of each evaluated track.
  const auto nearest = [](const std::vector<double>& axis, double x) -> std::ptrdiff_t {
    if (axis.empty()) return -1;
    std::size_t k = 0;
    for (std::size_t m = 1; m < axis.size(); ++m) {
      if (std::abs(x - axis[m]) < std::abs(x - axis[k])) k = m;
    }
    // Beyond the ends only within half the end gap: an off-grid track is not placed.
    const double gap = axis.size() > 1 ? (k == 0 ? axis[1] - axis[0] : axis[k] - axis[k - 1]) : 0.0;
    return std::abs(x - axis[k]) <= 0.5 * gap + 1e-9 ? static_cast<std::ptrdiff_t>(k) : -1;
  };
  std::vector<bool> taken(out.cells.size(), false);
  for (const LiveTrack& track : live) {
    const std::ptrdiff_t i = nearest(out.speeds_m_s, track.speed_m_s);
    if (i < 0) continue;  // outside the grid's speeds
    const auto j = static_cast<std::size_t>(
                       std::lround(wrap_to_two_pi(track.heading_rad) / settings.heading_step_rad)) %
                   n_headings;
    const std::size_t index = static_cast<std::size_t>(i) * n_headings + j;
    if (taken[index]) continue;  // the first track (the current one) keeps the cell
    taken[index] = true;
    const PolarValue at_track =
        database_value(mu_deg(track.heading_rad), m_s_to_kn(track.speed_m_s));
    PolarCell& cell = out.cells[index];
    cell.max_roll_rad = track.expected_max_roll_rad;
    cell.exceedance_probability = kNaN;
    for (const RollExceedance& e : track.exceedance) {
      if (std::abs(e.threshold_rad - settings.roll_threshold_rad) < 1e-9)
        cell.exceedance_probability = e.probability;
    }
    cell.not_recommended = track.p95_max_roll_rad > settings.roll_threshold_rad;
    if (std::isnan(at_track.mean_max_roll_deg)) {
      cell.provenance = PolarProvenance::kLiveEnsemble;
      cell.live_disagrees = false;
    } else {
      cell.provenance = PolarProvenance::kDatabaseAndLive;
      cell.live_disagrees =
          std::abs(track.expected_max_roll_rad - deg_to_rad(at_track.mean_max_roll_deg)) >
          settings.disagreement_tolerance_rad;
    }
  }
  return out;
}

PolarLookup make_polar_lookup(const PolarCatalogue::Entry& entry, const PolarSeaQuery& sea,
                              const std::vector<LiveTrack>& live, const PolarSettings& settings,
                              std::string* reason) {
  PolarCatalogue::LoadingBlend one;
  one.entries = {&entry};
  one.weights = {1.0};
  return make_polar_lookup(one, entry.database.loading, entry.database.gm_m, sea, live, settings,
                           reason);
}

}  // namespace sas::roll_advisor
