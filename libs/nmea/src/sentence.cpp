#include "sas/nmea/sentence.h"

#include "sas/nmea/nmea_error.h"
#include "sas/nmea/talkers.h"
#include "text.h"

namespace sas::nmea {

using detail::quoted;
using detail::reject;

std::uint8_t nmea_checksum(std::string_view text) {
  std::uint8_t sum = 0;
  for (char c : text) sum ^= static_cast<std::uint8_t>(c);
  return sum;
}

std::string frame_sentence(std::string_view body, char start) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  const std::uint8_t sum = nmea_checksum(body);
  std::string out(1, start);
  out += body;
  out += '*';
  out += kHex[sum >> 4];
  out += kHex[sum & 0xf];
  return out;
}

namespace {

bool is_upper_alnum(char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

// Everything up to the first comma, for messages before the address is checked.
std::string address_for_messages(std::string_view body) {
  const std::size_t comma = body.find(',');
  const std::string_view address = body.substr(0, comma);
  for (char c : address) {
    if (!is_upper_alnum(c)) return "?";
  }
  return address.empty() ? "?" : std::string(address);
}

}  // namespace

Sentence parse_sentence(std::string_view text) {
  // The end: CR LF, or a lone CR or LF, is optional.
  std::string_view line = text;
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.empty()) reject(RejectionKind::kFraming, "NMEA ?: empty sentence");
  if (line[0] != '$' && line[0] != '!') {
    reject(RejectionKind::kFraming, "NMEA ?: a sentence starts with '$' or '!', got ",
           quoted(line));
  }
  // '$' ... '*hh' CR LF: the line without CR LF is at most 80 characters.
  if (line.size() + 2 > kMaxSentenceLength) {
    reject(RejectionKind::kFraming, "NMEA ", address_for_messages(line.substr(1)), ": ",
           line.size() + 2, " characters with CR LF, more than the ", kMaxSentenceLength,
           " allowed");
  }
  const std::size_t star = line.rfind('*');
  const std::string_view body =
      line.substr(1, star == std::string_view::npos ? std::string_view::npos : star - 1);
  const std::string name = address_for_messages(body);
  for (char c : body) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f || c == '$' || c == '!' || c == '*' || c == '\\') {
      reject(RejectionKind::kFraming, "NMEA ", name, ": character ",
             quoted(std::string_view(&c, 1)), " is not allowed in a sentence");
    }
  }
  // The checksum is required (IEC 61162-1).
  if (star == std::string_view::npos) {
    reject(RejectionKind::kChecksum, "NMEA ", name, ": checksum \"*hh\" missing");
  }
  const std::string_view hex = line.substr(star + 1);
  if (hex.size() != 2 || detail::hex_value(hex[0]) < 0 || detail::hex_value(hex[1]) < 0) {
    reject(RejectionKind::kChecksum, "NMEA ", name, ": checksum must be two hex digits, got ",
           quoted(hex));
  }
  const int given = detail::hex_value(hex[0]) * 16 + detail::hex_value(hex[1]);
  const std::uint8_t computed = nmea_checksum(body);
  if (given != computed) {
    reject(RejectionKind::kChecksum, "NMEA ", name, ": checksum *", hex,
           " does not match the computed *", detail::hex_byte(computed));
  }

  // Address, then the fields.
  Sentence sentence;
  sentence.start = line[0];
  const std::size_t comma = body.find(',');
  const std::string_view address = body.substr(0, comma);
  for (char c : address) {
    if (!is_upper_alnum(c)) {
      reject(RejectionKind::kFraming, "NMEA ?: address must be upper-case letters and digits, got ",
             quoted(address));
    }
  }
  if (!address.empty() && address[0] == 'P' && sentence.start == '$') {
    // Proprietary: "P" and a manufacturer mnemonic of 3 characters, then anything.
    if (address.size() < 4) {
      reject(RejectionKind::kFraming, "NMEA ", name,
             ": a proprietary address is 'P' and a 3-character manufacturer code, got ",
             quoted(address));
    }
    sentence.proprietary = true;
    sentence.formatter = std::string(address);
  } else {
    if (address.size() != 5) {
      reject(RejectionKind::kFraming, "NMEA ", name,
             ": address must be a 2-character talker and a 3-character formatter, got ",
             quoted(address));
    }
    sentence.talker = std::string(address.substr(0, 2));
    sentence.formatter = std::string(address.substr(2));
    if (!is_known_talker(sentence.talker)) {
      reject(RejectionKind::kTalker, "NMEA ", name, ": unknown talker ", quoted(sentence.talker));
    }
  }
  if (comma != std::string_view::npos) {
    std::string_view rest = body.substr(comma + 1);
    while (true) {
      const std::size_t next = rest.find(',');
      sentence.fields.emplace_back(rest.substr(0, next));
      if (next == std::string_view::npos) break;
      rest.remove_prefix(next + 1);
    }
  }
  return sentence;
}

}  // namespace sas::nmea
