#include "sas/nmea/heading_sentences.h"

#include <cmath>

#include "field_reader.h"
#include "sas/core/units.h"
#include "sentence_check.h"

namespace sas::nmea {

using detail::FieldReader;

bool HdtSentence::valid() const { return std::isfinite(heading_rad); }
bool ThsSentence::valid() const { return mode == 'A' && std::isfinite(heading_rad); }

HdtSentence parse_hdt(const Sentence& sentence) {
  detail::expect_formatter(sentence, "HDT");
  const FieldReader fields(sentence);
  fields.expect_count({2});
  HdtSentence hdt;
  hdt.heading_rad = detail::angle_field(fields, 0, "heading_deg");
  fields.unit_letter(1, "heading reference", 'T');
  return hdt;
}

ThsSentence parse_ths(const Sentence& sentence) {
  detail::expect_formatter(sentence, "THS");
  const FieldReader fields(sentence);
  fields.expect_count({2});
  ThsSentence ths;
  ths.heading_rad = detail::angle_field(fields, 0, "heading_deg");
  ths.mode = fields.flag(1, "mode");
  if (ths.mode != 'A' && ths.mode != 'E' && ths.mode != 'M' && ths.mode != 'S' && ths.mode != 'V') {
    fields.fail(1, "mode", "must be one of A E M S V");
  }
  return ths;
}

}  // namespace sas::nmea
