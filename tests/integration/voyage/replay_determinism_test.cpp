// Replaying the same voyage twice "as fast as the service keeps up" gives the service the same
// inputs at the same simulated times, so its risk and alert sequences are identical, whatever
// its evaluations cost in wall time: no evaluation is cancelled by input that arrived early.
// The service is the real RollAdvisor and DdsNode on the simulated clock (DdsClock) with the
// fake evaluator (30 ms per evaluation) and alert logic (alert 3100 while p95 > 15 deg).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "../../unit/voyage_tools/voyage_test_support.h"
#include "alertPubSubTypes.h"
#include "in_process_service.h"
#include "roll_riskPubSubTypes.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas/dds_common/participant_factory.h"
#include "sas/voyage_tools/cdr_codec.h"
#include "sas/voyage_tools/cdr_recording.h"
#include "sas/voyage_tools/input_publisher.h"
#include "sas/voyage_tools/replayer.h"
#include "sas/voyage_tools/service_watch.h"
#include "sas/voyage_tools/topic_recorder.h"
#include "sas/voyage_tools/voyage_generator.h"

namespace {

namespace vt = sas::voyage_tools;
namespace dc = sas::dds_common;
using namespace std::chrono_literals;

struct RunResult {
  vt::ReplayReport report;
  std::vector<sas::dds::RollRiskV1> risks;
  std::vector<std::string> alerts;  // CDR bytes: every field, stamps from the simulated clock
  int evaluations = 0;
};

bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds timeout = 10s) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (condition()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return condition();
}

RunResult replay_into_service(const vt::ReplaySource& source, const std::string& name) {
  dc::DomainIdLock domain;
  const auto out = vt::test::temp_path(name + ".mcap");
  RunResult result;
  {
    dc::ParticipantPtr peer =
        dc::make_participant(domain.domain_id(), dc::Transport::kSharedMemory, "replayer");
    vt::InputPublisher publisher(*peer);
    vt::ServiceWatch watch(*peer);
    vt::RecorderOptions recorded;
    recorded.topics = {"rt/prr/risk", "rt/bam/alerts"};
    vt::TopicRecorder recorder(*peer, out, recorded);
    vt::test::InProcessService service(domain.domain_id(), 30);
    publisher.publish_clock(source.start_ns(), 0.0);
    EXPECT_TRUE(service.start());
    EXPECT_TRUE(publisher.wait_for_readers(10s));
    EXPECT_TRUE(eventually([&] {
      return watch.matched() && recorder.matched("rt/prr/risk") &&
             recorder.matched("rt/bam/alerts");
    }));
    vt::ReplayOptions options;
    options.pacing = vt::ReplayPacing::kAsFastAsService;
    vt::Replayer replayer(source, publisher, options, &watch);
    result.report = replayer.run();
    // Everything was published before the last step was confirmed; let it reach the recorder.
    const std::uint64_t completed = result.report.service->evaluations_completed;
    EXPECT_TRUE(eventually([&] { return recorder.counts()["rt/prr/risk"] >= completed; }));
    std::this_thread::sleep_for(100ms);
    result.evaluations = service.evaluations();
    service.stop();
    recorder.close();
  }
  for (const vt::TimedSample& sample : vt::read_cdr_recording(out)) {
    if (sample.topic == "rt/prr/risk")
      result.risks.push_back(
          vt::decode_cdr<sas::dds::RollRiskV1PubSubType, sas::dds::RollRiskV1>(sample.cdr, "risk"));
    if (sample.topic == "rt/bam/alerts") result.alerts.push_back(sample.cdr);
  }
  std::filesystem::remove(out);
  return result;
}

TEST(ReplayDeterminism, SameRecordingTwiceGivesTheSameRisksAndAlerts) {
  const vt::ReplaySource source(
      vt::render_voyage(vt::parse_voyage_script(vt::test::kSmallVoyage, "small")));
  const RunResult first = replay_into_service(source, "determinism_1");
  const RunResult second = replay_into_service(source, "determinism_2");

  for (const RunResult* run : {&first, &second}) {
    ASSERT_TRUE(run->report.service.has_value());
    const vt::ServiceProgress& service = *run->report.service;
    EXPECT_EQ(run->report.published.at("rt/nav/state"), 601U);
    EXPECT_EQ(run->report.lost_nav_samples, 0U);
    EXPECT_EQ(service.evaluations_cancelled, 0U) << "input overtook an evaluation";
    EXPECT_EQ(service.evaluations_failed, 0U);
    EXPECT_EQ(service.evaluations_completed, run->risks.size());
    // 11 spectra + the first complete inputs + the turn's heading / speed steps.
    EXPECT_GE(run->risks.size(), 12U);
    // The alert rose with the storm, was acknowledged at 400 s and cleared in the fade.
    EXPECT_EQ(run->alerts.size(), 3U);
  }
  ASSERT_EQ(first.risks.size(), second.risks.size());
  for (std::size_t i = 0; i < first.risks.size(); ++i) {
    sas::dds::RollRiskV1 a = first.risks[i];
    sas::dds::RollRiskV1 b = second.risks[i];
    // Only the wall time of the evaluation may differ between runs; bytes compare NaN too.
    a.computation_time_s(0.0);
    b.computation_time_s(0.0);
    EXPECT_EQ(vt::encode_cdr<sas::dds::RollRiskV1PubSubType>(a),
              vt::encode_cdr<sas::dds::RollRiskV1PubSubType>(b))
        << "risk " << i << ": evaluation " << a.evaluation_id() << " at " << a.stamp_utc_ns()
        << " vs " << b.evaluation_id() << " at " << b.stamp_utc_ns();
  }
  EXPECT_EQ(first.alerts, second.alerts);
  // Stamps come from the simulated clock: within the voyage.
  for (const auto& risk : first.risks) {
    EXPECT_GE(risk.stamp_utc_ns(), source.start_ns());
    EXPECT_LE(risk.stamp_utc_ns(), source.end_ns());
  }
}

}  // namespace
