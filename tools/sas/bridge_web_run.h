// `sas bridge --web`: the bridge display as a web page (services/bridge_web), served until a
// signal or the run time is over.
#pragma once

#include <string>

namespace sas::cli {

struct BridgeWebRunOptions {
  unsigned domain = 0;
  std::string transport = "shm";
  std::string listen = "127.0.0.1:8080";  ///< loopback unless configured otherwise
  std::string page_dir;                   ///< "" = the page of the source tree
  std::string security_pki;  ///< "" = no DDS Security; else a make_pki.sh folder (bridge_display)
  std::string source = "bridge-web";
  std::string clock = "system";  ///< "dds": stamp commands with a replay's rt/sys/clock
  double run_for_s = 0.0;        ///< 0 = until SIGINT or SIGTERM
};

/// Serves the page; prints its address first ("bridge web: http://127.0.0.1:8080/"). Throws
/// sas::InputError on a bad option, std::runtime_error when the address cannot be bound.
void run_bridge_web(const BridgeWebRunOptions& options);

}  // namespace sas::cli
