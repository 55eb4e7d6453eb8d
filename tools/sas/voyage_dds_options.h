// Options shared by the DDS peers `sas record` and `sas replay`: domain and transport, parsed
// into a participant made by dds_common::make_participant (shared memory or UDP on 127.0.0.1).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "sas/dds_common/participant_factory.h"

namespace sas::cli {

struct DdsPeerOptions {
  std::uint32_t domain_id = 0;
  std::string transport = "shm";
};

/// Adds --domain and --transport (shm | udp, udp = UDPv4 on 127.0.0.1 only).
void add_dds_peer_options(CLI::App& command, DdsPeerOptions& options);

/// The participant named `name`. Throws sas::InputError naming a bad domain or transport.
dds_common::ParticipantPtr make_peer_participant(const DdsPeerOptions& options,
                                                 const std::string& name);

}  // namespace sas::cli
