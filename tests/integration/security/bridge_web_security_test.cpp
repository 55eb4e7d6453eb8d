// The bridge web display under DDS Security as the bridge workstation (make_pki.sh's
// bridge_display identity, `sas bridge --web --security-pki`): the service's alert reaches a
// browser's socket and the page's Acknowledge reaches the service as an AlertCommandV1; without
// credentials the same display hears nothing of the secured domain.
#include <google/protobuf/struct.pb.h>
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "alertPubSubTypes.h"
#include "alert_commandPubSubTypes.h"
#include "browser_socket.h"
#include "sas/bridge_web/bridge_web_service.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas/dds_common/topics.h"
#include "sas/roll_advisor/conversions.h"
#include "secure_dds_fixture.h"

namespace sas::security_test {
namespace {

namespace bw = sas::bridge_web;
namespace ra = sas::roll_advisor;
namespace pb = google::protobuf;
using namespace std::chrono_literals;

using Browser = sas::test::BrowserSocket;

bw::BridgeWebOptions bridge_options(std::uint32_t domain,
                                    const std::optional<dc::SecurityOptions>& security) {
  bw::BridgeWebOptions options;
  options.server.listen = bw::ListenAddress{"127.0.0.1", 0};
  options.server.static_dir = bw::bundled_page_dir();
  options.domain_id = domain;
  options.transport = kSecureTransport;
  options.security = security;
  return options;
}

sas::dds::AlertV1 alarm() {
  ra::Alert alert;
  alert.id = 3001;
  alert.instance = 1;
  alert.priority = ra::AlertPriority::kAlarm;
  alert.state = ra::AlertState::kActiveUnacknowledged;
  alert.revision = 1;
  alert.stamp_ns = ra::SystemClock().now();
  alert.last_change_ns = alert.stamp_ns;
  alert.source = "SAS-PRR";
  alert.text = "Parametric roll p95 31 deg";
  return ra::to_dds(alert);
}

TEST(BridgeWebSecurity, TheBridgeWorkstationSeesAlertsAndItsAcknowledgeReachesTheService) {
  dc::DomainIdLock domain;
  // The service's side with the ship's roll_advisor credentials.
  Participant service(domain.domain_id(), "roll_advisor", ship_credentials("roll_advisor"));
  fdds::DataWriter* alerts =
      service.writer<sas::dds::AlertV1PubSubType>(dc::kAlertTopic, dc::TopicClass::kState);
  fdds::DataReader* commands = service.reader<sas::dds::AlertCommandV1PubSubType>(
      dc::kAlertCommandTopic, dc::TopicClass::kCommand);
  ASSERT_NE(alerts, nullptr);
  ASSERT_NE(commands, nullptr);

  bw::BridgeWebService bridge(
      bridge_options(domain.domain_id(), ship_credentials("bridge_display")));
  const auto until = std::chrono::steady_clock::now() + 30s;  // the handshakes take a while
  while ((publications_matched(alerts) < 1 || subscriptions_matched(commands) < 1) &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_GE(publications_matched(alerts), 1);
  ASSERT_GE(subscriptions_matched(commands), 1);

  // Matched on the service's side is not yet matched on the bridge's (the secure handshake of
  // each endpoint pair finishes on its own time): new revisions until one arrives.
  Browser browser(bridge.port());
  std::optional<pb::Struct> alert;
  for (std::uint32_t revision = 1; revision <= 20 && !alert; ++revision) {
    sas::dds::AlertV1 sample = alarm();
    sample.revision(revision);
    alerts->write(&sample);
    alert = browser.next("alert", 1s);
  }
  ASSERT_TRUE(alert);
  EXPECT_EQ(alert->fields().at("alert").struct_value().fields().at("key").string_value(), "3001.1");
  // The same for the command: acknowledged again until the service has one.
  std::vector<sas::dds::AlertCommandV1> received;
  for (int attempt = 0; attempt < 10 && received.empty(); ++attempt) {
    browser.send(R"({"command":"acknowledge","id":3001,"instance":1})");
    const auto result = browser.next("command_result", 5s);
    ASSERT_TRUE(result);
    EXPECT_TRUE(result->fields().at("ok").bool_value());
    for (int i = 0; i < 50 && received.empty(); ++i) {
      take_all<sas::dds::AlertCommandV1>(commands, received);
      std::this_thread::sleep_for(20ms);
    }
  }
  ASSERT_FALSE(received.empty());
  for (const auto& command : received) {
    EXPECT_EQ(command.command(), sas::dds::ALERT_COMMAND_ACKNOWLEDGE);
    EXPECT_EQ(command.id(), 3001U);
    EXPECT_EQ(command.source(), "bridge-web");
  }
}

TEST(BridgeWebSecurity, WithoutCredentialsTheDisplayHearsNothingOfTheSecuredDomain) {
  dc::DomainIdLock domain;
  Participant service(domain.domain_id(), "roll_advisor", ship_credentials("roll_advisor"));
  fdds::DataWriter* alerts =
      service.writer<sas::dds::AlertV1PubSubType>(dc::kAlertTopic, dc::TopicClass::kState);
  ASSERT_NE(alerts, nullptr);
  bw::BridgeWebService bridge(bridge_options(domain.domain_id(), std::nullopt));
  Browser browser(bridge.port());
  sas::dds::AlertV1 sample = alarm();
  for (int i = 0; i < 20; ++i) {  // 2 s of alerts, as long as a secure handshake takes here
    alerts->write(&sample);
    std::this_thread::sleep_for(100ms);
  }
  EXPECT_EQ(publications_matched(alerts), 0);
  EXPECT_FALSE(browser.next("alert", 500ms));
  EXPECT_EQ(bridge.updates(), 0U);
}

}  // namespace
}  // namespace sas::security_test
