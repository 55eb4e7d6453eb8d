// The workstations that may command the alerts (issue 25: "bridge-evil" acknowledged the
// category A roll alarm, because a command's `source` is only a claim). Each station is a DDS
// participant and the sources it may claim; a command is bound to the participant that sent
// it. Without DDS Security the participant is known by the name it announces in discovery,
// which keeps out a careless neighbour (a tool, a test peer, a second display) but not a
// hostile one, who can take any name; with DDS Security it is known by the common name of the
// identity certificate the handshake authenticated, and the permissions decide who may publish
// commands at all (make_pki.sh grants them to bridge_display only).
#pragma once

#include <span>
#include <string>
#include <vector>

namespace sas::roll_advisor {

struct AlertStation {
  /// The participant name, or with DDS Security the certificate's common name.
  std::string participant;
  /// The `source` values it may claim: exact, or a prefix when ending in '*' ("bridge-*").
  std::vector<std::string> sources;
};

/// Who sent a command, as discovery told the service.
struct CommandSender {
  std::string participant_name;  ///< announced in discovery; "" when not (yet) discovered
  std::string certificate_name;  ///< the authenticated certificate's CN; "" without security
};

/// "" when `sender` may send a command claiming `source` (any sender may when `stations` is
/// empty), else why not, naming the sender and the source. `by_certificate`: DDS Security is
/// on, so the sender is its certificate's common name.
std::string station_refusal(std::span<const AlertStation> stations, bool by_certificate,
                            const CommandSender& sender, const std::string& source);

/// The common name (CN) of an X.509 subject such as "CN=bridge_display,O=ShipAtSea,C=NO" or
/// "C=NO, O=ShipAtSea, CN=bridge_display"; "" when it has none.
std::string common_name_of(const std::string& subject);

}  // namespace sas::roll_advisor
