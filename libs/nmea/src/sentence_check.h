// Checks shared by the sentence parsers.
#pragma once

#include "field_reader.h"
#include "sas/nmea/sentence.h"

namespace sas::nmea::detail {

/// Throws NmeaError (kUnsupported) unless the sentence's formatter is `formatter`.
void expect_formatter(const Sentence& sentence, const char* formatter);

/// An angle field in [0, 360] deg as [0, 2 pi) rad, NaN when null.
double angle_field(const FieldReader& fields, std::size_t index, const char* name);

/// A speed field in [-kMaxSpeedKn, kMaxSpeedKn] kn (or the same in km/h) as m/s, NaN when null.
double speed_field_kn(const FieldReader& fields, std::size_t index, const char* name);
double speed_field_kmh(const FieldReader& fields, std::size_t index, const char* name);

/// A status field: 'A' true, 'V' or null false, anything else rejected.
bool status_field(const FieldReader& fields, std::size_t index, const char* name);

}  // namespace sas::nmea::detail
