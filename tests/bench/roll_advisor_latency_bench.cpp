// Latency of the onboard service from a published wave spectrum to the received roll risk, over
// DDS shared memory in one process (own domain id): a peer streams navigation at 10 Hz and
// publishes a spectrum; the service (RollAdvisor + DdsNode + the libs/risk evaluator on the
// C11 LC1, a small ensemble: 2 members, 120 s horizon, 21 components, no alternatives)
// evaluates and publishes; the peer waits for the risk that names that spectrum's stamp. Each
// iteration is one spectrum; p50 and p99 over the iterations are printed as counters.
#ifdef SAS_HAVE_RISK
#include <benchmark/benchmark.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "nav_statePubSubTypes.h"
#include "roll_riskPubSubTypes.h"
#include "sas/core/units.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas/dds_common/participant_factory.h"
#include "sas/dds_common/topic_qos.h"
#include "sas/dds_common/topics.h"
#include "sas/hull/loading.h"
#include "sas/io/vessel_loader.h"
#include "sas/risk/assessed_ship.h"
#include "sas/roll_advisor/dds_node.h"
#include "sas/roll_advisor/risk_engine_evaluator.h"
#include "sas/roll_advisor/roll_advisor.h"
#include "wave_spectrumPubSubTypes.h"

namespace {

using namespace sas;
namespace fdds = eprosima::fastdds::dds;
namespace dc = sas::dds_common;
namespace ra = sas::roll_advisor;
using namespace std::chrono_literals;

// The C11 LC1 with a small database (head and following seas, 0 and 8 kn, upright).
struct C11Ship {
  hull::Vessel vessel = io::load_vessel(std::string(SAS_SOURCE_DIR) + "/config/vessels/c11");
  hull::ResolvedLoading loading = hull::resolve_loading(vessel, vessel.loading("LC1"));
  strip::HydroDatabase db = [this] {
    strip::HydroGrid grid;
    for (double w = 0.2; w <= 1.21; w += 0.1) grid.omega.push_back(w);
    grid.speeds = {0.0, kn_to_m_s(8.0)};
    grid.headings = {0.0, kPi};
    grid.heels = {0.0};
    grid.frank.panels_per_arc = 12;
    return strip::build_hydro_database(vessel, loading, vessel.loading("LC1"), grid, 2);
  }();
  risk::AssessedShip ship{vessel, loading, vessel.loading("LC1"), db};
};

sas::dds::NavStateV1 nav(ra::TimeNs stamp) {
  sas::dds::NavStateV1 sample;
  sample.stamp_utc_ns(static_cast<unsigned long long>(stamp));
  sample.receive_utc_ns(0);
  sample.source("bench");
  sample.heading_deg(0.0);
  sample.heading_valid(true);
  sample.speed_through_water_kn(5.6);
  sample.speed_through_water_valid(true);
  sample.speed_over_ground_kn(5.6);
  sample.course_over_ground_deg(0.0);
  sample.over_ground_valid(true);
  sample.roll_deg(std::numeric_limits<double>::quiet_NaN());
  sample.pitch_deg(std::numeric_limits<double>::quiet_NaN());
  return sample;
}

sas::dds::WaveSpectrumV1 spectrum(ra::TimeNs stamp) {
  sas::dds::WaveSpectrumV1 sample;
  sample.stamp_utc_ns(static_cast<unsigned long long>(stamp));
  sample.source_name("bench-radar");
  sample.source(sas::dds::WAVE_SOURCE_RADAR);
  sample.spectrum_type(sas::dds::SPECTRUM_TYPE_JONSWAP);
  sample.window_start_utc_ns(static_cast<unsigned long long>(stamp - 180'000'000'000LL));
  sample.window_end_utc_ns(static_cast<unsigned long long>(stamp));
  sas::dds::WavePartitionV1 sea;
  sea.kind(sas::dds::WAVE_PARTITION_SWELL);
  sea.hs_m(8.0);
  sea.tp_s(13.0);
  sea.mean_direction_from_deg(0.0);
  sea.spreading_exponent(std::numeric_limits<double>::quiet_NaN());
  sea.jonswap_gamma(7.0);
  sample.partitions().push_back(sea);
  sample.binned_valid(false);
  return sample;
}

// The sensor and display side: nav and spectrum writers, a risk reader.
struct Peer {
  explicit Peer(std::uint32_t domain)
      : participant(dc::make_participant(domain, dc::Transport::kSharedMemory, "bench_peer")) {
    publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    nav_writer =
        publisher->create_datawriter(topic<sas::dds::NavStateV1PubSubType>(dc::kNavStateTopic),
                                     dc::writer_qos(dc::TopicClass::kSensorStream, 0.5));
    spectrum_writer = publisher->create_datawriter(
        topic<sas::dds::WaveSpectrumV1PubSubType>(dc::kWaveSpectrumTopic),
        dc::writer_qos(dc::TopicClass::kState));
    risk_reader =
        subscriber->create_datareader(topic<sas::dds::RollRiskV1PubSubType>(dc::kRollRiskTopic),
                                      dc::reader_qos(dc::TopicClass::kState));
  }
  template <typename PubSubType>
  fdds::Topic* topic(const char* name) {
    fdds::TypeSupport type(new PubSubType());
    type.register_type(participant.get());
    return participant->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  }
  bool matched() const {
    fdds::PublicationMatchedStatus a, b;
    fdds::SubscriptionMatchedStatus c;
    nav_writer->get_publication_matched_status(a);
    spectrum_writer->get_publication_matched_status(b);
    risk_reader->get_subscription_matched_status(c);
    return a.current_count > 0 && b.current_count > 0 && c.current_count > 0;
  }
  // Waits for the risk computed from the spectrum stamped `stamp`.
  bool wait_for_risk(ra::TimeNs stamp, std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (risk_reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 2'000'000))) {
        sas::dds::RollRiskV1 risk;
        fdds::SampleInfo info;
        while (risk_reader->take_next_sample(&risk, &info) == ReturnCode_t::RETCODE_OK) {
          if (info.valid_data &&
              risk.spectrum_stamp_utc_ns() == static_cast<unsigned long long>(stamp))
            return true;
        }
      }
    }
    return false;
  }
  dc::ParticipantPtr participant;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::DataWriter* nav_writer = nullptr;
  fdds::DataWriter* spectrum_writer = nullptr;
  fdds::DataReader* risk_reader = nullptr;
};

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const double position = p * static_cast<double>(values.size() - 1);  // Hyndman-Fan type 7
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
}

