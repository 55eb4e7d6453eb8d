#include "participant_directory.h"

namespace sas::roll_advisor {

namespace rtps = eprosima::fastrtps::rtps;

void ParticipantDirectory::on_discovery(const rtps::ParticipantDiscoveryInfo& info) {
  const rtps::GuidPrefix_t& prefix = info.info.m_guid.guidPrefix;
  std::lock_guard lock(mutex_);
  if (info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
      info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
    known_.erase(prefix);
    return;
  }
  if (known_.size() >= kCapacity && !known_.contains(prefix)) return;  // a discovery flood
  CommandSender sender;
  sender.participant_name = info.info.m_participantName.to_string();
#if HAVE_SECURITY
  for (const auto& property : info.info.identity_token_.properties())
    if (property.name() == "dds.cert.sn")
      sender.certificate_name = common_name_of(property.value());
#endif
  known_[prefix] = std::move(sender);
}

CommandSender ParticipantDirectory::sender_of(const rtps::GuidPrefix_t& prefix) const {
  std::lock_guard lock(mutex_);
  const auto found = known_.find(prefix);
  return found == known_.end() ? CommandSender{} : found->second;
}

}  // namespace sas::roll_advisor
