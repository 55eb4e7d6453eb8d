#include "sas/dds_common/participant_factory.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <memory>
#include <stdexcept>

#include "sas/core/check.h"

namespace sas::dds_common {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

Transport parse_transport(const std::string& text) {
  if (text == "shm") return Transport::kSharedMemory;
  if (text == "udp-loopback") return Transport::kUdpLoopback;
  SAS_THROW_UNLESS(false, "transport must be \"shm\" or \"udp-loopback\", got \"", text, "\"");
  return Transport::kSharedMemory;
}

const char* to_string(Transport transport) {
  return transport == Transport::kSharedMemory ? "shm" : "udp-loopback";
}

void ParticipantDeleter::operator()(dds::DomainParticipant* participant) const {
  if (participant == nullptr) return;
  participant->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant);
}

namespace {

Locator_t loopback_locator() {
  Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(locator, 127, 0, 0, 1);
  return locator;
}

ParticipantPtr create_or_throw(std::uint32_t domain_id, const dds::DomainParticipantQos& qos,
                               dds::DomainParticipantListener* listener) {
  dds::DomainParticipant* participant =
      dds::DomainParticipantFactory::get_instance()->create_participant(domain_id, qos, listener,
                                                                        dds::StatusMask::none());
  if (participant == nullptr) {
    throw std::runtime_error("DDS: could not create participant \"" +
                             std::string(qos.name().c_str()) + "\" in domain " +
                             std::to_string(domain_id) +
                             (has_security(qos) ? " (DDS Security refused its credentials, "
                                                  "governance or permissions: see the Fast DDS "
                                                  "log)"
                                                : ""));
  }
  return ParticipantPtr(participant);
}

}  // namespace

ParticipantPtr make_participant(std::uint32_t domain_id, Transport transport,
                                const std::string& name) {
  return make_participant(domain_id, transport, name, std::nullopt);
}

ParticipantPtr make_participant(std::uint32_t domain_id, Transport transport,
                                const std::string& name,
                                const std::optional<SecurityOptions>& security,
                                dds::DomainParticipantListener* listener) {
  SAS_THROW_UNLESS(domain_id <= kMaxDomainId, "DDS: domain id must be 0..", kMaxDomainId, ", got ",
                   domain_id);
  // Built from scratch, never from the factory default: a loaded XML profile must not leak in.
  dds::DomainParticipantQos qos;
  qos.name(name);
  qos.transport().use_builtin_transports = false;
  if (transport == Transport::kSharedMemory) {
    // No UDP at all: SHM discovery then uses its own locators and nothing touches the network.
    qos.transport().user_transports.push_back(
        std::make_shared<rtps::SharedMemTransportDescriptor>());
  } else {
    auto udp = std::make_shared<rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    // The default (4) makes discovery fail beyond about 8 participants in one process.
    udp->maxInitialPeersRange = 32;
    qos.transport().user_transports.push_back(udp);
    const Locator_t locator = loopback_locator();
    qos.wire_protocol().builtin.initialPeersList.push_back(locator);
    // A unicast metatraffic locator keeps Fast DDS from adding its multicast default.
    qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(locator);
    qos.wire_protocol().default_unicast_locator_list.push_back(locator);
  }
  if (security) apply_security(*security, qos);
  return create_or_throw(domain_id, qos, listener);
}

void load_xml_profiles(const std::string& file, const std::string& participant_profile) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // A broken file is only logged by Fast DDS: check the return code and the profile.
  SAS_THROW_UNLESS(factory->load_XML_profiles_file(file) == ReturnCode_t::RETCODE_OK,
                   "DDS: could not load the XML profile file \"", file, "\"");
  dds::DomainParticipantQos qos;
  SAS_THROW_UNLESS(factory->get_participant_qos_from_profile(participant_profile, qos) ==
                       ReturnCode_t::RETCODE_OK,
                   "DDS: the XML profile file \"", file, "\" has no participant profile \"",
                   participant_profile, "\"");
}

ParticipantPtr make_participant_from_profile(std::uint32_t domain_id,
                                             const std::string& participant_profile) {
  return make_participant_from_profile(domain_id, participant_profile, std::nullopt);
}

ParticipantPtr make_participant_from_profile(std::uint32_t domain_id,
                                             const std::string& participant_profile,
                                             const std::optional<SecurityOptions>& security,
                                             dds::DomainParticipantListener* listener) {
  SAS_THROW_UNLESS(domain_id <= kMaxDomainId, "DDS: domain id must be 0..", kMaxDomainId, ", got ",
                   domain_id);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(participant_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("DDS: participant profile \"" + participant_profile +
                             "\" is not loaded");
  }
  if (security) apply_security(*security, qos);
  ParticipantPtr participant = create_or_throw(domain_id, qos, listener);
  // The profile applied when the participant carries its name.
  if (participant->get_qos().name() != qos.name()) {
    throw std::runtime_error("DDS: participant profile \"" + participant_profile +
                             "\" did not apply");
  }
  return participant;
}

}  // namespace sas::dds_common
