// The bridge alert feed against the roll advisor (service_under_test.h) over shared memory:
//  - `sas bridge --plain` prints what an officer needs when the sea rises from Hs 1 m to 3.5 m
//    (the fake evaluator's p95 goes to 30 deg: a parametric-roll alarm), writes the polar PNG
//    and stops by itself once the service is quiet (--until-idle-s);
//  - the bridge's DDS link silences and acknowledges the selected alarm: the service answers
//    with the new states (libs/risk's alert manager), and refuses a category A acknowledgement
//    from a workstation that is not the bridge task station.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <mutex>

#include "roll_advisor_dds_peer.h"
#include "sas/bridge_display/bridge_feed.h"
#include "sas/bridge_display/bridge_link.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas/risk/alert_catalogue.h"
#include "sas_cli_runner.h"
#include "service_under_test.h"

namespace {

namespace fs = std::filesystem;
namespace bd = sas::bridge_display;
using namespace std::chrono_literals;
using sas::roll_advisor::SystemClock;
using sas::roll_advisor::test::eventually;

TEST(BridgeFeedProcess, PlainFeedShowsTheAlarmTheRiskAndWritesThePolar) {
  sas::dds_common::DomainIdLock domain;
  sas::hil_test::ServiceUnderTest service(domain.domain_id());
  service.evaluator.with_polar = true;
  sas::roll_advisor::test::Peer peer(domain.domain_id());
  ASSERT_TRUE(eventually([&] { return peer.matched(); }));

  const fs::path png =
      fs::temp_directory_path() / ("bridge_" + std::to_string(::getpid()) + ".png");
  auto bridge = std::async(std::launch::async, [&] {
    return sas::test::run_sas("bridge --plain --until-idle-s 3 --run-for-s 60 --export-polar " +
                              png.string() + " --domain " + std::to_string(domain.domain_id()));
  });
  peer.send(sas::roll_advisor::test::spectrum_sample(SystemClock().now(), 3.5, 13.0));
  peer.stream_nav(0.0, 5.6);
  ASSERT_TRUE(eventually([&] {
    peer.poll();
    return !peer.risks.empty() && !peer.alerts.empty();
  }));
  // Keep the nav stream going (unchanged: no new evaluations) until the bridge has stopped.
  while (bridge.wait_for(50ms) != std::future_status::ready) peer.poll();
  const sas::test::CliResult run = bridge.get();
  std::printf("%s", run.out.c_str());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find(" ALERT  ALARM ACTIVE-UNACKNOWLEDGED  Parametric roll p95 30 deg"),
            std::string::npos);
  EXPECT_NE(run.out.find(" RISK   HDG 000 deg  STW 5.6 kn  Hs 3.5 m"), std::string::npos);
  EXPECT_NE(run.out.find("p95 30.1 deg  P(>15 deg) 0.50  P(>25 deg) 0.50"), std::string::npos);
  EXPECT_NE(run.out.find("advice: HDG 029 deg at 5.6 kn"), std::string::npos);
  EXPECT_NE(run.out.find(" POLAR  2 speeds x 2 headings, 4 cells not recommended"),
            std::string::npos);
  EXPECT_NE(run.out.find(" POLAR  written " + png.string()), std::string::npos);
  EXPECT_NE(run.out.find(" END    feed stopped (no alert, risk or polar for 3 s)"),
            std::string::npos);
  EXPECT_EQ(run.out.find("\x1b["), std::string::npos) << "no ANSI in the plain feed";
  std::ifstream file(png, std::ios::binary);
  char signature[8] = {};
  file.read(signature, 8);
  EXPECT_EQ(std::string(signature, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  fs::remove(png);
}

// The display state behind a DDS link, as `sas bridge` keeps it.
struct Display {
  std::mutex mutex;
  bd::BridgeFeed feed;
  std::optional<sas::roll_advisor::Alert> roll_alert() {
    std::lock_guard lock(mutex);
    const auto found = feed.state().alerts().find({sas::risk::kParametricRollAlertId, 1});
    if (found == feed.state().alerts().end()) return std::nullopt;
    return found->second;
  }
};

TEST(BridgeFeedProcess, SilenceAndAcknowledgeGoBackOverDds) {
  sas::dds_common::DomainIdLock domain;
  sas::hil_test::ServiceUnderTest service(domain.domain_id());
  sas::roll_advisor::test::Peer peer(domain.domain_id());
  Display display;
  bd::BridgeLink link(domain.domain_id(), sas::dds_common::Transport::kSharedMemory, "bridge_test",
                      [&](const bd::ReceivedMessage& received) {
                        std::lock_guard lock(display.mutex);
                        display.feed.apply(received.message);
                      });
  ASSERT_TRUE(eventually([&] { return peer.matched() && link.matched(); }));
  peer.send(sas::roll_advisor::test::spectrum_sample(SystemClock().now(), 3.5, 13.0));
  peer.stream_nav(0.0, 5.6);
  const auto in_state = [&](sas::roll_advisor::AlertState state) {
    return eventually([&] {
      peer.poll();
      const auto alert = display.roll_alert();
      return alert && alert->state == state;
    });
  };
  ASSERT_TRUE(in_state(sas::roll_advisor::AlertState::kActiveUnacknowledged));
  // Sent outside the display's lock: in one process Fast DDS delivers the service's answer on
  // the sending thread, into the handler that takes that lock.
  const auto send_for_selected = [&](sas::roll_advisor::AlertCommandType type,
                                     const std::string& source) {
    std::optional<sas::roll_advisor::AlertCommand> command;
    {
      std::lock_guard lock(display.mutex);
      command = display.feed.state().command_for_selected(type, SystemClock().now(), source);
    }
    ASSERT_TRUE(command);
    EXPECT_EQ(command->id, sas::risk::kParametricRollAlertId);
    EXPECT_TRUE(link.send(*command));
  };
  const std::uint32_t raised_revision = display.roll_alert()->revision;

  send_for_selected(sas::roll_advisor::AlertCommandType::kSilence, "bridge-test");
  EXPECT_TRUE(in_state(sas::roll_advisor::AlertState::kActiveSilenced));
  // A remote workstation may not acknowledge a category A alert: nothing changes.
  send_for_selected(sas::roll_advisor::AlertCommandType::kAcknowledge, "remote-office");
  std::this_thread::sleep_for(500ms);
  peer.poll();
  EXPECT_EQ(display.roll_alert()->state, sas::roll_advisor::AlertState::kActiveSilenced);
  send_for_selected(sas::roll_advisor::AlertCommandType::kAcknowledge, "bridge-test");
  EXPECT_TRUE(in_state(sas::roll_advisor::AlertState::kActiveAcknowledged));
  EXPECT_GE(display.roll_alert()->revision, raised_revision + 2);
}

}  // namespace
