#include "sas/io/polar_database_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "polar_database.pb.h"
#include "sas/core/check.h"

namespace sas::io {

namespace polar_pb = sas::polar::v1;

namespace {

void check_axis(const std::vector<double>& axis, const char* name, double lowest, double highest,
                const std::string& where) {
  SAS_THROW_UNLESS(!axis.empty(), where, ": ", name, " is empty");
  for (std::size_t i = 0; i < axis.size(); ++i) {
    SAS_THROW_UNLESS(std::isfinite(axis[i]) && axis[i] >= lowest && axis[i] <= highest, where, ": ",
                     name, "[", i, "] must be finite and ",
                     std::isinf(highest) ? detail::concat(">= ", lowest)
                                         : detail::concat("in ", lowest, "..", highest),
                     ", got ", axis[i]);
    SAS_THROW_UNLESS(i == 0 || axis[i] > axis[i - 1], where, ": ", name,
                     " must be strictly increasing, got ", axis[i - 1], " then ", axis[i],
                     " at index ", i);
  }
}

// Rolls are amplitudes (>= 0); NaN marks an unfinished run, infinity is never meaningful.
void check_rolls(const std::vector<double>& values, const char* name, std::size_t expected,
                 bool may_be_empty, const std::string& where) {
  SAS_THROW_UNLESS(values.size() == expected || (may_be_empty && values.empty()), where, ": ", name,
                   " holds ", values.size(), " values, expected ", expected, " (headings x speeds)",
                   may_be_empty ? " or none" : "");
  for (std::size_t i = 0; i < values.size(); ++i) {
    SAS_THROW_UNLESS(std::isnan(values[i]) || (std::isfinite(values[i]) && values[i] >= 0.0), where,
                     ": ", name, "[", i, "] must be >= 0 deg and finite (NaN for a run ",
                     "that did not finish), got ", values[i]);
  }
}

polar_pb::SeaState::Kind to_proto(PolarSeaState::Kind kind) {
  return kind == PolarSeaState::Kind::irregular ? polar_pb::SeaState::IRREGULAR
                                                : polar_pb::SeaState::REGULAR;
}

void put(const Polar& polar, polar_pb::Polar* out) {
  polar_pb::SeaState* sea = out->mutable_sea_state();
  const PolarSeaState& s = polar.sea_state;
  sea->set_kind(to_proto(s.kind));
  sea->set_lambda_over_lpp(s.lambda_over_lpp);
  sea->set_wave_height_m(s.wave_height_m);
  sea->set_wave_frequency_rad_s(s.wave_frequency_rad_s);
  sea->set_spectrum(s.spectrum);
  sea->set_hs_m(s.hs_m);
  sea->set_tz_s(s.tz_s);
  sea->set_tp_s(s.tp_s);
  sea->set_gamma(s.gamma);
  sea->set_components(s.components);
  sea->set_realisations(s.realisations);
  out->mutable_heading_deg()->Add(polar.heading_deg.begin(), polar.heading_deg.end());
  out->mutable_speed_kn()->Add(polar.speed_kn.begin(), polar.speed_kn.end());
  out->mutable_max_roll_deg()->Add(polar.max_roll_deg.begin(), polar.max_roll_deg.end());
  out->mutable_mean_max_roll_deg()->Add(polar.mean_max_roll_deg.begin(),
                                        polar.mean_max_roll_deg.end());
  out->mutable_significant_roll_deg()->Add(polar.significant_roll_deg.begin(),
                                           polar.significant_roll_deg.end());
  for (bool capsized : polar.capsized) out->add_capsized(capsized);
  out->mutable_p95_max_roll_deg()->Add(polar.p95_max_roll_deg.begin(),
                                       polar.p95_max_roll_deg.end());
  out->mutable_exceedance_threshold_deg()->Add(polar.exceedance_threshold_deg.begin(),
                                               polar.exceedance_threshold_deg.end());
  out->mutable_exceedance_probability()->Add(polar.exceedance_probability.begin(),
                                             polar.exceedance_probability.end());
  out->mutable_first_exceedance_s()->Add(polar.first_exceedance_s.begin(),
                                         polar.first_exceedance_s.end());
  out->set_first_exceedance_threshold_deg(polar.first_exceedance_threshold_deg);
  out->mutable_realisations_finished()->Add(polar.realisations_finished.begin(),
                                            polar.realisations_finished.end());
}

Polar get(const polar_pb::Polar& in, std::size_t index, const std::string& path) {
  Polar polar;
  PolarSeaState& s = polar.sea_state;
  const polar_pb::SeaState& sea = in.sea_state();
  SAS_THROW_UNLESS(
      sea.kind() == polar_pb::SeaState::REGULAR || sea.kind() == polar_pb::SeaState::IRREGULAR,
      path, ": polar ", index, ": sea_state.kind must be REGULAR or IRREGULAR, got ",
      polar_pb::SeaState::Kind_Name(sea.kind()));
  s.kind = sea.kind() == polar_pb::SeaState::IRREGULAR ? PolarSeaState::Kind::irregular
                                                       : PolarSeaState::Kind::regular;
  s.lambda_over_lpp = sea.lambda_over_lpp();
  s.wave_height_m = sea.wave_height_m();
  s.wave_frequency_rad_s = sea.wave_frequency_rad_s();
  s.spectrum = sea.spectrum();
  s.hs_m = sea.hs_m();
  s.tz_s = sea.tz_s();
  s.tp_s = sea.tp_s();
  s.gamma = sea.gamma();
  s.components = sea.components();
  s.realisations = sea.realisations();
  polar.heading_deg.assign(in.heading_deg().begin(), in.heading_deg().end());
  polar.speed_kn.assign(in.speed_kn().begin(), in.speed_kn().end());
  polar.max_roll_deg.assign(in.max_roll_deg().begin(), in.max_roll_deg().end());
  polar.mean_max_roll_deg.assign(in.mean_max_roll_deg().begin(), in.mean_max_roll_deg().end());
  polar.significant_roll_deg.assign(in.significant_roll_deg().begin(),
                                    in.significant_roll_deg().end());
  polar.capsized.assign(in.capsized().begin(), in.capsized().end());
  polar.p95_max_roll_deg.assign(in.p95_max_roll_deg().begin(), in.p95_max_roll_deg().end());
  polar.exceedance_threshold_deg.assign(in.exceedance_threshold_deg().begin(),
                                        in.exceedance_threshold_deg().end());
  polar.exceedance_probability.assign(in.exceedance_probability().begin(),
                                      in.exceedance_probability().end());
  polar.first_exceedance_s.assign(in.first_exceedance_s().begin(), in.first_exceedance_s().end());
  polar.first_exceedance_threshold_deg = in.first_exceedance_threshold_deg();
  polar.realisations_finished.assign(in.realisations_finished().begin(),
                                     in.realisations_finished().end());
  return polar;
}

void put(const PolarCampaignAxes& c, polar_pb::CampaignAxes* out) {
  out->set_name(c.name);
  out->set_definition(c.definition);
  out->mutable_hs_m()->Add(c.hs_m.begin(), c.hs_m.end());
  out->mutable_tp_s()->Add(c.tp_s.begin(), c.tp_s.end());
  out->mutable_gamma()->Add(c.gamma.begin(), c.gamma.end());
  out->set_spectrum(c.spectrum);
  out->set_headings_mirrored(c.headings_mirrored);
  out->set_realisations(c.realisations);
}

PolarCampaignAxes get(const polar_pb::CampaignAxes& in) {
  PolarCampaignAxes c;
  c.name = in.name();
  c.definition = in.definition();
  c.hs_m.assign(in.hs_m().begin(), in.hs_m().end());
  c.tp_s.assign(in.tp_s().begin(), in.tp_s().end());
  c.gamma.assign(in.gamma().begin(), in.gamma().end());
  c.spectrum = in.spectrum();
  c.headings_mirrored = in.headings_mirrored();
  c.realisations = in.realisations();
  return c;
}

// One loading's database into `out` (schema 2), its counts last.
void put(const PolarDatabase& db, polar_pb::PolarDatabase* out) {
  out->set_schema_version(PolarDatabase::kSchemaVersion);
  out->set_vessel(db.vessel);
  out->set_loading(db.loading);
  out->set_displacement_t(db.displacement_t);
  out->set_gm_m(db.gm_m);
  out->set_kg_m(db.kg_m);
  out->set_lpp_m(db.lpp_m);
  out->set_natural_roll_period_s(db.natural_roll_period_s);
  polar_pb::Provenance* provenance = out->mutable_provenance();
  provenance->set_created_utc(db.provenance.created_utc);
  provenance->set_software_version(db.provenance.software_version);
  provenance->set_command_line(db.provenance.command_line);
  provenance->set_hydro_fingerprint(db.provenance.hydro_fingerprint);
  provenance->set_duration_s(db.provenance.duration_s);
  provenance->set_dt_s(db.provenance.dt_s);
  provenance->set_damping(db.provenance.damping);
  provenance->set_damping_multiplier(db.provenance.damping_multiplier);
  for (const Polar& polar : db.polars) put(polar, out->add_polars());
  polar_pb::Fingerprint* f = out->mutable_fingerprint();
  f->set_vessel(db.fingerprint.vessel);
  f->set_loading(db.fingerprint.loading);
  f->set_model_version(db.fingerprint.model_version);
  f->set_model_settings(db.fingerprint.model_settings);
  f->set_hydro_fingerprint(db.fingerprint.hydro_fingerprint);
  f->set_loading_properties(db.fingerprint.loading_properties);
  f->set_digest(db.fingerprint.digest);
  if (!db.campaign.name.empty()) put(db.campaign, out->mutable_campaign());
  out->set_polar_count(static_cast<std::uint32_t>(db.polars.size()));
}

// Schema 2 files carry their counts last: a file cut at a field boundary lacks them.
void check_counts(const polar_pb::PolarDatabase& in, const std::string& where) {
  // Nothing at all is refused by validation ("polars is empty").
  if (in.schema_version() < 2 || (in.polars_size() == 0 && in.loadings_size() == 0)) return;
  SAS_THROW_UNLESS(static_cast<int>(in.polar_count()) == in.polars_size(), where,
                   ": polar_count is ", in.polar_count(), " but the file holds ", in.polars_size(),
                   " polars (the file is cut short or damaged)");
  SAS_THROW_UNLESS(static_cast<int>(in.loading_count()) == in.loadings_size(), where,
                   ": loading_count is ", in.loading_count(), " but the file holds ",
                   in.loadings_size(), " loadings (the file is cut short or damaged)");
}

// One loading's database from `in` (checked, not validated).
PolarDatabase get(const polar_pb::PolarDatabase& in, const std::string& path) {
  PolarDatabase db;
  db.vessel = in.vessel();
  db.loading = in.loading();
  db.displacement_t = in.displacement_t();
  db.gm_m = in.gm_m();
  db.kg_m = in.kg_m();
  db.lpp_m = in.lpp_m();
  db.natural_roll_period_s = in.natural_roll_period_s();
  const polar_pb::Provenance& provenance = in.provenance();
  db.provenance.created_utc = provenance.created_utc();
  db.provenance.software_version = provenance.software_version();
  db.provenance.command_line = provenance.command_line();
  db.provenance.hydro_fingerprint = provenance.hydro_fingerprint();
  db.provenance.duration_s = provenance.duration_s();
  db.provenance.dt_s = provenance.dt_s();
  db.provenance.damping = provenance.damping();
  db.provenance.damping_multiplier = provenance.damping_multiplier();
  for (int p = 0; p < in.polars_size(); ++p) {
    db.polars.push_back(get(in.polars(p), static_cast<std::size_t>(p), path));
  }
  const polar_pb::Fingerprint& f = in.fingerprint();
  db.fingerprint = {f.vessel(),         f.loading(),           f.model_version(),
                    f.model_settings(), f.hydro_fingerprint(), f.loading_properties(),
                    f.digest()};
  if (in.has_campaign()) db.campaign = get(in.campaign());
  return db;
}

polar_pb::PolarDatabase parse_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  SAS_THROW_UNLESS(file.good(), path, ": cannot open the polar database");
  polar_pb::PolarDatabase in;
  SAS_THROW_UNLESS(in.ParseFromIstream(&file), path,
                   ": not a polar database (protobuf parse failed)");
  // Any bytes may parse as unknown fields; a missing version says it is not a polar database.
  SAS_THROW_UNLESS(in.schema_version() != 0, path,
                   ": not a polar database (no schema_version; expected schema_version ",
                   PolarDatabase::kSchemaVersion, ")");
  SAS_THROW_UNLESS(in.schema_version() >= PolarDatabase::kOldestSchemaVersion &&
                       in.schema_version() <= PolarDatabase::kSchemaVersion,
                   path, ": schema_version ", in.schema_version(),
                   " is not supported; this build reads schema_version ",
                   PolarDatabase::kOldestSchemaVersion, "..", PolarDatabase::kSchemaVersion);
  check_counts(in, path);
  for (int l = 0; l < in.loadings_size(); ++l)
    check_counts(in.loadings(l), detail::concat(path, ": loadings[", l, "]"));
  return in;
}

}  // namespace

