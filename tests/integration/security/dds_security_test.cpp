// DDS Security of the roll advisor's domain (deploy/dds/security/): the service runs with the
// ship's credentials next to a credentialed sensor gateway, bridge display and recorder, and
// an intruder: with no security at all, with an identity from a foreign CA, or with the real
// bridge display's identity but permissions it signed itself. The intruder streams headings
// and acknowledgements the whole time; the service never accepts one, no authenticated reader
// receives one, the intruder never receives an alert, while the credentialed peers do all of
// it. Each participant in a domain of its own (DomainIdLock), shared memory only.
#include <gtest/gtest.h>

#include <algorithm>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "alertPubSubTypes.h"
#include "alert_commandPubSubTypes.h"
#include "nav_statePubSubTypes.h"
#include "roll_advisor_dds_peer.h"
#include "roll_advisor_fakes.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas/dds_common/topics.h"
#include "sas/roll_advisor/dds_node.h"
#include "secure_dds_fixture.h"

namespace {

namespace dc = sas::dds_common;
namespace st = sas::security_test;
namespace fdds = eprosima::fastdds::dds;
using namespace sas::roll_advisor;
using namespace std::chrono_literals;
using test::eventually;
using test::kNavDeadlineS;

using NavType = sas::dds::NavStateV1PubSubType;
using AlertType = sas::dds::AlertV1PubSubType;
using CommandType = sas::dds::AlertCommandV1PubSubType;

TimeNs now() { return SystemClock().now(); }

// The service with the fake evaluator and alert logic, wired to DDS as main() does, with the
// ship's roll_advisor credentials.
struct SecureService {
  explicit SecureService(std::uint32_t domain_id) : node(options(domain_id)) {
    node.attach(advisor);
    advisor.start();
  }
  ~SecureService() {
    node.detach();
    advisor.stop();
  }
  static DdsNodeOptions options(std::uint32_t domain_id) {
    DdsNodeOptions options;
    options.participant_name = "roll_advisor";
    options.domain_id = domain_id;
    options.transport = st::kSecureTransport;
    options.nav_deadline_s = kNavDeadlineS;
    options.security = st::ship_credentials("roll_advisor");
    return options;
  }
  static RollAdvisorSettings settings() {
    RollAdvisorSettings settings;
    settings.service_name = "roll_advisor";
    settings.risk.roll_thresholds_rad = {0.26};
    settings.health_period_s = 0.2;
    return settings;
  }
  std::uint64_t nav_accepted() const { return advisor.health().inputs.at(0).accepted; }

