// The deployed pieces: the Fast DDS XML profiles under deploy/dds load and give the same QoS as
// the code, the loopback profile binds to 127.0.0.1 only, and the roll_advisor executable runs
// over shared memory on the default configuration, reports health, says it is starting while
// it builds the ship's hydrodynamic database into the `sas` cache (an empty SAS_CACHE_DIR of
// its own here), and stops cleanly on SIGTERM in the middle of that build with a last
// "stopping" report.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "roll_advisor_dds_peer.h"
#include "roll_advisor_fakes.h"
#include "sas/core/check.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas/roll_advisor/clock.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace dc = sas::dds_common;
namespace fs = std::filesystem;
using namespace std::chrono_literals;
using sas::roll_advisor::SystemClock;
using sas::roll_advisor::test::eventually;
using sas::roll_advisor::test::Peer;

const std::string kProfiles = std::string(SAS_SOURCE_DIR) + "/deploy/dds/roll_advisor_profiles.xml";

TEST(RollAdvisorProfiles, ShipProfilesLoadAndMatchTheCodeQos) {
  dc::load_xml_profiles(kProfiles, "roll_advisor_ship");
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos ship;
  ASSERT_EQ(factory->get_participant_qos_from_profile("roll_advisor_ship", ship),
            ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(ship.transport().use_builtin_transports);
  EXPECT_EQ(ship.transport().user_transports.size(), 2U);

  // The endpoint profiles say what topic_qos.h says, so loading the file changes nothing else.
  dc::DomainIdLock domain;
  dc::ParticipantPtr participant =
      dc::make_participant(domain.domain_id(), dc::Transport::kSharedMemory, "profile_check");
  fdds::Publisher* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  for (dc::TopicClass topic_class :
       {dc::TopicClass::kSensorStream, dc::TopicClass::kState, dc::TopicClass::kCommand}) {
    const fdds::DataWriterQos from_xml = dc::writer_qos(*publisher, topic_class);
    const fdds::DataWriterQos from_code = dc::writer_qos(topic_class);
    EXPECT_EQ(from_xml.reliability().kind, from_code.reliability().kind);
    EXPECT_EQ(from_xml.durability().kind, from_code.durability().kind);
    EXPECT_EQ(from_xml.history().kind, from_code.history().kind);
    EXPECT_EQ(from_xml.history().depth, from_code.history().depth);
    EXPECT_EQ(from_xml.resource_limits().max_samples, from_code.resource_limits().max_samples);
    EXPECT_EQ(from_xml.endpoint().history_memory_policy,
              from_code.endpoint().history_memory_policy);
    const fdds::DataReaderQos reader_xml = dc::reader_qos(*subscriber, topic_class, 2.0);
    const fdds::DataReaderQos reader_code = dc::reader_qos(topic_class, 2.0);
    EXPECT_EQ(reader_xml.reliability().kind, reader_code.reliability().kind);
    EXPECT_EQ(reader_xml.durability().kind, reader_code.durability().kind);
    EXPECT_EQ(reader_xml.history().depth, reader_code.history().depth);
    EXPECT_EQ(reader_xml.deadline().period, reader_code.deadline().period);
  }
  // A profile that is not in the file is an error naming it.
  try {
    dc::load_xml_profiles(kProfiles, "no_such_profile");
    ADD_FAILURE() << "expected an error";
  } catch (const sas::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("no participant profile \"no_such_profile\""),
              std::string::npos);
  }
}

// UDP sockets of this process bound to anything but 127.0.0.1 (from /proc/net/udp, hex
// little-endian addresses; 0100007F = 127.0.0.1).
int non_loopback_udp_sockets() {
  int count = 0;
  std::ifstream udp("/proc/self/net/udp");
  std::string line;
  std::getline(udp, line);  // header
  while (std::getline(udp, line)) {
    std::istringstream fields(line);
    std::string slot, local;
    fields >> slot >> local;
    if (local.rfind("0100007F:", 0) != 0) ++count;
  }
  return count;
}

