// The load benchmark's roll advisor stand-in: publishes RollRiskV1 on rt/prr/risk at a fixed
// rate (each a new evaluation: id 1, 2, ...; stamps 1/rate apart) and a health report a second,
// as the service does, for a given time; then prints {"published": N, ...} on stdout.
// Usage: bridge_web_load_publisher --domain D --rate-hz 10 --duration-s 60
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "roll_riskPubSubTypes.h"
#include "sas/core/units.h"
#include "sas/dds_common/participant_factory.h"
#include "sas/dds_common/topic_qos.h"
#include "sas/dds_common/topics.h"
#include "sas/roll_advisor/clock.h"
#include "sas/roll_advisor/conversions.h"
#include "service_healthPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
namespace dc = sas::dds_common;
namespace ra = sas::roll_advisor;

namespace {

double option(int argc, char** argv, const std::string& name, double fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (argv[i] == name) return std::atof(argv[i + 1]);
  }
  return fallback;
}

template <typename PubSubType>
fdds::DataWriter* writer(fdds::DomainParticipant& participant, fdds::Publisher& publisher,
                         const char* topic_name) {
  fdds::TypeSupport type(new PubSubType());
  type.register_type(&participant);
  fdds::Topic* topic =
      participant.create_topic(topic_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  return publisher.create_datawriter(topic, dc::writer_qos(dc::TopicClass::kState));
}

}  // namespace

int main(int argc, char** argv) {
  const auto domain = static_cast<std::uint32_t>(option(argc, argv, "--domain", 0));
  const double rate_hz = option(argc, argv, "--rate-hz", 10.0);
  const double duration_s = option(argc, argv, "--duration-s", 60.0);
  if (!(rate_hz > 0.0 && rate_hz <= 1000.0) || !(duration_s > 0.0)) {
    std::fprintf(stderr, "load_publisher: --rate-hz must be in (0, 1000] and --duration-s > 0\n");
    return 2;
  }
  dc::ParticipantPtr participant =
      dc::make_participant(domain, dc::Transport::kSharedMemory, "bridge_web_load_publisher");
  fdds::Publisher* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::DataWriter* risk_writer =
      writer<sas::dds::RollRiskV1PubSubType>(*participant, *publisher, dc::kRollRiskTopic);
  fdds::DataWriter* health_writer =
      writer<sas::dds::ServiceHealthV1PubSubType>(*participant, *publisher, dc::kHealthTopic);
  // Wait for the bridge to match (up to 10 s), so no sample is published into the void.
  for (int i = 0; i < 200; ++i) {
    fdds::PublicationMatchedStatus status;
    risk_writer->get_publication_matched_status(status);
    if (status.current_count > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const ra::SystemClock clock;
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  const auto start = std::chrono::steady_clock::now();
  const long total = std::lround(rate_hz * duration_s);
  long published = 0, refused = 0;
  for (long i = 0; i < total; ++i) {
    std::this_thread::sleep_until(start +
                                  std::chrono::duration_cast<std::chrono::nanoseconds>(period * i));
    ra::RollRisk risk;
    const double step = static_cast<double>(i);
    risk.stamp_ns = clock.now();
    risk.evaluation_id = static_cast<std::uint64_t>(i + 1);
    risk.condition.heading_rad = sas::deg_to_rad(std::fmod(step, 360.0));
    risk.condition.speed_m_s = sas::kn_to_m_s(8.0);
    risk.condition.loading_name = "LC1";
    risk.condition.gm_m = 1.973;
    risk.condition.hs_m = 7.0;
    risk.condition.tp_s = 13.0;
    risk.horizon_s = 600.0;
    risk.expected_max_roll_rad = sas::deg_to_rad(10.0 + 5.0 * std::sin(step * 0.1));
    risk.p95_max_roll_rad = risk.expected_max_roll_rad * 1.4;
    risk.exceedance = {{sas::deg_to_rad(15.0), 0.2}, {sas::deg_to_rad(25.0), 0.05}};
    risk.time_to_onset_s = std::nan("");
    risk.ensemble_size = 16;
    sas::dds::RollRiskV1 sample = ra::to_dds(risk);
    if (risk_writer->write(&sample)) {
      ++published;
    } else {
      ++refused;
    }
    if (i % static_cast<long>(std::max(1.0, std::round(rate_hz))) == 0) {
      ra::HealthReport health;
      health.service = "roll_advisor";
      health.stamp_ns = risk.stamp_ns;
      health.state = ra::ServiceState::kOk;
      sas::dds::ServiceHealthV1 report = ra::to_dds(health);
      health_writer->write(&report);
    }
  }
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Let the last samples leave before the participant goes.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::printf("{\"published\": %ld, \"refused\": %ld, \"rate_hz\": %g, \"elapsed_s\": %.3f}\n",
              published, refused, rate_hz, elapsed_s);
  return refused == 0 ? 0 : 1;
}
