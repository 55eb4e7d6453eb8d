#include "sas/voyage_tools/topic_recorder.h"

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>

#include "sas/core/check.h"
#include "sas/dds_common/topic_qos.h"
#include "sas/voyage_tools/cdr_codec.h"
#include "sas/voyage_tools/cdr_recording.h"
#include "sas/voyage_tools/project_topics.h"
#include "sas/voyage_tools/raw_topic_type.h"

namespace sas::voyage_tools {

namespace fdds = eprosima::fastdds::dds;

namespace {

std::uint64_t wall_now_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

std::uint64_t to_ns(const eprosima::fastrtps::rtps::Time_t& time) {
  return static_cast<std::uint64_t>(time.to_ns());
}

}  // namespace

struct TopicRecorder::Impl : public fdds::DataReaderListener {
  fdds::DomainParticipant* participant = nullptr;
  RecorderOptions options;
  fdds::Subscriber* subscriber = nullptr;
  std::map<fdds::DataReader*, std::string> topics;  // reader -> topic name
  mutable std::mutex mutex;                         // the writer and the counts
  std::unique_ptr<CdrRecordingWriter> writer;
  std::map<std::string, std::uint64_t> counts;
  std::atomic<std::uint64_t> clock_ns{0};
  bool closed = false;

  void on_data_available(fdds::DataReader* reader) override {
    const auto topic = topics.find(reader);
    if (topic == topics.end()) return;
    RawSample sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::uint64_t received = wall_now_ns();
      if (topic->second == kSimClockTopic) {
        try {
          const auto clock = decode_cdr<sas::dds::SimClockV1PubSubType, sas::dds::SimClockV1>(
              sample.cdr, kSimClockTopic);
          clock_ns.store(clock.now_utc_ns());
        } catch (const InputError&) {
          // Recorded as it came; only the log time cannot follow it.
        }
      }
      const std::uint64_t simulated = clock_ns.load();
      const std::uint64_t log_time =
          options.log_time_from_clock && simulated != 0 ? simulated : received;
      const std::uint64_t source = to_ns(info.source_timestamp);
      std::lock_guard lock(mutex);
      if (closed) return;
      writer->write({topic->second, log_time, source > 0 ? source : log_time, sample.cdr});
      ++counts[topic->second];
    }
  }
};

TopicRecorder::TopicRecorder(fdds::DomainParticipant& participant,
                             const std::filesystem::path& path, RecorderOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->participant = &participant;
  impl_->options = std::move(options);
  std::vector<const ProjectTopic*> wanted;
  if (impl_->options.topics.empty()) {
    for (const ProjectTopic& topic : project_topics()) wanted.push_back(&topic);
  } else {
    for (const std::string& name : impl_->options.topics)
      wanted.push_back(&project_topic(name, "TopicRecorder"));
  }
  impl_->writer = std::make_unique<CdrRecordingWriter>(path, impl_->options.mcap);
  for (const ProjectTopic* info : wanted) impl_->writer->add_topic(info->name);
  impl_->subscriber = participant.create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (impl_->subscriber == nullptr) throw std::runtime_error("TopicRecorder: no subscriber");
  for (const ProjectTopic* info : wanted) {
    fdds::Topic* topic = &raw_topic(participant, info->name);
    fdds::DataReaderQos qos = dds_common::reader_qos(*impl_->subscriber, info->topic_class);
    // Keep everything until the listener took it: a recorder must not thin a burst.
    qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    // (Fast DDS wants max_samples >= max_instances * max_samples_per_instance.)
    qos.resource_limits().max_instances = info->keyed ? 64 : 1;
    qos.resource_limits().max_samples_per_instance = 20000;
    qos.resource_limits().max_samples = qos.resource_limits().max_instances * 20000;
    qos.deadline().period = eprosima::fastrtps::c_TimeInfinite;
    // Readers start without a listener: the reader -> topic map is complete before any runs.
    fdds::DataReader* reader = impl_->subscriber->create_datareader(topic, qos, nullptr);
    if (reader == nullptr) throw std::runtime_error("TopicRecorder: no reader for " + info->name);
    impl_->topics.emplace(reader, info->name);
    impl_->counts[info->name] = 0;
  }
  for (auto& [reader, name] : impl_->topics) {
    reader->set_listener(impl_.get(), fdds::StatusMask::data_available());
    impl_->on_data_available(reader);  // what arrived before the listener was set
  }
}

TopicRecorder::~TopicRecorder() {
  try {
    close();
  } catch (const std::exception&) {
    // A destructor does not throw; close() reports errors to a caller that asks.
  }
}

void TopicRecorder::flush() {
  std::lock_guard lock(impl_->mutex);
  if (!impl_->closed) impl_->writer->flush();
}

void TopicRecorder::close() {
  if (impl_->subscriber != nullptr) {
    // Readers first: after this no listener runs.
    for (auto& [reader, name] : impl_->topics) {
      reader->set_listener(nullptr);
      impl_->subscriber->delete_datareader(reader);
    }
    impl_->participant->delete_subscriber(impl_->subscriber);
    impl_->subscriber = nullptr;
  }
  std::lock_guard lock(impl_->mutex);
  if (impl_->closed) return;
  impl_->closed = true;
  impl_->writer->close();
}

std::map<std::string, std::uint64_t> TopicRecorder::counts() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->counts;
}

std::uint64_t TopicRecorder::total() const {
  std::uint64_t sum = 0;
  for (const auto& [name, count] : counts()) sum += count;
  return sum;
}

bool TopicRecorder::matched(const std::string& topic) const {
  for (const auto& [reader, name] : impl_->topics) {
    if (name != topic) continue;
    fdds::SubscriptionMatchedStatus status;
    reader->get_subscription_matched_status(status);
    return status.current_count > 0;
  }
  return false;
}

}  // namespace sas::voyage_tools
