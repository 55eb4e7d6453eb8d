// sas bridge: the bridge alert feed of the roll advisor. Subscribes to rt/bam/alerts,
// rt/prr/risk, rt/prr/polar and rt/sys/health; on a terminal it shows the active alerts, the
// risk figures and the polar grid, and the officer acknowledges or silences the selected alert
// (AlertCommandV1 on rt/bam/alert_commands; the service answers through the alert states).
// --plain prints one line per alert change, risk update, polar and health change instead (no
// tty, no ANSI): what the demo shows. --export-polar writes every new polar as PNG.
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

#include "bridge_signals.h"
#include "bridge_terminal.h"
#include "bridge_web_run.h"
#include "sas/bridge_display/bridge_feed.h"
#include "sas/bridge_display/bridge_lines.h"
#include "sas/bridge_display/bridge_link.h"
#include "sas/bridge_display/bridge_screen.h"
#include "sas/bridge_display/command_clock.h"
#include "sas/bridge_display/polar_export.h"
#include "sas/core/check.h"
#include "sas/roll_advisor/clock.h"

namespace sas::cli {

namespace bridge_command {

namespace bd = sas::bridge_display;
using Steady = std::chrono::steady_clock;

struct Options {
  unsigned domain = 0;
  std::string transport = "shm";
  bool plain = false;
  bool no_colour = false;
  double run_for_s = 0.0;
  double until_idle_s = 0.0;
  std::string export_polar;
  std::string source = "bridge-sas";
  bool web = false;  // --web: the page of services/bridge_web instead
  BridgeWebRunOptions web_options;
};

// Messages from the DDS listener threads to the display loop.
class Inbox {
 public:
  void push(const bd::ReceivedMessage& message) {
    {
      std::lock_guard lock(mutex_);
      messages_.push_back(message);
    }
    arrived_.notify_one();
  }
  std::deque<bd::ReceivedMessage> take(std::chrono::milliseconds wait) {
    std::unique_lock lock(mutex_);
    arrived_.wait_for(lock, wait, [&] { return !messages_.empty(); });
    std::deque<bd::ReceivedMessage> taken;
    taken.swap(messages_);
    return taken;
  }

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<bd::ReceivedMessage> messages_;
};

dds_common::Transport transport_of(const std::string& text) {
  // "udp" is short for the only UDP this tool uses: 127.0.0.1.
  return dds_common::parse_transport(text == "udp" ? std::string("udp-loopback") : text);
}

void validate(const Options& o) {
  SAS_THROW_UNLESS(o.domain <= dds_common::kMaxDomainId, "bridge: --domain must be 0..",
                   dds_common::kMaxDomainId, ", got ", o.domain);
  SAS_THROW_UNLESS(std::isfinite(o.run_for_s) && o.run_for_s >= 0.0,
                   "bridge: --run-for-s must be >= 0 s (0: until a signal), got ", o.run_for_s);
  SAS_THROW_UNLESS(std::isfinite(o.until_idle_s) && o.until_idle_s >= 0.0,
                   "bridge: --until-idle-s must be >= 0 s (0: never), got ", o.until_idle_s);
  SAS_THROW_UNLESS(
      o.export_polar.empty() ||
          (o.export_polar.size() > 4 && o.export_polar.substr(o.export_polar.size() - 4) == ".png"),
      "bridge: --export-polar must name a .png file, got \"", o.export_polar, "\"");
  SAS_THROW_UNLESS(!o.source.empty(), "bridge: --source must not be empty");
  SAS_THROW_UNLESS(o.web_options.clock == "system" || o.web_options.clock == "dds",
                   "bridge: --clock must be system or dds, got \"", o.web_options.clock, "\"");
}

void print_line(const std::string& line) {
  std::fputs(line.c_str(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);  // the demo script reads the feed live
}

// Why a run ended: a signal, the run time or the idle time; none while it goes on.
std::optional<std::string> end_reason(const Options& o, Steady::time_point start,
                                      Steady::time_point last_traffic) {
  const auto now = Steady::now();
  const auto seconds = [](Steady::duration d) { return std::chrono::duration<double>(d).count(); };
  if (StopSignals::requested()) return "signal";
  if (o.run_for_s > 0.0 && seconds(now - start) >= o.run_for_s) return "run time over";
  if (o.until_idle_s > 0.0 && seconds(now - last_traffic) >= o.until_idle_s) {
    char text[64];
    std::snprintf(text, sizeof text, "no alert, risk or polar for %.0f s", o.until_idle_s);
    return std::string(text);
  }
  return std::nullopt;
}

// Writes the current polar; in the plain feed says so. False when there is none yet.
bool export_polar(const Options& o, const bd::BridgeState& state, bool plain) {
  if (o.export_polar.empty() || !state.polar()) return false;
  bd::write_polar_png(o.export_polar, *state.polar(), state.risk());
  if (plain) {
    print_line(bd::utc_time_text(state.polar()->stamp_ns) + " POLAR  written " + o.export_polar);
  }
  return true;
}

void finish(const Options& o, bool exported) {
  if (!o.export_polar.empty() && !exported) {
    std::fprintf(stderr, "sas: bridge: no polar lookup received, %s not written\n",
                 o.export_polar.c_str());
    std::exit(1);
  }
}

void run_plain(const Options& o) {
  bd::BridgeFeed feed;
  Inbox inbox;
  StopSignals signals;
  bd::BridgeLink link(o.domain, transport_of(o.transport), "sas_bridge",
                      [&](const bd::ReceivedMessage& message) { inbox.push(message); });
  const auto start = Steady::now();
  auto last_traffic = start;
  bool exported = false;
  std::optional<std::string> reason;
  while (!(reason = end_reason(o, start, last_traffic))) {
    for (const bd::ReceivedMessage& received : inbox.take(std::chrono::milliseconds(100))) {
      if (bd::BridgeFeed::is_traffic(received.message)) last_traffic = Steady::now();
      for (const std::string& line : feed.apply(received.message)) print_line(line);
      if (feed.polar_changed()) exported = export_polar(o, feed.state(), true) || exported;
    }
  }
  const bd::FeedCounts& counts = feed.counts();
  char summary[200];
  std::snprintf(summary, sizeof summary,
                " END    feed stopped (%s): %d alert changes, %d risk updates, %d polars, %zu "
                "alerts active",
                reason->c_str(), counts.alert_changes, counts.risk_updates, counts.polar_updates,
                feed.state().active_alerts().size());
  print_line(bd::utc_time_text(roll_advisor::SystemClock().now()) + summary);
  finish(o, exported);
}

// Sends `type` for the selected alert; returns the status line.
std::string command_selected(bd::BridgeLink& link, const bd::CommandClock& clock,
                             const bd::BridgeState& state, roll_advisor::AlertCommandType type,
                             const std::string& source) {
  const char* verb =
      type == roll_advisor::AlertCommandType::kAcknowledge ? "acknowledge" : "silence";
  const std::optional<roll_advisor::AlertCommand> command =
      state.command_for_selected(type, clock.now(), source);
  if (!command) return std::string("no active alert to ") + verb;
  const bool sent = link.send(*command);
  return std::string(verb) + (sent ? " sent for alert " : " NOT sent (DDS refused) for alert ") +
         std::to_string(command->id) + "." + std::to_string(command->instance);
}

void run_interactive(const Options& o) {
  bd::BridgeFeed feed;
  Inbox inbox;
  StopSignals signals;
  bd::BridgeLink link(o.domain, transport_of(o.transport), "sas_bridge",
                      [&](const bd::ReceivedMessage& message) { inbox.push(message); });
  const bd::CommandClock clock(link, o.web_options.clock == "dds");
  RawTerminal terminal;
  const bool colour =
      !o.no_colour && std::getenv("TERM") != nullptr && std::string(std::getenv("TERM")) != "dumb";
  const auto start = Steady::now();
  auto last_traffic = start;
  auto last_draw = Steady::time_point{};
  bool exported = false, dirty = true, quit = false;
  std::string status = "waiting for the roll advisor";
  while (!quit && !end_reason(o, start, last_traffic)) {
    switch (terminal.read_key(50)) {
      case BridgeKey::kUp:
        feed.state().move_selection(-1);
        dirty = true;
        break;
      case BridgeKey::kDown:
        feed.state().move_selection(1);
        dirty = true;
        break;
      case BridgeKey::kAcknowledge:
        status = command_selected(link, clock, feed.state(),
                                  roll_advisor::AlertCommandType::kAcknowledge, o.source);
        dirty = true;
        break;
      case BridgeKey::kSilence:
        status = command_selected(link, clock, feed.state(),
                                  roll_advisor::AlertCommandType::kSilence, o.source);
        dirty = true;
        break;
      case BridgeKey::kExport:
        status = o.export_polar.empty()                 ? "no --export-polar FILE.png given"
                 : export_polar(o, feed.state(), false) ? "polar written to " + o.export_polar
                                                        : "no polar received yet";
        dirty = true;
        break;
      case BridgeKey::kQuit:
        quit = true;
        break;
      case BridgeKey::kNone:
        break;
    }
    for (const bd::ReceivedMessage& received : inbox.take(std::chrono::milliseconds(0))) {
      if (bd::BridgeFeed::is_traffic(received.message)) last_traffic = Steady::now();
      feed.apply(received.message);
      if (feed.polar_changed()) exported = export_polar(o, feed.state(), false) || exported;
      dirty = true;
    }
    // Redraw on change, and every second for the clock.
    if (dirty || Steady::now() - last_draw > std::chrono::seconds(1)) {
      bd::ScreenOptions screen;
      RawTerminal::size(screen.width, screen.height);
      screen.colour = colour;
      screen.now_ns = roll_advisor::SystemClock().now();
      screen.status = status;
      std::string text;
      for (const std::string& line : bd::screen_lines(feed.state(), screen)) text += line + "\n";
      if (!text.empty()) text.pop_back();
      RawTerminal::draw(text);
      last_draw = Steady::now();
      dirty = false;
    }
  }
  finish(o, exported);
}

}  // namespace bridge_command

void register_bridge(CLI::App& app) {
  using namespace bridge_command;
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "bridge", "bridge alert feed: alerts, risk and polar of the roll advisor (DDS)");
  command->add_option("--domain", options->domain, "DDS domain id (0..230)");
  command->add_option("--transport", options->transport, "shm | udp (UDP on 127.0.0.1 only)");
  command->add_flag("--plain", options->plain,
                    "one line per alert change and risk update, no terminal needed");
  command->add_flag("--no-colour", options->no_colour, "no ANSI colours on the display");
  command->add_option("--run-for-s", options->run_for_s, "stop after this many seconds");
  command->add_option("--until-idle-s", options->until_idle_s,
                      "stop when no alert, risk or polar came for this many seconds");
  command->add_option("--export-polar", options->export_polar,
                      "write the current polar as PNG (on every new polar)");
  command->add_option("--source", options->source,
                      "workstation name sent with commands (\"bridge...\" = task station)");
  command->add_flag("--web", options->web,
                    "serve the bridge display as a web page (HTTP + WebSocket), see --listen");
  command->add_option("--listen", options->web_options.listen,
                      "with --web: HOST:PORT to listen on (default 127.0.0.1:8080, loopback)");
  command->add_option("--page-dir", options->web_options.page_dir,
                      "with --web: folder of the page's files (default: services/bridge_web/web)");
  command->add_option("--clock", options->web_options.clock,
                      "system | dds (stamp alert commands with a replay's rt/sys/clock)");
  command->add_option("--security-pki", options->web_options.security_pki,
                      "with --web: DDS Security as the bridge workstation (a make_pki.sh folder)");
  command->callback([options] {
    validate(*options);
    if (options->web) {
      BridgeWebRunOptions web = options->web_options;
      web.domain = options->domain;
      web.transport = options->transport;
      web.run_for_s = options->run_for_s;
      web.source = options->source == "bridge-sas" ? std::string("bridge-web") : options->source;
      run_bridge_web(web);
    } else if (options->plain) {
      run_plain(*options);
    } else {
      run_interactive(*options);
    }
  });
}

}  // namespace sas::cli
