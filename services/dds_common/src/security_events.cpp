#include "sas/dds_common/security_events.h"

#include <spdlog/spdlog.h>

#include <cstdint>
#include <fastdds/dds/log/Log.hpp>
#include <map>
#include <mutex>
#include <string_view>

namespace sas::dds_common {

namespace {

namespace fdds = eprosima::fastdds::dds;

struct Handlers {
  std::mutex mutex;
  std::uint64_t next_id = 1;
  std::map<std::uint64_t, std::function<void(const std::string&)>> handlers;
};

Handlers& handlers() {
  static Handlers instance;
  return instance;
}

// Fast DDS's log entries: errors to spdlog as its stdout consumer printed them, SECURITY
// warnings too, and every SECURITY entry to the handlers.
class LogBridge final : public fdds::LogConsumer {
 public:
  void Consume(const fdds::Log::Entry& entry) override {
    const std::string_view category =
        entry.context.category != nullptr ? entry.context.category : "";
    // Refusals come as SECURITY, SECURITY_AUTHENTICATION or SECURITY_ACCESS_CONTROL entries;
    // SECURITY_CRYPTO's warnings ("No key material yet") are the handshake's normal course.
    const bool security = category.rfind("SECURITY", 0) == 0 && category != "SECURITY_CRYPTO";
    if (entry.kind == fdds::Log::Kind::Error) {
      spdlog::error("Fast DDS [{}] {}", category, entry.message);
    } else if (security) {
      spdlog::warn("Fast DDS [{}] {}", category, entry.message);
    }
    if (!security) return;
    Handlers& all = handlers();
    std::lock_guard lock(all.mutex);
    for (const auto& [id, handler] : all.handlers) handler(entry.message);
  }
};

void install_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    fdds::Log::ClearConsumers();
    fdds::Log::RegisterConsumer(std::make_unique<LogBridge>());
    // Warnings reach the bridge (a failed authentication is one); it prints only errors and
    // security warnings.
    fdds::Log::SetVerbosity(fdds::Log::Kind::Warning);
  });
}

}  // namespace

std::unique_ptr<SecurityEventSubscription> subscribe_security_events(
    std::function<void(const std::string& text)> handler) {
  install_once();
  Handlers& all = handlers();
  std::lock_guard lock(all.mutex);
  const std::uint64_t id = all.next_id++;
  all.handlers.emplace(id, std::move(handler));
  return std::make_unique<SecurityEventSubscription>(id);
}

SecurityEventSubscription::~SecurityEventSubscription() {
  Handlers& all = handlers();
  std::lock_guard lock(all.mutex);
  all.handlers.erase(id_);
}

}  // namespace sas::dds_common
