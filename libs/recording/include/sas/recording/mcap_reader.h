// Reads an MCAP file (https://mcap.dev/spec): ours (McapWriter) and, as far as reasonable, those
// of other conforming writers: messages in uncompressed chunks or outside chunks, schemas and
// channels inside or outside chunks, with or without a summary. Compressed chunks (lz4, zstd)
// are not supported (open throws, naming the chunk); Attachment and Metadata records are counted
// and skipped.
//
// Opening validates the whole file once: the magic at both ends, every record length, the CRC of
// every chunk, of the data section and of the summary, that messages reference known channels
// and channels known schemas, and that the summary's Statistics match the data. Every failure
// throws sas::InputError "<file>: byte offset <n>: <what was wrong>".
//
// Truncated files (a crash of the recorder: no Footer, a last record cut short): by default
// open throws, naming the offset where the file stops making sense. With
// McapReadOptions::allow_truncated the reader keeps every complete record before that point (all
// chunks that were flushed, each CRC-checked), computes the statistics from them and reports the
// truncation in truncation(). Corruption inside a complete record (a bad CRC) is always an error.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sas/recording/mcap_records.h"

namespace sas::recording {

struct McapReadOptions {
  /// Accept a file cut short (see above) instead of throwing.
  bool allow_truncated = false;
};

/// Where and why a truncated file stops.
struct McapTruncation {
  std::uint64_t offset = 0;  // first byte not read: the start of the incomplete record
  std::string reason;
};

/// Log-time window for reading messages: start_ns <= log_time < end_ns.
struct McapTimeRange {
  std::uint64_t start_ns = 0;
  std::uint64_t end_ns = std::numeric_limits<std::uint64_t>::max();
};

class McapReader {
 public:
  /// Opens and validates `path` (see above). Throws sas::InputError naming the file, the byte
  /// offset and the problem.
  explicit McapReader(const std::filesystem::path& path, McapReadOptions options = {});

  /// Same, from the bytes of a recording held in memory (fuzzing, tests); `label` names it in
  /// errors where the path would. Behaves as reading a file with these bytes.
  static McapReader from_bytes(std::string bytes, const std::string& label,
                               McapReadOptions options = {});

  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }
  /// Every schema and channel of the file, by increasing id.
  const std::vector<McapSchema>& schemas() const { return schemas_; }
  const std::vector<McapChannel>& channels() const { return channels_; }
  /// Null if there is no such id.
  const McapSchema* find_schema(std::uint16_t id) const;
  const McapChannel* find_channel(std::uint16_t id) const;
  const McapChannel* find_channel(const std::string& topic) const;
  /// The Statistics record of the summary; computed from the data when there is no summary or
  /// the file is truncated (has_summary() false), then agreeing with the summary's definition.
  const McapStatistics& statistics() const { return statistics_; }
  /// The Chunk Index records of the summary; built from the data when there is no summary.
  const std::vector<McapChunkIndex>& chunk_indexes() const { return chunk_indexes_; }
  bool has_summary() const { return has_summary_; }
  /// Set when the file was truncated and opened with allow_truncated.
  const std::optional<McapTruncation>& truncation() const { return truncation_; }

  /// Calls `visit` for every message with a log time in `range`, in log-time order (equal times
  /// in file order). Reads chunk by chunk: memory is bounded by the chunks that overlap in time.
  /// Throws sas::InputError if the file changed since it was opened and no longer validates.
  void for_each_message(const std::function<void(const McapMessage&)>& visit,
                        McapTimeRange range = {}) const;
  /// All messages in `range`, in log-time order.
  std::vector<McapMessage> read_messages(McapTimeRange range = {}) const;

 private:
  // A run of messages the iteration reads at once: a chunk, or a message outside chunks.
  struct Source {
    std::uint64_t start_time_ns = 0;
    std::uint64_t end_time_ns = 0;
    std::uint64_t offset = 0;  // of the Chunk or Message record
    std::uint64_t length = 0;  // of the whole record
    bool is_chunk = false;
  };

  struct Opening;  // the steps of the constructor
  McapReader(std::shared_ptr<const std::string> bytes, const std::string& label);
  void open(McapReadOptions options);
  // The file at path_, or a stream over bytes_ when the recording is in memory.
  std::unique_ptr<std::istream> open_stream() const;
  void read_summary(std::string_view summary, std::uint64_t summary_start,
                    const McapStatistics& computed,
                    const std::vector<McapChunkIndex>& computed_chunks);
  void add_schema(const McapSchema& schema, std::uint64_t offset);
  void add_channel(const McapChannel& channel, std::uint64_t offset);
  std::vector<McapMessage> load(std::istream& in, const Source& source) const;

  std::filesystem::path path_;
  std::shared_ptr<const std::string> bytes_;  // set when reading from memory
  std::string label_;                         // the path as errors print it
  std::uint64_t file_size_ = 0;
  std::string profile_;
  std::string library_;
  std::map<std::uint16_t, McapSchema> schemas_by_id_;
  std::map<std::uint16_t, McapChannel> channels_by_id_;
  std::vector<McapSchema> schemas_;  // the maps' values, by id
  std::vector<McapChannel> channels_;
  McapStatistics statistics_;
  std::vector<McapChunkIndex> chunk_indexes_;
  bool has_summary_ = false;
  std::optional<McapTruncation> truncation_;
  std::vector<Source> sources_;  // in file order
};

}  // namespace sas::recording
