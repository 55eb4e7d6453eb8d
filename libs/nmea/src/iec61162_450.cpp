#include "sas/nmea/iec61162_450.h"

#include <charconv>

#include "sas/nmea/nmea_error.h"
#include "sas/nmea/sentence.h"
#include "text.h"

namespace sas::nmea {

using detail::quoted;
using detail::reject;

std::vector<std::string_view> split_datagram(std::string_view datagram) {
  const std::string_view header = datagram.substr(0, kSentenceDatagramHeader.size());
  if (header != kSentenceDatagramHeader) {
    if (header == std::string_view("RaUdP\0", 6) || header == std::string_view("RrUdP\0", 6)) {
      reject(RejectionKind::kUnsupported, "IEC 61162-450: datagram header ", quoted(header),
             " (binary or retransmittable) is not supported, only \"UdPbC\\x00\"");
    }
    reject(RejectionKind::kFraming, "IEC 61162-450: datagram must start with \"UdPbC\\x00\", got ",
           quoted(header));
  }
  std::vector<std::string_view> lines;
  std::string_view rest = datagram.substr(kSentenceDatagramHeader.size());
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    std::string_view line = rest.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty()) lines.push_back(line);
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return lines;
}

namespace {

std::int64_t tag_integer(std::string_view value, char code, std::int64_t low, std::int64_t high) {
  std::int64_t number = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
  if (value.empty() || error != std::errc() || end != value.data() + value.size() || number < low ||
      number > high) {
    reject(RejectionKind::kField, "TAG block ", code, ": must be an integer in [", low, ", ", high,
           "], got ", quoted(value));
  }
  return number;
}

TagBlock parse_tag_parameters(std::string_view parameters) {
  TagBlock tag;
  tag.present = true;
  while (true) {
    const std::size_t comma = parameters.find(',');
    const std::string_view parameter = parameters.substr(0, comma);
    if (parameter.size() < 2 || parameter[1] != ':') {
      reject(RejectionKind::kFraming, "TAG block: parameter must be \"c:value\", got ",
             quoted(parameter));
    }
    const char code = parameter[0];
    const std::string_view value = parameter.substr(2);
    switch (code) {
      case 's':
        if (value.empty() || value.size() > 15) {
          reject(RejectionKind::kField, "TAG block s: source must be 1..15 characters, got ",
                 quoted(value));
        }
        tag.source = std::string(value);
        break;
      case 'n':
        tag.line_count = static_cast<std::uint32_t>(tag_integer(value, 'n', 1, 999));
        break;
      case 'c': {
        // Seconds per NMEA 0183 4.10; 13 digits are milliseconds.
        const std::int64_t time = tag_integer(value, 'c', 0, 9'999'999'999'999);
        tag.unix_time_ms = value.size() >= 13 ? time : time * 1000;
        break;
      }
      case 'r':
        tag.relative_time = tag_integer(value, 'r', 0, 9'999'999'999);
        break;
      case 'd':
        tag.destination = std::string(value);
        break;
      case 'g':
        tag.grouping = std::string(value);
        break;
      case 't':
        tag.text = std::string(value);
        break;
      default:
        reject(RejectionKind::kField, "TAG block: unknown parameter code ",
               quoted(std::string_view(&code, 1)));
    }
    if (comma == std::string_view::npos) break;
    parameters.remove_prefix(comma + 1);
  }
  return tag;
}

}  // namespace

TaggedLine parse_tagged_line(std::string_view line, bool require_450_tags) {
  TaggedLine tagged;
  if (!line.empty() && line[0] == '\\') {
    const std::size_t close = line.find('\\', 1);
    if (close == std::string_view::npos) {
      reject(RejectionKind::kFraming, "TAG block: no closing '\\' in ", quoted(line));
    }
    const std::string_view block = line.substr(1, close - 1);
    const std::size_t star = block.rfind('*');
    if (star == std::string_view::npos) {
      reject(RejectionKind::kChecksum, "TAG block: checksum \"*hh\" missing in ", quoted(block));
    }
    const std::string_view parameters = block.substr(0, star);
    const std::string_view hex = block.substr(star + 1);
    if (hex.size() != 2 || detail::hex_value(hex[0]) < 0 || detail::hex_value(hex[1]) < 0) {
      reject(RejectionKind::kChecksum, "TAG block: checksum must be two hex digits, got ",
             quoted(hex));
    }
    const int given = detail::hex_value(hex[0]) * 16 + detail::hex_value(hex[1]);
    if (given != nmea_checksum(parameters)) {
      reject(RejectionKind::kChecksum, "TAG block: checksum *", hex,
             " does not match the computed *", detail::hex_byte(nmea_checksum(parameters)));
    }
    tagged.tag = parse_tag_parameters(parameters);
    line.remove_prefix(close + 1);
  }
  if (require_450_tags) {
    if (!tagged.tag.present) {
      reject(RejectionKind::kFraming, "IEC 61162-450: line without a TAG block: ", quoted(line));
    }
    if (tagged.tag.source.empty() || !tagged.tag.line_count) {
      reject(RejectionKind::kField,
             "IEC 61162-450: TAG block must carry s: and n:, got s:", quoted(tagged.tag.source),
             " n:", tagged.tag.line_count ? "given" : "missing");
    }
  }
  tagged.sentence = std::string(line);
  return tagged;
}

std::string tagged_line(std::string_view source, std::uint32_t line_count,
                        std::string_view sentence) {
  const std::string parameters = sas::detail::concat("s:", source, ",n:", line_count);
  // frame_sentence gives "$params*HH": the TAG block uses the same checksum. Appended piece
  // by piece: GCC 12 warns (-Wrestrict, falsely) on "\\" + std::string.
  std::string line(1, '\\');
  line += frame_sentence(parameters).substr(1);
  line += '\\';
  line += sentence;
  line += "\r\n";
  return line;
}

}  // namespace sas::nmea
