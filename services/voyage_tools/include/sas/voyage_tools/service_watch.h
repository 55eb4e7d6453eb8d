// Watches a service's rt/sys/health reports: what the replayer needs to step "as fast as the
// service keeps up" (how many samples of each input it has taken, whether an evaluation is
// pending or running) and what a rig reports.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace sas::voyage_tools {

/// The parts of one ServiceHealthV1 report the replayer uses.
struct ServiceProgress {
  std::uint64_t stamp_ns = 0;                  // the report's time (the service's clock)
  std::map<std::string, std::uint64_t> taken;  // per input topic: accepted + rejected
  std::uint32_t queue_depth = 0;
  std::uint64_t evaluations_started = 0;
  std::uint64_t evaluations_completed = 0;
  std::uint64_t evaluations_cancelled = 0;
  std::uint64_t evaluations_failed = 0;
  int state = 0;  // sas::dds::ServiceStateV1
  std::string state_reason;
  /// No evaluation waiting or running.
  bool idle() const {
    return queue_depth == 0 && evaluations_started == evaluations_completed +
                                                          evaluations_cancelled +
                                                          evaluations_failed;
  }
};

class ServiceWatch {
 public:
  /// A reader of rt/sys/health on `participant` (which must outlive this object) that keeps
  /// the reports of the service named `service_name`. Throws std::runtime_error.
  ServiceWatch(eprosima::fastdds::dds::DomainParticipant& participant,
               std::string service_name = "roll_advisor");
  ~ServiceWatch();
  ServiceWatch(const ServiceWatch&) = delete;
  ServiceWatch& operator=(const ServiceWatch&) = delete;

  /// Number of reports received so far (the generation of latest()).
  std::uint64_t reports() const;
  std::optional<ServiceProgress> latest() const;
  /// Waits until a report after the `after`-th (reports() before the wait) satisfies
  /// `accept`, or `timeout`. Returns that report, or nullopt on timeout.
  std::optional<ServiceProgress> wait_for(std::uint64_t after,
                                          const std::function<bool(const ServiceProgress&)>& accept,
                                          std::chrono::milliseconds timeout) const;
  /// The health writer matched this reader.
  bool matched() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sas::voyage_tools
