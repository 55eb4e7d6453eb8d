#include "sas/voyage_tools/cdr_recording.h"

#include <algorithm>

#include "sas/core/check.h"
#include "sas/recording/mcap_reader.h"

namespace sas::voyage_tools {

namespace {

const char* class_name(dds_common::TopicClass topic_class) {
  switch (topic_class) {
    case dds_common::TopicClass::kSensorStream:
      return "sensor_stream";
    case dds_common::TopicClass::kState:
      return "state";
    case dds_common::TopicClass::kCommand:
      return "command";
  }
  return "?";
}

const char* role_name(TopicRole role) {
  switch (role) {
    case TopicRole::kInput:
      return "input";
    case TopicRole::kOutput:
      return "output";
    case TopicRole::kClock:
      return "clock";
  }
  return "?";
}

}  // namespace

CdrRecordingWriter::CdrRecordingWriter(const std::filesystem::path& path,
                                       recording::McapWriterOptions options)
    : writer_(path, std::move(options)) {}

void CdrRecordingWriter::add_topic(const std::string& topic) { channel(topic); }

std::uint16_t CdrRecordingWriter::channel(const std::string& topic) {
  if (const auto found = channels_.find(topic); found != channels_.end()) return found->second;
  const ProjectTopic& info = project_topic(topic, "CdrRecordingWriter");
  const std::uint16_t schema =
      writer_.add_schema(info.type_name, kCdrSchemaEncoding, std::string(info.idl));
  const std::uint16_t id = writer_.add_channel(schema, info.name, kCdrMessageEncoding,
                                               {{"dds_type", info.type_name},
                                                {"qos_class", class_name(info.topic_class)},
                                                {"role", role_name(info.role)}});
  channels_.emplace(topic, id);
  return id;
}

void CdrRecordingWriter::write(const TimedSample& sample) {
  const std::uint16_t id = channel(sample.topic);
  writer_.write(id, ++sequences_[sample.topic], sample.log_time_ns, sample.publish_time_ns,
                sample.cdr);
}

void write_cdr_recording(const std::filesystem::path& path, const std::vector<TimedSample>& samples,
                         recording::McapWriterOptions options) {
  CdrRecordingWriter writer(path, std::move(options));
  for (const TimedSample& sample : samples) writer.write(sample);
  writer.close();
}

std::vector<TimedSample> read_cdr_recording(const std::filesystem::path& path,
                                            const std::vector<std::string>& topics) {
  const recording::McapReader reader(path);
  const std::string file = path.string();
  // Channel id -> topic, for the channels wanted, each checked against the project's types.
  std::map<std::uint16_t, std::string> wanted;
  for (const recording::McapChannel& channel : reader.channels()) {
    if (!topics.empty() && std::find(topics.begin(), topics.end(), channel.topic) == topics.end())
      continue;
    const ProjectTopic* info = find_project_topic(channel.topic);
    SAS_THROW_UNLESS(info != nullptr, file, ": channel ", channel.id, " topic \"", channel.topic,
                     "\" is not a project topic");
    SAS_THROW_UNLESS(channel.message_encoding == kCdrMessageEncoding, file, ": channel ",
                     channel.id, " (", channel.topic, "): message encoding must be \"cdr\", got \"",
                     channel.message_encoding, "\"");
    const recording::McapSchema* schema = reader.find_schema(channel.schema_id);
    SAS_THROW_UNLESS(
        schema != nullptr && schema->encoding == kCdrSchemaEncoding &&
            schema->name == info->type_name,
        file, ": channel ", channel.id, " (", channel.topic, "): schema must be omgidl \"",
        info->type_name, "\", got ",
        schema == nullptr ? std::string("none") : schema->encoding + " \"" + schema->name + "\"");
    wanted.emplace(channel.id, channel.topic);
  }
  std::vector<TimedSample> samples;
  reader.for_each_message([&](const recording::McapMessage& message) {
    const auto found = wanted.find(message.channel_id);
    if (found == wanted.end()) return;
    samples.push_back({found->second, message.log_time_ns, message.publish_time_ns, message.data});
  });
  return samples;
}

}  // namespace sas::voyage_tools
