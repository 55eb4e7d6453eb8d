#include "sas/nmea/nmea_error.h"

namespace sas::nmea {

const char* to_string(RejectionKind kind) {
  switch (kind) {
    case RejectionKind::kFraming:
      return "framing";
    case RejectionKind::kChecksum:
      return "checksum";
    case RejectionKind::kTalker:
      return "talker";
    case RejectionKind::kField:
      return "field";
    case RejectionKind::kUnsupported:
      return "unsupported";
  }
  return "unknown";
}

}  // namespace sas::nmea
