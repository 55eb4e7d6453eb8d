// The remote participants discovery has told the service of, by GUID prefix: the name each
// announced and, under DDS Security, the common name of the certificate its identity token
// carries (the handshake authenticates it; an unauthenticated peer's writers never match), so
// that an alert command is bound to the participant whose writer sent it (alert_stations.h).
// Bounded: a participant that leaves is dropped, and at most kCapacity are kept. Private to
// the DDS node.
#pragma once

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastrtps/config.h>

#include <map>
#include <mutex>

#include "sas/roll_advisor/alert_stations.h"

namespace sas::roll_advisor {

class ParticipantDirectory {
 public:
  static constexpr std::size_t kCapacity = 1024;

  /// From DomainParticipantListener::on_participant_discovery.
  void on_discovery(const eprosima::fastrtps::rtps::ParticipantDiscoveryInfo& info);
  /// The sender with this GUID prefix; empty names when discovery has not told of it.
  CommandSender sender_of(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, CommandSender> known_;
};

}  // namespace sas::roll_advisor
