// Records project topics from DDS into a CDR recording (cdr_recording.h): one reader per topic
// (RawTopicType, so the bytes are the writer's), QoS of the topic class but keep-all history so
// a burst is not thinned. Transient-local state that existed before the recorder joined is
// recorded too. Every completed MCAP chunk goes to the file at once; flush() writes the open
// one (call it periodically to bound what a crash loses).
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sas/recording/mcap_writer.h"

namespace sas::voyage_tools {

struct RecorderOptions {
  /// Topics to record; empty = every project topic (inputs, outputs and the clock).
  std::vector<std::string> topics;
  /// Log time of a message: false = the wall-clock time it was received; true = the latest
  /// simulated time received on rt/sys/clock (wall clock until the first one), so that a
  /// recording of a replayed session replays in simulated time.
  bool log_time_from_clock = false;
  recording::McapWriterOptions mcap;
};

class TopicRecorder {
 public:
  /// Creates `path` and the readers on `participant` (which must outlive this object).
  /// Throws sas::InputError on an unknown topic or a file that cannot be written,
  /// std::runtime_error if Fast DDS refuses.
  TopicRecorder(eprosima::fastdds::dds::DomainParticipant& participant,
                const std::filesystem::path& path, RecorderOptions options = {});
  /// Stops and closes the file (errors swallowed: call close() to see them).
  ~TopicRecorder();
  TopicRecorder(const TopicRecorder&) = delete;
  TopicRecorder& operator=(const TopicRecorder&) = delete;

  /// Writes the open chunk to the file.
  void flush();
  /// Deletes the readers (no more samples) and finishes the file. Idempotent.
  void close();

  /// Messages recorded so far per topic.
  std::map<std::string, std::uint64_t> counts() const;
  std::uint64_t total() const;
  /// Readers of `topic` matched with at least one writer.
  bool matched(const std::string& topic) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sas::voyage_tools
