// The one exception of the NMEA library: a rejected sentence, TAG block or datagram. Its text
// names the sentence (address such as "HEHDT", or "?" before the address is known), the field
// and the offending value; its kind lets a gateway count rejections by cause.
#pragma once

#include <string>

#include "sas/core/check.h"

namespace sas::nmea {

enum class RejectionKind {
  kFraming,      // start character, length, characters, CR LF, datagram header
  kChecksum,     // missing or wrong "*hh" of a sentence or a TAG block
  kTalker,       // unknown or malformed talker identifier
  kField,        // wrong field count, a value that is not a number, out of range, bad status
  kUnsupported,  // a well-formed sentence this library does not decode
};

const char* to_string(RejectionKind kind);

class NmeaError : public sas::InputError {
 public:
  NmeaError(RejectionKind kind, const std::string& what) : InputError(what), kind_(kind) {}
  RejectionKind kind() const { return kind_; }

 private:
  RejectionKind kind_;
};

}  // namespace sas::nmea
