#include "voyage_dds_options.h"

namespace sas::cli {

void add_dds_peer_options(CLI::App& command, DdsPeerOptions& options) {
  command.add_option("--domain", options.domain_id, "DDS domain id (default 0)");
  command.add_option("--transport", options.transport,
                     "shm (shared memory, default) | udp (UDPv4 on 127.0.0.1 only)");
}

dds_common::ParticipantPtr make_peer_participant(const DdsPeerOptions& options,
                                                 const std::string& name) {
  // "udp" is the short form of dds_common's "udp-loopback": nothing leaves 127.0.0.1.
  const std::string transport = options.transport == "udp" ? "udp-loopback" : options.transport;
  return dds_common::make_participant(options.domain_id, dds_common::parse_transport(transport),
                                      name);
}

}  // namespace sas::cli