void BM_ServiceLatencySpectrumToRisk(benchmark::State& state) {
  static const C11Ship c11;
  dc::DomainIdLock domain;
  ra::SystemClock clock;
  ra::RiskEngineSettings engine;
  engine.ensemble.time_step = 1.0;
  engine.ensemble.wave_components = 21;
  engine.ensemble.ramp_duration = 30.0;
  ra::RiskEngineEvaluator evaluator(c11.ship, "LC1", engine);
  ra::RollAdvisorSettings settings;
  settings.risk.roll_thresholds_rad = {deg_to_rad(15.0), deg_to_rad(25.0)};
  settings.risk.horizon_s = 120.0;
  settings.risk.ensemble_size = 2;
  settings.risk.worker_threads = 2;
  settings.health_period_s = 1.0;
  ra::LoadingCondition lc1;  // as the service takes it from vessel.pbtxt
  lc1.name = "LC1";
  lc1.source = "bench";
  lc1.displacement_kg = std::numeric_limits<double>::quiet_NaN();
  lc1.gm_m = 1.973;
  lc1.kg_m = std::numeric_limits<double>::quiet_NaN();
  lc1.draught_fore_m = 12.34;
  lc1.draught_aft_m = 12.34;
  lc1.measured_roll_period_s = std::numeric_limits<double>::quiet_NaN();
  settings.initial_loading = lc1;
  ra::DdsNodeOptions options;
  options.participant_name = "roll_advisor_bench";
  options.domain_id = domain.domain_id();
  options.transport = dc::Transport::kSharedMemory;
  ra::DdsNode node(options);
  ra::RollAdvisor advisor(settings, clock, evaluator, node, node);
  node.attach(advisor);
  advisor.start();
  Peer peer(domain.domain_id());
  const auto until = std::chrono::steady_clock::now() + 20s;
  while (!peer.matched() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(5ms);

  // The 10 Hz navigation stream.
  std::atomic<bool> streaming{true};
  std::jthread stream([&] {
    while (streaming) {
      sas::dds::NavStateV1 sample = nav(clock.now());
      peer.nav_writer->write(&sample);
      std::this_thread::sleep_for(100ms);
    }
  });
  std::vector<double> latencies_ms;
  for (auto _ : state) {
    const ra::TimeNs stamp = clock.now();
    sas::dds::WaveSpectrumV1 sample = spectrum(stamp);
    const auto sent = std::chrono::steady_clock::now();
    peer.spectrum_writer->write(&sample);
    if (!peer.wait_for_risk(stamp, 60s)) {
      state.SkipWithError("no risk within 60 s");
      break;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    state.SetIterationTime(seconds);
    latencies_ms.push_back(1e3 * seconds);
  }
  streaming = false;
  stream.join();
  node.detach();
  advisor.stop();
  if (!latencies_ms.empty()) {
    state.counters["p50_ms"] = percentile(latencies_ms, 0.5);
    state.counters["p99_ms"] = percentile(latencies_ms, 0.99);
    state.counters["samples"] = static_cast<double>(latencies_ms.size());
  }
}
BENCHMARK(BM_ServiceLatencySpectrumToRisk)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(12);

}  // namespace
#endif  // SAS_HAVE_RISK