void validate_polar(const Polar& polar, const std::string& where) {
  check_axis(polar.heading_deg, "heading_deg", 0.0, 360.0, where);
  check_axis(polar.speed_kn, "speed_kn", 0.0, std::numeric_limits<double>::infinity(), where);
  const std::size_t cells = polar.heading_deg.size() * polar.speed_kn.size();
  check_rolls(polar.max_roll_deg, "max_roll_deg", cells, false, where);
  check_rolls(polar.mean_max_roll_deg, "mean_max_roll_deg", cells, true, where);
  check_rolls(polar.significant_roll_deg, "significant_roll_deg", cells, true, where);
  SAS_THROW_UNLESS(polar.capsized.empty() || polar.capsized.size() == cells, where,
                   ": capsized holds ", polar.capsized.size(), " flags, expected ", cells,
                   " (headings x speeds) or none");
  check_rolls(polar.p95_max_roll_deg, "p95_max_roll_deg", cells, true, where);
  const std::vector<double>& thresholds = polar.exceedance_threshold_deg;
  for (std::size_t i = 0; i < thresholds.size(); ++i)
    SAS_THROW_UNLESS(std::isfinite(thresholds[i]) && thresholds[i] > 0.0 &&
                         (i == 0 || thresholds[i] > thresholds[i - 1]),
                     where, ": exceedance_threshold_deg[", i,
                     "] must be finite, > 0 and increasing, got ", thresholds[i]);
  const std::size_t probabilities = thresholds.size() * cells;
  SAS_THROW_UNLESS(polar.exceedance_probability.size() == probabilities, where,
                   ": exceedance_probability holds ", polar.exceedance_probability.size(),
                   " values, expected ", probabilities, " (thresholds x headings x speeds)");
  for (std::size_t i = 0; i < polar.exceedance_probability.size(); ++i) {
    const double p = polar.exceedance_probability[i];
    SAS_THROW_UNLESS(std::isnan(p) || (p >= 0.0 && p <= 1.0), where, ": exceedance_probability[", i,
                     "] must be within 0..1 (NaN for no data), got ", p);
  }
  SAS_THROW_UNLESS(polar.first_exceedance_s.empty() || polar.first_exceedance_s.size() == cells,
                   where, ": first_exceedance_s holds ", polar.first_exceedance_s.size(),
                   " values, expected ", cells, " (headings x speeds) or none");
  SAS_THROW_UNLESS(
      polar.realisations_finished.empty() || polar.realisations_finished.size() == cells, where,
      ": realisations_finished holds ", polar.realisations_finished.size(), " values, expected ",
      cells, " (headings x speeds) or none");
  for (std::size_t i = 0; i < polar.first_exceedance_s.size(); ++i)
    SAS_THROW_UNLESS(std::isnan(polar.first_exceedance_s[i]) || polar.first_exceedance_s[i] >= 0.0,
                     where, ": first_exceedance_s[", i, "] must be >= 0 s (NaN: never), got ",
                     polar.first_exceedance_s[i]);
}

