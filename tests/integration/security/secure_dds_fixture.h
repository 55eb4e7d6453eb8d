// Support of the DDS Security tests: the project's PKI made by deploy/dds/security/make_pki.sh
// into a temporary folder (once per test process), a rogue PKI made the same way by someone
// who does not hold the ship's CA keys, and a DDS participant with the writers and readers a
// test asks for (nullptr when access control refuses one). Participants use
// sas::dds_common::make_participant only (kSecureTransport: loopback or shared memory).
#pragma once

#include <gtest/gtest.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include "sas/dds_common/participant_factory.h"
#include "sas/dds_common/security.h"
#include "sas/dds_common/topic_qos.h"

namespace sas::security_test {

namespace fs = std::filesystem;
namespace fdds = eprosima::fastdds::dds;
namespace dc = sas::dds_common;

/// The transport of every participant in these tests (security works on both; see the README).
inline constexpr dc::Transport kSecureTransport = dc::Transport::kSharedMemory;

inline void run_or_fail(const std::string& command) {
  const int status = std::system((command + " > /dev/null 2>&1").c_str());
  ASSERT_EQ(status, 0) << command;
}

/// The folders of the test PKIs (made on first use, kept in the build tree).
struct Pkis {
  fs::path root;
  fs::path ship;   // made by make_pki.sh: the ship's CAs, gateways nav_gateway, wave_radar and
                   // loading_computer
  fs::path rogue;  // made by make_pki.sh with other CAs: same participant names, other keys
  /// Permissions granting bridge_display every topic, signed by the rogue permissions CA.
  fs::path forged_permissions;

  static const Pkis& get() {
    static const Pkis pkis = make();
    return pkis;
  }

 private:
  static Pkis make() {
    // Made once per build tree and shared by the test processes (ctest runs each test in its
    // own): a file lock keeps two from making it at once, a marker says it is complete.
    Pkis pkis;
    pkis.root = fs::path(SAS_BINARY_DIR) / "test_cache" / "dds_security_pki";
    pkis.ship = pkis.root / "ship";
    pkis.rogue = pkis.root / "rogue";
    pkis.forged_permissions = pkis.rogue / "forged_permissions.p7s";
    fs::create_directories(pkis.root.parent_path());
    const int lock = ::open((pkis.root.string() + ".lock").c_str(), O_CREAT | O_RDWR, 0644);
    EXPECT_GE(lock, 0);
    ::flock(lock, LOCK_EX);
    // A PKI older than the script (its grants changed) is made again.
    const fs::path script = fs::path(SAS_SOURCE_DIR) / "deploy/dds/security/make_pki.sh";
    std::error_code ec;
    const fs::path marker = pkis.root / "complete";
    if (!fs::exists(marker) || fs::last_write_time(marker, ec) < fs::last_write_time(script, ec)) {
      fs::remove_all(pkis.root);
      make_pkis(pkis);
      std::ofstream(pkis.root / "complete") << "made by secure_dds_fixture.h\n";
    }
    ::flock(lock, LOCK_UN);
    ::close(lock);
    return pkis;
  }

  static void make_pkis(const Pkis& pkis) {
    const std::string script = std::string(SAS_SOURCE_DIR) + "/deploy/dds/security/make_pki.sh";
    run_or_fail("sh " + script + " --out " + pkis.ship.string() +
                " --gateway nav_gateway --gateway wave_radar --gateway loading_computer");
    run_or_fail("sh " + script + " --out " + pkis.rogue.string() + " --gateway nav_gateway");
    // The rogue grants the real bridge display's subject and its own gateway everything,
    // sealed by its own permissions CA.
    const fs::path xml = pkis.rogue / "forged_permissions.xml";
    {
      std::ifstream in(pkis.rogue / "permissions.xml");
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      const std::string marker = "<permissions>";
      std::string grants;
      for (const char* subject : {"bridge_display", "nav_gateway"}) {
        grants += std::string("\n    <grant name=\"everything_") + subject +
                  "\">\n"
                  "      <subject_name>CN=" +
                  subject +
                  ",O=ShipAtSea,C=NO</subject_name>\n"
                  "      <validity><not_before>2000-01-01T00:00:00</not_before>"
                  "<not_after>2099-01-01T00:00:00</not_after></validity>\n"
                  "      <allow_rule><domains><id_range><min>0</min><max>230</max></id_range>"
                  "</domains>\n"
                  "        <publish><topics><topic>*</topic></topics></publish>\n"
                  "        <subscribe><topics><topic>*</topic></topics></subscribe>\n"
                  "      </allow_rule>\n      <default>ALLOW</default>\n    </grant>";
      }
      text.insert(text.find(marker) + marker.size(), grants);
      std::ofstream(xml) << text;
    }
    run_or_fail("openssl smime -sign -text -in " + xml.string() + " -out " +
                pkis.forged_permissions.string() + " -signer " +
                (pkis.rogue / "permissions_ca.pem").string() + " -inkey " +
                (pkis.rogue / "permissions_ca.key").string());
  }
};

/// The ship's credentials of `participant`.
inline dc::SecurityOptions ship_credentials(const std::string& participant) {
  return dc::security_from_pki_dir(Pkis::get().ship, participant);
}

/// A participant with endpoints made on request; a refused endpoint is nullptr.
class Participant {
 public:
  Participant(std::uint32_t domain_id, const std::string& name,
              const std::optional<dc::SecurityOptions>& security)
      : participant_(dc::make_participant(domain_id, kSecureTransport, name, security)) {
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  }

  template <typename PubSubType>
  fdds::DataWriter* writer(const char* topic_name, dc::TopicClass topic_class,
                           double deadline_s = 0.0) {
    fdds::Topic* created = topic<PubSubType>(topic_name);
    if (created == nullptr) return nullptr;
    return publisher_->create_datawriter(created, dc::writer_qos(topic_class, deadline_s));
  }
  template <typename PubSubType>
  fdds::DataReader* reader(const char* topic_name, dc::TopicClass topic_class) {
    fdds::Topic* created = topic<PubSubType>(topic_name);
    if (created == nullptr) return nullptr;
    return subscriber_->create_datareader(created, dc::reader_qos(topic_class));
  }

 private:
  template <typename PubSubType>
  fdds::Topic* topic(const char* name) {
    auto found = topics_.find(name);
    if (found != topics_.end()) return found->second;
    fdds::TypeSupport type(new PubSubType());
    type.register_type(participant_.get());
    fdds::Topic* created =
        participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (created != nullptr) topics_[name] = created;
    return created;
  }

  dc::ParticipantPtr participant_;
  std::map<std::string, fdds::Topic*> topics_;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
};

inline int publications_matched(fdds::DataWriter* writer) {
  fdds::PublicationMatchedStatus status;
  writer->get_publication_matched_status(status);
  return status.current_count;
}

inline int subscriptions_matched(fdds::DataReader* reader) {
  fdds::SubscriptionMatchedStatus status;
  reader->get_subscription_matched_status(status);
  return status.current_count;
}

/// Takes every valid sample from `reader` into `into`.
template <typename Sample, typename Container>
void take_all(fdds::DataReader* reader, Container& into) {
  Sample sample;
  fdds::SampleInfo info;
  while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) into.push_back(sample);
  }
}

}  // namespace sas::security_test
