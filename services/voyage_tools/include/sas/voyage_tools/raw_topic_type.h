// A Fast DDS type that carries a sample's serialized bytes untouched: it has the name and the
// key kind of a generated type, so its endpoints match the typed ones, but serialize and
// deserialize only copy bytes. The recorder reads and the replayer writes with it, which makes
// record and replay lossless by construction.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <memory>
#include <string>

namespace sas::voyage_tools {

/// The data of a RawTopicType: CDR bytes with their encapsulation header.
struct RawSample {
  std::string cdr;
};

class RawTopicType final : public eprosima::fastdds::dds::TopicDataType {
 public:
  /// Takes the name, maximum size and key kind of `typed`, and uses it to compute keys.
  explicit RawTopicType(std::unique_ptr<eprosima::fastdds::dds::TopicDataType> typed);
  ~RawTopicType() override;

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5 = false) override;

 private:
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> typed_;
};

/// A RawTopicType for the project topic `topic_name` (project_topics.h). Throws sas::InputError
/// on an unknown topic.
std::unique_ptr<RawTopicType> make_raw_topic_type(const std::string& topic_name);

/// The topic `topic_name` on `participant` with a RawTopicType, created or found. A participant
/// that already registered the typed type under the same name cannot also carry raw samples of
/// it: throws std::runtime_error (use a participant of its own).
eprosima::fastdds::dds::Topic& raw_topic(eprosima::fastdds::dds::DomainParticipant& participant,
                                         const std::string& topic_name);

}  // namespace sas::voyage_tools