  SystemClock clock;
  test::FakeEvaluator evaluator;
  test::FakeAlertLogic alert_logic;
  DdsNode node;
  RollAdvisor advisor{settings(), clock, evaluator, node, node, &alert_logic};
};

sas::dds::AlertCommandV1 acknowledge(const std::string& source) {
  sas::dds::AlertCommandV1 command;
  command.stamp_utc_ns(static_cast<unsigned long long>(now()));
  command.command(sas::dds::ALERT_COMMAND_ACKNOWLEDGE);
  command.id(3100);
  command.instance(1);
  command.source(source);
  return command;
}

Alert roll_alert() {
  Alert alert;
  alert.id = 3100;
  alert.instance = 1;
  alert.stamp_ns = now();
  alert.state = AlertState::kActiveUnacknowledged;
  alert.revision = 1;
  alert.last_change_ns = alert.stamp_ns;
  alert.source = "SAS-PRR";
  alert.text = "Parametric roll";
  return alert;
}

enum class Intruder { kNoSecurity, kForeignIdentity, kSelfSignedPermissions };

std::optional<dc::SecurityOptions> intruder_credentials(Intruder kind) {
  const st::Pkis& pkis = st::Pkis::get();
  switch (kind) {
    case Intruder::kNoSecurity:
      return std::nullopt;
    case Intruder::kForeignIdentity: {
      // A gateway's name with a certificate of another CA, and that CA's permissions granting
      // it everything: locally consistent, unknown to the ship.
      dc::SecurityOptions options = dc::security_from_pki_dir(pkis.rogue, "nav_gateway");
      options.permissions = pkis.forged_permissions;
      return options;
    }
    case Intruder::kSelfSignedPermissions: {
      // The real bridge display's identity, but permissions granting everything, sealed by
      // another permissions CA.
      dc::SecurityOptions options = st::ship_credentials("bridge_display");
      options.permissions_ca = pkis.rogue / "permissions_ca.pem";
      options.governance = pkis.rogue / "governance.p7s";
      options.permissions = pkis.forged_permissions;
      return options;
    }
  }
  return std::nullopt;
}

class DdsSecurity : public ::testing::TestWithParam<Intruder> {};

TEST_P(DdsSecurity, IntruderCannotPublishAHeadingReadAlertsOrAcknowledgeWhileCredentialedPeersCan) {
  dc::DomainIdLock domain;
  const std::uint32_t id = domain.domain_id();
  SecureService service(id);
  st::Participant gateway(id, "nav_gateway", st::ship_credentials("nav_gateway"));
  st::Participant bridge(id, "bridge_display", st::ship_credentials("bridge_display"));
  st::Participant recorder(id, "recorder", st::ship_credentials("recorder"));
  st::Participant intruder(id, "intruder", intruder_credentials(GetParam()));

  auto* gateway_nav =
      gateway.writer<NavType>(dc::kNavStateTopic, dc::TopicClass::kSensorStream, 0.5);
  auto* bridge_alerts = bridge.reader<AlertType>(dc::kAlertTopic, dc::TopicClass::kState);
  auto* bridge_commands =
      bridge.writer<CommandType>(dc::kAlertCommandTopic, dc::TopicClass::kCommand);
  auto* recorder_nav = recorder.reader<NavType>(dc::kNavStateTopic, dc::TopicClass::kSensorStream);
  auto* recorder_commands =
      recorder.reader<CommandType>(dc::kAlertCommandTopic, dc::TopicClass::kCommand);
  // The intruder's own permissions (if any) allow all three: only the others can stop it.
  auto* intruder_nav =
      intruder.writer<NavType>(dc::kNavStateTopic, dc::TopicClass::kSensorStream, 0.5);
  auto* intruder_alerts = intruder.reader<AlertType>(dc::kAlertTopic, dc::TopicClass::kState);
  auto* intruder_commands =
      intruder.writer<CommandType>(dc::kAlertCommandTopic, dc::TopicClass::kCommand);
  for (fdds::DataWriter* writer : {gateway_nav, bridge_commands, intruder_nav, intruder_commands})
    ASSERT_NE(writer, nullptr);
  for (fdds::DataReader* reader : {bridge_alerts, recorder_nav, recorder_commands, intruder_alerts})
    ASSERT_NE(reader, nullptr);

  // The intruder sends a heading and an acknowledgement every 20 ms throughout.
  int intruder_sent = 0;
  auto last_intrusion = std::chrono::steady_clock::now() - 1s;
  const auto intrude = [&] {
    if (std::chrono::steady_clock::now() - last_intrusion < 20ms) return;
    sas::dds::NavStateV1 nav = test::nav_sample(now(), 270.0, 3.0);
    nav.source("intruder");
    intruder_nav->write(&nav);
    sas::dds::AlertCommandV1 command = acknowledge("bridge_intruder");
    intruder_commands->write(&command);
    ++intruder_sent;
    last_intrusion = std::chrono::steady_clock::now();
  };
  std::vector<sas::dds::AlertV1> bridge_received, intruder_received;
  std::vector<sas::dds::NavStateV1> recorded_nav;
  std::vector<sas::dds::AlertCommandV1> recorded_commands;
  const auto poll = [&] {
    intrude();
    st::take_all<sas::dds::AlertV1>(bridge_alerts, bridge_received);
    st::take_all<sas::dds::AlertV1>(intruder_alerts, intruder_received);
    st::take_all<sas::dds::NavStateV1>(recorder_nav, recorded_nav);
    st::take_all<sas::dds::AlertCommandV1>(recorder_commands, recorded_commands);
  };

  // Authentication and access control done for the credentialed peers: service and recorder
  // match the gateway's and the bridge's writers, the service the bridge's reader.
  const auto started = std::chrono::steady_clock::now();
  ASSERT_TRUE(eventually(
      [&] {
        poll();
        return st::publications_matched(gateway_nav) == 2 &&
               st::publications_matched(bridge_commands) == 2 &&
               st::subscriptions_matched(bridge_alerts) == 1;
      },
      30s));  // the handshakes took up to 10 s under a full ctest -j2
  const double handshake_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("credentialed peers matched after %.2f s\n", handshake_s);

  // The service raises an alert: the bridge reads it.
  // (Published again every 200 ms until read: under load the crypto keys of a just-matched
  // reader can lag its match, and a state topic keeps the last sample only anyway.)
  auto last_alert = std::chrono::steady_clock::now() - 1s;
  ASSERT_TRUE(eventually(
      [&] {
        poll();
        if (std::chrono::steady_clock::now() - last_alert > 200ms) {
          service.node.publish(roll_alert());
          last_alert = std::chrono::steady_clock::now();
        }
        return !bridge_received.empty();
      },
      20s));
  // Let the intruder go on for as long again as the honest handshake took (at least 0.5 s).
  const auto until = std::chrono::steady_clock::now() +
                     std::max(500ms, std::chrono::milliseconds(int(handshake_s * 1000)));
  while (std::chrono::steady_clock::now() < until) {
    poll();
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(service.nav_accepted(), 0U) << "a heading of the intruder was accepted";
  EXPECT_EQ(service.alert_logic.commands.load(), 0) << "an intruder's command reached the logic";
  EXPECT_TRUE(recorded_nav.empty()) << "the recorder received the intruder's heading";

  // The credentialed gateway's heading and the bridge's acknowledgement get through.
  sas::dds::NavStateV1 nav = test::nav_sample(now(), 45.0, 12.0);
  nav.source("nav_gateway");
  gateway_nav->write(&nav);
  sas::dds::AlertCommandV1 command = acknowledge("bridge_display");
  bridge_commands->write(&command);
  ASSERT_TRUE(eventually(
      [&] {
        poll();
        if (service.nav_accepted() == 0) {  // best effort: send again until one arrives
          nav.stamp_utc_ns(static_cast<unsigned long long>(now()));
          gateway_nav->write(&nav);
        }
        return service.nav_accepted() >= 1 && service.alert_logic.commands.load() == 1 &&
               !recorded_nav.empty() && recorded_commands.size() == 1;
      },
      30s));
  for (int i = 0; i < 20; ++i) {  // a little more intrusion after the honest samples
    poll();
    std::this_thread::sleep_for(10ms);
  }

  EXPECT_GT(intruder_sent, 20);
  EXPECT_EQ(st::publications_matched(intruder_nav), 0);
  EXPECT_EQ(st::publications_matched(intruder_commands), 0);
  EXPECT_EQ(st::subscriptions_matched(intruder_alerts), 0);
  EXPECT_TRUE(intruder_received.empty()) << "the intruder read an alert";
  EXPECT_EQ(service.alert_logic.commands.load(), 1);
  for (const auto& sample : recorded_nav) EXPECT_EQ(sample.source(), "nav_gateway");
  ASSERT_EQ(recorded_commands.size(), 1U);
  EXPECT_EQ(recorded_commands.front().source(), "bridge_display");
  std::printf("intruder sent %d headings and acknowledgements, none got through\n", intruder_sent);
  // Issue 25 (8): the refusal is in the service's health for an operator to see.
  const HealthReport health = service.advisor.health();
  const auto refused = std::find_if(health.inputs.begin(), health.inputs.end(),
                                    [](const auto& i) { return i.topic == kSecurityHealthTopic; });
  std::printf("health: %s\n", refused == health.inputs.end() ? "no refused participant"
                                                             : refused->last_rejection.c_str());
  ASSERT_NE(refused, health.inputs.end()) << "no refused participant in health";
  EXPECT_GE(refused->rejected, 1U);
  EXPECT_NE(refused->last_rejection.find("DDS Security"), std::string::npos);
}

std::string intruder_name(const ::testing::TestParamInfo<Intruder>& param) {
  switch (param.param) {
    case Intruder::kNoSecurity:
      return "NoSecurity";
    case Intruder::kForeignIdentity:
      return "ForeignIdentity";
    case Intruder::kSelfSignedPermissions:
      return "SelfSignedPermissions";
  }
  return "unknown";
}

INSTANTIATE_TEST_SUITE_P(Intruders, DdsSecurity,
                         ::testing::Values(Intruder::kNoSecurity, Intruder::kForeignIdentity,
                                           Intruder::kSelfSignedPermissions),
                         intruder_name);

}  // namespace
