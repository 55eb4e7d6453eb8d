// Fast DDS's own log in the process's log (spdlog), and its DDS Security events handed to whoever
// listens: a peer that DDS Security refuses leaves a trace an operator can see (issue 25). Fast DDS
// reports a refused peer only in its log (a SECURITY error "Error validating remote permissions
// for <guid>", or a warning for a failed authentication), so its log is the source. Installed once
// per process on first use: Fast DDS's stdout consumer is replaced by one that writes errors (as
// before) and security warnings to spdlog and hands every SECURITY entry to the handlers.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace sas::dds_common {

class SecurityEventSubscription;

/// `handler` gets the text of every Fast DDS SECURITY, SECURITY_AUTHENTICATION and
/// SECURITY_ACCESS_CONTROL log entry (warnings and errors; a foreign certificate is "Invalidation
/// error of certificate ... (unable to get local issuer certificate)", forged permissions "Error
/// validating remote permissions for <guid>") from Fast DDS's logging thread, until the
/// returned subscription is destroyed.
std::unique_ptr<SecurityEventSubscription> subscribe_security_events(
    std::function<void(const std::string& text)> handler);

class SecurityEventSubscription {
 public:
  explicit SecurityEventSubscription(std::uint64_t id) : id_(id) {}
  ~SecurityEventSubscription();
  SecurityEventSubscription(const SecurityEventSubscription&) = delete;
  SecurityEventSubscription& operator=(const SecurityEventSubscription&) = delete;

 private:
  std::uint64_t id_;
};

}  // namespace sas::dds_common
