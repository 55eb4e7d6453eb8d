// One DDS sample in time, as recordings store it and the replayer publishes it: the topic, when
// it happened and the sample's CDR bytes exactly as Fast DDS serializes them (with the 4-byte
// encapsulation header), so a sample passes through record and replay unchanged.
#pragma once

#include <cstdint>
#include <string>

namespace sas::voyage_tools {

struct TimedSample {
  std::string topic;                  // e.g. "rt/nav/state" (project_topics.h)
  std::uint64_t log_time_ns = 0;      // when it happened (recorded or scripted), UTC [ns]
  std::uint64_t publish_time_ns = 0;  // when its writer published it, UTC [ns]; = log time if
                                      // unknown
  std::string cdr;                    // serialized sample: encapsulation header + CDR body
  bool operator==(const TimedSample&) const = default;
};

}  // namespace sas::voyage_tools
