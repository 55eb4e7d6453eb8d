// The polar database on disk: binary protobuf (idl/polar_database.proto, schema sas.polar.v1,
// schema_version PolarDatabase::kSchemaVersion). Written by `sas survey`, read by `sas polar`
// and the onboard service.
#pragma once

#include <string>

#include "sas/io/polar_database.h"

namespace sas::io {

/// Checks what a reader relies on: at least one polar; every polar has non-empty, strictly
/// increasing heading_deg (0..360) and speed_kn (>= 0) axes; max_roll_deg holds headings x speeds
/// values; mean_max_roll_deg, significant_roll_deg and capsized are empty or the same size; every
/// roll is
/// >= 0 and finite, or NaN for a run that did not finish. Throws sas::InputError starting with
/// `where` and naming the polar, the field and the offending value.
void validate_polar_database(const PolarDatabase& db, const std::string& where);

/// The checks of validate_polar_database on one polar; `where` names it.
void validate_polar(const Polar& polar, const std::string& where);

/// Writes `db` to `path` (validated first). Throws sas::InputError if it is invalid or cannot be
/// written.
void write_polar_database(const std::string& path, const PolarDatabase& db);

/// Reads a polar database of one loading. Throws sas::InputError naming the file on a missing or
/// unparsable file, a schema_version outside kOldestSchemaVersion..kSchemaVersion (naming both),
/// a schema-2 file cut short (its counts, written last, missing or wrong), a campaign database of
/// several loadings (read it with read_polar_databases) or contents that fail
/// validate_polar_database.
PolarDatabase read_polar_database(const std::string& path);

/// Every loading's database in a file: one for a single-loading file, one per loading for a
/// campaign database (each with the campaign's axes). Throws as read_polar_database.
std::vector<PolarDatabase> read_polar_databases(const std::string& path);

/// Writes a campaign database (schema 2): each loading validated, all of one vessel.
void write_polar_campaign_database(const std::string& path, const PolarCampaignDatabase& db);

/// The digest of a fingerprint's fields (FNV-1a 64 over them, 16 hex digits).
std::string polar_fingerprint_digest(const PolarFingerprint& fingerprint);

/// Why `db` may not be used by a reader running `vessel` with this build's model
/// (kPolarModelVersion): "" when it may. A schema-1 database (no fingerprint) is checked by its
/// vessel only. Names the field: "vessel is 'x', expected 'y'", "fingerprint.model_version ...",
/// "fingerprint.digest ..." (a fingerprint edited by hand).
std::string polar_database_refusal(const PolarDatabase& db, const std::string& vessel);

}  // namespace sas::io
