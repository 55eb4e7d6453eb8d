#include "sas/roll_advisor/alert_stations.h"

#include <algorithm>

#include "sas/core/check.h"

namespace sas::roll_advisor {

namespace {

bool claims(const std::string& allowed, const std::string& source) {
  if (!allowed.empty() && allowed.back() == '*')
    return source.compare(0, allowed.size() - 1, allowed, 0, allowed.size() - 1) == 0;
  return allowed == source;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::string station_refusal(std::span<const AlertStation> stations, bool by_certificate,
                            const CommandSender& sender, const std::string& source) {
  if (stations.empty()) return {};
  const std::string& identity = by_certificate ? sender.certificate_name : sender.participant_name;
  const char* kind = by_certificate ? "certificate" : "participant";
  if (identity.empty())
    return sas::detail::concat("alert command claiming source \"", source,
                               "\" refused: its sender's ", kind,
                               " name is unknown (not discovered)");
  const auto station = std::find_if(stations.begin(), stations.end(), [&](const AlertStation& s) {
    return s.participant == identity;
  });
  if (station == stations.end())
    return sas::detail::concat("alert command from ", kind, " \"", identity,
                               "\" refused: not an alert station of the configuration");
  if (std::none_of(station->sources.begin(), station->sources.end(),
                   [&](const std::string& allowed) { return claims(allowed, source); }))
    return sas::detail::concat("alert command from ", kind, " \"", identity,
                               "\" refused: it may not claim source \"", source,
                               "\" (its sources: ", joined(station->sources), ")");
  return {};
}

std::string common_name_of(const std::string& subject) {
  std::size_t at = 0;
  while (at < subject.size()) {
    const std::size_t end = subject.find_first_of(",/", at);
    std::string part = subject.substr(at, end == std::string::npos ? std::string::npos : end - at);
    const std::size_t first = part.find_first_not_of(' ');
    if (first != std::string::npos && part.compare(first, 3, "CN=") == 0) {
      part = part.substr(first + 3);
      return part.substr(0, part.find_last_not_of(' ') + 1);
    }
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return {};
}

}  // namespace sas::roll_advisor