TEST(RollAdvisorProfiles, LoopbackProfileAndLoopbackTransportStayOn127001) {
  dc::load_xml_profiles(kProfiles, "roll_advisor_loopback");
  dc::DomainIdLock domain;
  const int before = non_loopback_udp_sockets();
  {
    dc::ParticipantPtr from_profile =
        dc::make_participant_from_profile(domain.domain_id(), "roll_advisor_loopback");
    EXPECT_EQ(std::string(from_profile->get_qos().name().c_str()), "roll_advisor_loopback");
    dc::ParticipantPtr from_code =
        dc::make_participant(domain.domain_id(), dc::Transport::kUdpLoopback, "loopback_code");
    std::this_thread::sleep_for(200ms);
    EXPECT_EQ(non_loopback_udp_sockets(), before) << "a participant bound beyond loopback";
  }
  EXPECT_THROW(dc::make_participant(231, dc::Transport::kSharedMemory, "x"), sas::InputError);
}

TEST(RollAdvisorProcess, RunsReportsHealthAndStopsCleanlyOnSigterm) {
  dc::DomainIdLock domain;
  Peer peer(domain.domain_id());
  const std::string binary = std::string(SAS_BINARY_DIR) + "/bin/roll_advisor";
  const std::string config = std::string(SAS_SOURCE_DIR) + "/config/service/default.pbtxt";
  const std::string domain_text = std::to_string(domain.domain_id());
  // Fast DDS and spdlog write to stdout: the child's output goes to a log file. Everything is
  // prepared before fork(): between fork and exec only async-signal-safe calls.
  const std::string log =
      (fs::temp_directory_path() / ("roll_advisor_" + std::to_string(getpid()) + ".log")).string();
  const fs::path cache =
      fs::temp_directory_path() / ("roll_advisor_cache_" + std::to_string(getpid()));
  const std::string cache_variable = "SAS_CACHE_DIR=" + cache.string();
  char* const environment[] = {const_cast<char*>(cache_variable.c_str()), nullptr};
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) dup2(fd, STDOUT_FILENO);
    execle(binary.c_str(), binary.c_str(), "--config", config.c_str(), "--domain",
           domain_text.c_str(), "--run-for-s", "300", static_cast<char*>(nullptr), environment);
    _exit(127);
  }
  const auto health_of = [&](auto predicate) {
    return eventually(
        [&] {
          peer.poll();
          for (const auto& health : peer.healths) {
            if (health.service() == "roll_advisor" && predicate(health)) return true;
          }
          return false;
        },
        60s);  // generous: CI runs this beside other tests on 2 cores
  };
  const bool matched = eventually([&] { return peer.matched(); }, 60s);
  EXPECT_TRUE(matched);
  if (matched) {
    // Inputs arrive while the database is built (about 80 s on the simulator's grid): no
    // evaluation yet, health says starting and why, nothing fails.
    const sas::roll_advisor::TimeNs now = SystemClock().now();
    peer.send(sas::roll_advisor::test::spectrum_sample(now, 5.0));
    peer.stream_nav(10.0, 12.0);
    EXPECT_TRUE(health_of([](const sas::dds::ServiceHealthV1& health) {
      return health.state() == sas::dds::SERVICE_STATE_STARTING &&
             health.state_reason().find("preparing the ship model of c11 LC1") !=
                 std::string::npos &&
             health.state_reason().find("building its hydrodynamic database") !=
                 std::string::npos &&
             health.evaluations_failed() == 0;
    }));
  }
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  std::error_code ignored;
  fs::remove(log, ignored);
  fs::remove_all(cache, ignored);
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  if (matched) {
    EXPECT_TRUE(health_of([](const sas::dds::ServiceHealthV1& health) {
      return health.state() == sas::dds::SERVICE_STATE_STOPPING;
    }));
  }
}

}  // namespace
