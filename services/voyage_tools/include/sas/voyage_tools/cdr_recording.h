// Recordings of DDS samples as MCAP (https://mcap.dev/spec), written and read through
// sas::recording. Format choice: every message is the sample's CDR bytes exactly as Fast DDS
// serialized them (message encoding "cdr"), and every channel's schema is the IDL source of its
// type (schema encoding "omgidl", name = the DDS type name, e.g. "sas::dds::NavStateV1"). That
// is lossless by construction (no conversion on record or replay), self-describing (the file
// carries the IDL), and it is what Foxglove decodes. Channel metadata: "dds_type", "qos_class"
// (sensor_stream, state, command) and "role" (input, output, clock).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sas/recording/mcap_writer.h"
#include "sas/voyage_tools/project_topics.h"
#include "sas/voyage_tools/timed_sample.h"

namespace sas::voyage_tools {

inline constexpr const char* kCdrSchemaEncoding = "omgidl";
inline constexpr const char* kCdrMessageEncoding = "cdr";
/// The MCAP profile of our recordings: "" (none is registered for plain DDS).
inline constexpr const char* kRecordingLibrary = "shipatsea";

/// Writes TimedSamples of project topics; a topic's schema and channel are added on its first
/// sample. Not thread-safe (the recorder serializes calls).
class CdrRecordingWriter {
 public:
  /// Creates `path` (see sas::recording::McapWriter). Throws sas::InputError.
  explicit CdrRecordingWriter(const std::filesystem::path& path,
                              recording::McapWriterOptions options = {});
  /// Adds the schema and channel of `topic` now (a recording then lists it even when empty).
  void add_topic(const std::string& topic);
  /// Appends one sample. Throws sas::InputError on a topic that is not a project topic.
  void write(const TimedSample& sample);
  void flush() { writer_.flush(); }
  void close() { writer_.close(); }
  const recording::McapStatistics& statistics() const { return writer_.statistics(); }

 private:
  std::uint16_t channel(const std::string& topic);
  recording::McapWriter writer_;
  std::map<std::string, std::uint16_t> channels_;
  std::map<std::string, std::uint32_t> sequences_;
};

/// Writes `samples` to `path` in one go.
void write_cdr_recording(const std::filesystem::path& path, const std::vector<TimedSample>& samples,
                         recording::McapWriterOptions options = {});

/// The samples of `path` in log-time order (equal times in file order), only those of `topics`
/// when not empty. Checks that each channel read is a project topic with message encoding
/// "cdr", schema encoding "omgidl" and the project's type name. Throws sas::InputError naming
/// the file and the channel otherwise, or if the file does not validate.
std::vector<TimedSample> read_cdr_recording(const std::filesystem::path& path,
                                            const std::vector<std::string>& topics = {});

}  // namespace sas::voyage_tools