void validate_polar_database(const PolarDatabase& db, const std::string& where) {
  SAS_THROW_UNLESS(!db.polars.empty(), where, ": polars is empty (no polar in the database)");
  for (std::size_t p = 0; p < db.polars.size(); ++p) {
    validate_polar(db.polars[p], detail::concat(where, ": polar ", p));
  }
}

void write_polar_database(const std::string& path, const PolarDatabase& db) {
  validate_polar_database(db, path);
  polar_pb::PolarDatabase out;
  put(db, &out);
  out.set_loading_count(0);
  std::ofstream file(path, std::ios::binary);
  SAS_THROW_UNLESS(file.good(), path, ": cannot write the polar database");
  SAS_THROW_UNLESS(out.SerializeToOstream(&file), path, ": writing the polar database failed");
}

void write_polar_campaign_database(const std::string& path, const PolarCampaignDatabase& db) {
  SAS_THROW_UNLESS(!db.loadings.empty(), path, ": the campaign database has no loadings");
  polar_pb::PolarDatabase out;
  out.set_schema_version(PolarDatabase::kSchemaVersion);
  out.set_vessel(db.vessel);
  put(db.campaign, out.mutable_campaign());
  for (const PolarDatabase& loading : db.loadings) {
    const std::string where = detail::concat(path, ": loading '", loading.loading, "'");
    validate_polar_database(loading, where);
    SAS_THROW_UNLESS(loading.vessel == db.vessel, where, ": vessel is '", loading.vessel,
                     "', the campaign's is '", db.vessel, "'");
    put(loading, out.add_loadings());
  }
  out.set_polar_count(0);
  out.set_loading_count(static_cast<std::uint32_t>(db.loadings.size()));
  std::ofstream file(path, std::ios::binary);
  SAS_THROW_UNLESS(file.good(), path, ": cannot write the polar database");
  SAS_THROW_UNLESS(out.SerializeToOstream(&file), path, ": writing the polar database failed");
}

