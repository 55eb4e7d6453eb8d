#include "sentence_check.h"

#include "sas/core/units.h"
#include "sas/nmea/speed_sentences.h"
#include "text.h"

namespace sas::nmea::detail {

void expect_formatter(const Sentence& sentence, const char* formatter) {
  if (sentence.formatter != formatter) {
    reject(RejectionKind::kUnsupported, "NMEA ", sentence.address(), ": not a ", formatter,
           " sentence");
  }
}

double angle_field(const FieldReader& fields, std::size_t index, const char* name) {
  const double angle_deg = fields.number_in(index, name, 0.0, 360.0, "deg");
  return std::isnan(angle_deg) ? kNaN : sas::wrap_to_two_pi(sas::deg_to_rad(angle_deg));
}

double speed_field_kn(const FieldReader& fields, std::size_t index, const char* name) {
  const double speed_kn = fields.number_in(index, name, -kMaxSpeedKn, kMaxSpeedKn, "kn");
  return std::isnan(speed_kn) ? kNaN : sas::kn_to_m_s(speed_kn);
}

double speed_field_kmh(const FieldReader& fields, std::size_t index, const char* name) {
  const double limit_kmh = kMaxSpeedKn * 1.852;
  const double speed_kmh = fields.number_in(index, name, -limit_kmh, limit_kmh, "km/h");
  return std::isnan(speed_kmh) ? kNaN : speed_kmh / 3.6;
}

bool status_field(const FieldReader& fields, std::size_t index, const char* name) {
  const char status = fields.flag(index, name);
  if (status == 'A') return true;
  // A null status says nothing is valid, as V does.
  if (status != 'V' && status != '\0') fields.fail(index, name, "must be A (valid) or V (invalid)");
  return false;
}

}  // namespace sas::nmea::detail
