// DDS participants that obey the project's network rules (shared/docs/interfaces.md): shared
// memory only, or UDPv4 restricted to 127.0.0.1 with the builtin transports off, or, on the ship,
// the participant profile of a Fast DDS XML file (deploy/dds/) whose application is checked.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "sas/dds_common/security.h"

namespace sas::dds_common {

enum class Transport {
  kSharedMemory,  // SharedMemTransportDescriptor only: nothing leaves the machine
  kUdpLoopback,   // UDPv4 whitelisted to 127.0.0.1, 127.0.0.1 as peer and locators
};

/// Parses "shm" or "udp-loopback". Throws sas::InputError naming the value otherwise.
Transport parse_transport(const std::string& text);
const char* to_string(Transport transport);

/// Highest domain id accepted: ids above about 230 overflow the UDP port range.
inline constexpr std::uint32_t kMaxDomainId = 230;

/// Deletes the participant and everything it contains (publishers, topics, ...).
struct ParticipantDeleter {
  void operator()(eprosima::fastdds::dds::DomainParticipant* participant) const;
};
using ParticipantPtr =
    std::unique_ptr<eprosima::fastdds::dds::DomainParticipant, ParticipantDeleter>;

/// A participant on `transport` in `domain_id` (0..kMaxDomainId) named `name`.
/// Throws sas::InputError on a bad domain id, std::runtime_error if Fast DDS refuses.
ParticipantPtr make_participant(std::uint32_t domain_id, Transport transport,
                                const std::string& name);
/// As above, with DDS Security (sas/dds_common/security.h) when `security` is set. Throws
/// sas::InputError naming a missing credential file, std::runtime_error when Fast DDS refuses
/// the credentials (its log says why). `listener` (status mask none, it must outlive the
/// participant) is set at creation, so that it hears of every participant discovered.
ParticipantPtr make_participant(
    std::uint32_t domain_id, Transport transport, const std::string& name,
    const std::optional<SecurityOptions>& security,
    eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);

/// Loads a Fast DDS XML profile file and checks that it applied: the file parses and defines the
/// participant profile `participant_profile`. Must run before any default QoS is asked for
/// (profiles load lazily). Throws sas::InputError naming the file and the profile otherwise.
void load_xml_profiles(const std::string& file, const std::string& participant_profile);

/// A participant from the participant profile of a loaded XML file (load_xml_profiles first) in
/// `domain_id`. Checks that the participant got the profile's name. Throws std::runtime_error.
ParticipantPtr make_participant_from_profile(std::uint32_t domain_id,
                                             const std::string& participant_profile);
/// As above, with DDS Security added to the profile's QoS when `security` is set, and
/// `listener` as make_participant's.
ParticipantPtr make_participant_from_profile(
    std::uint32_t domain_id, const std::string& participant_profile,
    const std::optional<SecurityOptions>& security,
    eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);

}  // namespace sas::dds_common
