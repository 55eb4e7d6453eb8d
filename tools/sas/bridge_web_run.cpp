#include "bridge_web_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "bridge_signals.h"
#include "sas/bridge_web/bridge_web_service.h"
#include "sas/core/check.h"

namespace sas::cli {

namespace bw = sas::bridge_web;
using Steady = std::chrono::steady_clock;

void run_bridge_web(const BridgeWebRunOptions& o) {
  SAS_THROW_UNLESS(std::isfinite(o.run_for_s) && o.run_for_s >= 0.0,
                   "bridge: --run-for-s must be >= 0 s (0: until a signal), got ", o.run_for_s);
  bw::BridgeWebOptions options;
  options.server.listen = bw::parse_listen_address(o.listen);
  options.server.static_dir =
      o.page_dir.empty() ? bw::bundled_page_dir() : std::filesystem::path(o.page_dir);
  options.domain_id = o.domain;
  // "udp" is short for the only UDP this tool uses: 127.0.0.1.
  options.transport =
      dds_common::parse_transport(o.transport == "udp" ? std::string("udp-loopback") : o.transport);
  if (!o.security_pki.empty()) {
    options.security = dds_common::security_from_pki_dir(o.security_pki, "bridge_display");
  }
  options.source = o.source;
  SAS_THROW_UNLESS(o.clock == "system" || o.clock == "dds",
                   "bridge: --clock must be system or dds, got \"", o.clock, "\"");
  options.clock_from_dds = o.clock == "dds";
  if (!bw::is_loopback(options.server.listen)) {
    std::fprintf(
        stderr, "sas: bridge: listening on %s, beyond loopback: only on a trusted bridge network\n",
        o.listen.c_str());
  }
  StopSignals signals;
  bw::BridgeWebService service(options);
  std::printf("bridge web: %s\n", service.url().c_str());
  std::fflush(stdout);  // the demo and the tests read the address live
  const auto start = Steady::now();
  auto next_status = start;
  while (!StopSignals::requested()) {
    const auto now = Steady::now();
    if (o.run_for_s > 0.0 && std::chrono::duration<double>(now - start).count() >= o.run_for_s) {
      break;
    }
    if (now >= next_status) {
      service.publish_status();
      next_status += std::chrono::seconds(1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const bw::WebServerCounts counts = service.counts();
  std::printf(
      "bridge web: stopped: %llu updates, %llu HTTP requests (%llu errors), %llu browsers served, "
      "%llu dropped\n",
      static_cast<unsigned long long>(service.updates()),
      static_cast<unsigned long long>(counts.http_requests),
      static_cast<unsigned long long>(counts.http_errors),
      static_cast<unsigned long long>(counts.clients_accepted),
      static_cast<unsigned long long>(counts.clients_dropped));
  std::fflush(stdout);
}

}  // namespace sas::cli
