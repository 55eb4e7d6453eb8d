// The permissions of each role made by deploy/dds/security/make_pki.sh, as Fast DDS's access
// control enforces them on the participant's own endpoints: each sensor gateway may publish its
// own input only (the nav gateway navigation, the wave radar spectra, the loading computer the
// loading), only the service risk, polar, alerts and health, only the bridge display
// alert commands; the recorder may read everything and publish nothing. And credentials that
// are missing or not from the ship's CA are refused with a clear error.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "alertPubSubTypes.h"
#include "alert_commandPubSubTypes.h"
#include "loading_conditionPubSubTypes.h"
#include "nav_statePubSubTypes.h"
#include "polar_lookupPubSubTypes.h"
#include "roll_riskPubSubTypes.h"
#include "sas/core/check.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas/dds_common/topics.h"
#include "secure_dds_fixture.h"
#include "service_healthPubSubTypes.h"
#include "wave_spectrumPubSubTypes.h"

namespace {

namespace dc = sas::dds_common;
namespace st = sas::security_test;

const std::vector<std::string> kInputs = {dc::kNavStateTopic, dc::kWaveSpectrumTopic,
                                          dc::kLoadingTopic};
const std::vector<std::string> kOutputs = {dc::kRollRiskTopic, dc::kPolarTopic, dc::kAlertTopic,
                                           dc::kHealthTopic};
const std::vector<std::string> kCommands = {dc::kAlertCommandTopic};

std::vector<std::string> all_topics() {
  std::vector<std::string> topics = kInputs;
  topics.insert(topics.end(), kOutputs.begin(), kOutputs.end());
  topics.insert(topics.end(), kCommands.begin(), kCommands.end());
  return topics;
}

// Whether `participant` may create a writer (or reader) of `topic`.
bool allowed(st::Participant& participant, const std::string& topic, bool write) {
  const auto try_endpoint = [&](auto type_tag) {
    using Type = decltype(type_tag);
    const char* name = topic.c_str();
    return write ? participant.writer<Type>(name, dc::TopicClass::kState) != nullptr
                 : participant.reader<Type>(name, dc::TopicClass::kState) != nullptr;
  };
  if (topic == dc::kNavStateTopic) return try_endpoint(sas::dds::NavStateV1PubSubType());
  if (topic == dc::kWaveSpectrumTopic) return try_endpoint(sas::dds::WaveSpectrumV1PubSubType());
  if (topic == dc::kLoadingTopic) return try_endpoint(sas::dds::LoadingConditionV1PubSubType());
  if (topic == dc::kRollRiskTopic) return try_endpoint(sas::dds::RollRiskV1PubSubType());
  if (topic == dc::kPolarTopic) return try_endpoint(sas::dds::PolarLookupV1PubSubType());
  if (topic == dc::kAlertTopic) return try_endpoint(sas::dds::AlertV1PubSubType());
  if (topic == dc::kAlertCommandTopic) return try_endpoint(sas::dds::AlertCommandV1PubSubType());
  if (topic == dc::kHealthTopic) return try_endpoint(sas::dds::ServiceHealthV1PubSubType());
  ADD_FAILURE() << "unknown topic " << topic;
  return false;
}

struct Role {
  std::string participant;
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

TEST(DdsRoles, EachRoleMayPublishAndReadOnlyItsTopics) {
  dc::DomainIdLock domain;
  const std::vector<Role> roles = {
      // Each gateway its own input (issue 25: any gateway identity could publish all three).
      {"nav_gateway", {dc::kNavStateTopic}, {}},
      {"wave_radar", {dc::kWaveSpectrumTopic}, {}},
      {"loading_computer", {dc::kLoadingTopic}, {}},
      {"roll_advisor", kOutputs,
       [] {
         std::vector<std::string> topics = kInputs;
         topics.push_back(dc::kAlertCommandTopic);
         return topics;
       }()},
      {"bridge_display", kCommands, kOutputs},
      {"recorder", {}, all_topics()},
  };
  for (const Role& role : roles) {
    st::Participant participant(domain.domain_id(), role.participant,
                                st::ship_credentials(role.participant));
    const std::set<std::string> publish(role.publish.begin(), role.publish.end());
    const std::set<std::string> subscribe(role.subscribe.begin(), role.subscribe.end());
    for (const std::string& topic : all_topics()) {
      EXPECT_EQ(allowed(participant, topic, true), publish.count(topic) == 1)
          << role.participant << " publishing " << topic;
      EXPECT_EQ(allowed(participant, topic, false), subscribe.count(topic) == 1)
          << role.participant << " subscribing to " << topic;
    }
  }
}

TEST(DdsRoles, MissingCredentialFileIsNamed) {
  dc::SecurityOptions options = st::ship_credentials("nav_gateway");
  options.private_key = st::Pkis::get().ship / "nav_gateway" / "no_such_key.pem";
  try {
    dc::validate_security(options);
    FAIL() << "no error";
  } catch (const sas::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("DDS security: private_key: no such file"),
              std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("no_such_key.pem"), std::string::npos);
  }
  options = st::ship_credentials("nav_gateway");
  options.governance.clear();
  EXPECT_THROW(
      {
        try {
          dc::make_participant(0, st::kSecureTransport, "x", options);
        } catch (const sas::InputError& error) {
          EXPECT_STREQ(error.what(), "DDS security: governance is missing");
          throw;
        }
      },
      sas::InputError);
}

TEST(DdsRoles, CertificateOfAnotherCaIsRefusedAtCreation) {
  dc::DomainIdLock domain;
  // The ship's CA and documents, but the rogue PKI's certificate and key of the same name.
  dc::SecurityOptions options = st::ship_credentials("nav_gateway");
  options.identity_certificate = st::Pkis::get().rogue / "nav_gateway" / "cert.pem";
  options.private_key = st::Pkis::get().rogue / "nav_gateway" / "key.pem";
  try {
    st::Participant participant(domain.domain_id(), "forged_gateway", options);
    FAIL() << "a participant with a foreign certificate was created";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("DDS Security refused"), std::string::npos)
        << error.what();
  }
  // The ship's own certificate with the ship's key is accepted (the control case).
  EXPECT_NO_THROW(
      st::Participant(domain.domain_id(), "nav_gateway", st::ship_credentials("nav_gateway")));
}

}  // namespace