std::vector<PolarDatabase> read_polar_databases(const std::string& path) {
  const polar_pb::PolarDatabase in = parse_file(path);
  std::vector<PolarDatabase> out;
  if (in.loadings_size() == 0) {
    out.push_back(get(in, path));
    validate_polar_database(out.back(), path);
    return out;
  }
  const PolarCampaignAxes campaign = get(in.campaign());
  for (int l = 0; l < in.loadings_size(); ++l) {
    PolarDatabase db = get(in.loadings(l), path);
    const std::string where = detail::concat(path, ": loading '", db.loading, "'");
    validate_polar_database(db, where);
    SAS_THROW_UNLESS(db.vessel == in.vessel(), where, ": vessel is '", db.vessel,
                     "', the file's is '", in.vessel(), "'");
    if (db.campaign.name.empty()) db.campaign = campaign;
    out.push_back(std::move(db));
  }
  return out;
}

PolarDatabase read_polar_database(const std::string& path) {
  std::vector<PolarDatabase> all = read_polar_databases(path);
  SAS_THROW_UNLESS(all.size() == 1, path, ": a campaign database of ", all.size(),
                   " loadings; choose one (e.g. sas polar --loading NAME)");
  return std::move(all.front());
}

std::string polar_fingerprint_digest(const PolarFingerprint& f) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const std::string* field : {&f.vessel, &f.loading, &f.model_version, &f.model_settings,
                                   &f.hydro_fingerprint, &f.loading_properties}) {
    for (const char c : *field) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    h = (h ^ 0xffU) * 1099511628211ULL;  // field separator: "ab","c" differs from "a","bc"
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string polar_database_refusal(const PolarDatabase& db, const std::string& vessel) {
  if (db.vessel != vessel)
    return "vessel is '" + db.vessel + "', the expected vessel is '" + vessel + "'";
  const PolarFingerprint& f = db.fingerprint;
  if (f.model_version.empty() && f.digest.empty()) return "";  // schema 1: no fingerprint
  if (f.model_version != kPolarModelVersion)
    return "fingerprint.model_version is '" + f.model_version + "', this build's model is '" +
           kPolarModelVersion + "' (the polars are stale: run the campaign again)";
  if (f.vessel != db.vessel || f.loading != db.loading)
    return "fingerprint is of vessel '" + f.vessel + "' loading '" + f.loading +
           "', the database says vessel '" + db.vessel + "' loading '" + db.loading + "'";
  if (f.digest != polar_fingerprint_digest(f))
    return "fingerprint.digest is '" + f.digest + "', its fields give '" +
           polar_fingerprint_digest(f) + "' (the fingerprint was altered)";
  return "";
}

}  // namespace sas::io
