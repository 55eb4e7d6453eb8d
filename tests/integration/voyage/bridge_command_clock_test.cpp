// A bridge's alert commands during a replay (issue 23): `sas bridge --clock dds` and the web
// page stamp them with the replay's rt/sys/clock once it arrives, so a `roll_advisor --clock
// dds` (which refuses a command from its future) takes them; before the first clock message,
// and with --clock system, they carry the system clock.
#include <gtest/gtest.h>

#include <thread>

#include "sas/bridge_display/command_clock.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas/dds_common/participant_factory.h"
#include "sas/voyage_tools/input_publisher.h"

namespace {

namespace bd = sas::bridge_display;
namespace dc = sas::dds_common;
using namespace std::chrono_literals;
using sas::roll_advisor::SystemClock;

TEST(BridgeCommandClock, CommandsCarryTheReplaysTimeOnceItArrives) {
  dc::DomainIdLock domain;
  bd::BridgeLink link(domain.domain_id(), dc::Transport::kSharedMemory, "bridge_clock_test",
                      [](const bd::ReceivedMessage&) {});
  const bd::CommandClock replay(link, true), system(link, false);
  const sas::roll_advisor::TimeNs before = SystemClock().now();
  EXPECT_GE(replay.now(), before) << "no clock message yet: the system clock";

  dc::ParticipantPtr participant =
      dc::make_participant(domain.domain_id(), dc::Transport::kSharedMemory, "replayer");
  sas::voyage_tools::InputPublisher publisher(*participant);
  const std::uint64_t replayed = 1768456800ULL * 1000000000ULL;  // 2026-01-15 06:00 UTC
  publisher.publish_clock(replayed, 10.0);
  const auto until = std::chrono::steady_clock::now() + 20s;
  while (replay.now() != static_cast<sas::roll_advisor::TimeNs>(replayed) &&
         std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(10ms);
  EXPECT_EQ(replay.now(), static_cast<sas::roll_advisor::TimeNs>(replayed));
  EXPECT_GE(system.now(), before) << "--clock system keeps the system clock";
}

}  // namespace
