#include "sas/recording/mcap_reader.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <queue>
#include <set>
#include <streambuf>

#include "mcap_serialization.h"
#include "sas/core/check.h"
#include "sas/recording/crc32.h"

namespace sas::recording {

using detail::ByteCursor;
using detail::kFooterRecordBytes;
using detail::kMagic;
using detail::kRecordPrefixBytes;
using detail::throw_at;

namespace {

std::string hex(std::uint32_t value) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text = "0x00000000";
  for (int i = 0; i < 8; ++i) {
    text[static_cast<std::size_t>(9 - i)] = kDigits[(value >> (4 * i)) & 0xFu];
  }
  return text;
}

std::string opcode_name(std::uint8_t opcode) {
  static const std::map<std::uint8_t, std::string> names{
      {0x01, "Header"},           {0x02, "Footer"},         {0x03, "Schema"},
      {0x04, "Channel"},          {0x05, "Message"},        {0x06, "Chunk"},
      {0x07, "Message Index"},    {0x08, "Chunk Index"},    {0x09, "Attachment"},
      {0x0A, "Attachment Index"}, {0x0B, "Statistics"},     {0x0C, "Metadata"},
      {0x0D, "Metadata Index"},   {0x0E, "Summary Offset"}, {0x0F, "Data End"}};
  const auto found = names.find(opcode);
  return found != names.end() ? found->second
                              : sas::detail::concat("unknown (opcode ", unsigned{opcode}, ")");
}

// A read-only, seekable stream buffer over bytes in memory (std::ispanstream is C++23).
class MemoryBuffer : public std::streambuf {
 public:
  explicit MemoryBuffer(const std::string& bytes) {
    char* begin = const_cast<char*>(bytes.data());  // never written: no put area
    setg(begin, begin, begin + bytes.size());
  }

 protected:
  pos_type seekoff(off_type offset, std::ios_base::seekdir way, std::ios_base::openmode) override {
    const off_type base = way == std::ios_base::beg   ? 0
                          : way == std::ios_base::cur ? gptr() - eback()
                                                      : egptr() - eback();
    return seekpos(pos_type(base + offset), std::ios_base::in);
  }
  pos_type seekpos(pos_type position, std::ios_base::openmode) override {
    const off_type at = position;
    if (at < 0 || at > egptr() - eback()) return pos_type(off_type(-1));
    setg(eback(), eback() + at, egptr());
    return position;
  }
};

// An istream that owns its MemoryBuffer.
class MemoryStream : public std::istream {
 public:
  explicit MemoryStream(std::shared_ptr<const std::string> bytes)
      : std::istream(nullptr), bytes_(std::move(bytes)), buffer_(*bytes_) {
    rdbuf(&buffer_);
  }

 private:
  std::shared_ptr<const std::string> bytes_;
  MemoryBuffer buffer_;
};

// Reads `length` bytes at `offset`; the caller has checked that they lie inside the file.
std::string read_at(std::istream& in, const std::string& label, std::uint64_t offset,
                    std::uint64_t length) {
  std::string bytes(length, '\0');
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(bytes.data(), static_cast<std::streamsize>(length));
  if (static_cast<std::uint64_t>(in.gcount()) != length) {
    throw_at(label, offset, sas::detail::concat("cannot read ", length, " bytes"));
  }
  return bytes;
}

std::uint64_t u64_at(std::string_view bytes, std::size_t at) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    value |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(bytes[at + i])) << (8 * i);
  }
  return value;
}

// One record of an in-memory run of records (a chunk's contents or the summary).
struct RecordView {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;  // of the record in the file
  ByteCursor content;
};

// Calls `visit` for each record of `bytes` (which start at file offset `base`); a record that
// runs past the end is an error.
template <typename Visit>
void for_each_record(std::string_view bytes, std::uint64_t base, const std::string& label,
                     std::string_view where, Visit visit) {
  std::uint64_t position = 0;
  while (position < bytes.size()) {
    if (bytes.size() - position < kRecordPrefixBytes) {
      throw_at(label, base + position,
               sas::detail::concat(where, " ends inside a record prefix (", bytes.size() - position,
                                   " of 9 bytes)"));
    }
    const auto opcode = static_cast<std::uint8_t>(bytes[position]);
    const std::uint64_t length = u64_at(bytes, position + 1);
    if (length > bytes.size() - position - kRecordPrefixBytes) {
      throw_at(label, base + position,
               sas::detail::concat(opcode_name(opcode), " record of length ", length,
                                   " runs past the end of ", where, " (",
                                   bytes.size() - position - kRecordPrefixBytes, " bytes left)"));
    }
    visit(RecordView{opcode, base + position,
                     ByteCursor(bytes.substr(position + kRecordPrefixBytes, length),
                                base + position + kRecordPrefixBytes, label)});
    position += kRecordPrefixBytes + length;
  }
}

// The fixed fields of a Chunk record and a view of its records.
struct ChunkView {
  std::uint64_t start_time_ns = 0;
  std::uint64_t end_time_ns = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t crc = 0;
  std::string compression;
  std::string_view records;
  std::uint64_t records_offset = 0;  // in the file
};

ChunkView parse_chunk(ByteCursor& in, std::uint64_t chunk_offset, const std::string& label) {
  ChunkView chunk;
  chunk.start_time_ns = in.u64();
  chunk.end_time_ns = in.u64();
  chunk.uncompressed_size = in.u64();
  chunk.crc = in.u32();
  chunk.compression = in.string();
  const std::uint64_t records_length = in.u64();
  chunk.records_offset = in.offset();
  chunk.records = in.bytes(records_length, "the chunk records");
  if (!chunk.compression.empty()) {
    throw_at(label, chunk_offset,
             sas::detail::concat("chunk compression '", chunk.compression,
                                 "' is not supported (only uncompressed chunks)"));
  }
  if (chunk.uncompressed_size != records_length) {
    throw_at(label, chunk_offset,
             sas::detail::concat("uncompressed chunk of ", records_length,
                                 " bytes says its uncompressed size is ", chunk.uncompressed_size));
  }
  const std::uint32_t computed = crc32(chunk.records);
  if (chunk.crc != 0 && computed != chunk.crc) {
    throw_at(label, chunk_offset,
             sas::detail::concat("chunk CRC mismatch: the record says ", hex(chunk.crc), ", its ",
                                 records_length, " bytes of records give ", hex(computed)));
  }
  return chunk;
}

void check_message_length(const RecordView& record, const std::string& label) {
  if (record.content.remaining() < detail::kMessageHeaderBytes) {
    throw_at(label, record.offset,
             sas::detail::concat("Message record of ", record.content.remaining(),
                                 " bytes is shorter than its 22-byte header"));
  }
}

}  // namespace

// The work of opening a file, step by step: magic, Footer, Header, data section, summary.
struct McapReader::Opening {
  McapReader& reader;
  McapReadOptions options;
  std::unique_ptr<std::istream> stream;
  std::istream& in;
  const std::string& label;
  // From the Footer, when the file ends with one.
  bool has_footer = false;
  std::uint64_t footer_offset = 0;
  std::uint64_t summary_start = 0;
  std::uint64_t summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
  std::uint64_t data_end_limit = 0;  // where the data section must end
  std::uint64_t data_start = 0;      // after the Header
  // What the data section holds, to compare with the summary.
  McapStatistics computed;
  std::vector<McapChunkIndex> computed_chunks;

  Opening(McapReader& r, McapReadOptions o)
      : reader(r), options(o), stream(r.open_stream()), in(*stream), label(r.label_) {}

  void check_magic() {
    if (!in) throw InputError(sas::detail::concat(label, ": cannot open the recording"));
    in.seekg(0, std::ios::end);
    reader.file_size_ = static_cast<std::uint64_t>(in.tellg());
    if (reader.file_size_ == 0) throw_at(label, 0, "empty file, not an MCAP recording");
    if (reader.file_size_ < kMagic.size() || read_at(in, label, 0, kMagic.size()) != kMagic) {
      throw_at(label, 0,
               "not an MCAP file: it does not start with the MCAP magic 89 4d 43 41 50 30 0d 0a");
    }
  }

  // Footer and closing magic sit at fixed places from the end; without them the file is
  // truncated (or its end is corrupt: the data section then tells which).
  void read_footer() {
    const std::uint64_t size = reader.file_size_;
    data_end_limit = size;
    if (size < 2 * kMagic.size() + 2 * kRecordPrefixBytes + kFooterRecordBytes) return;
    footer_offset = size - kMagic.size() - kFooterRecordBytes;
    const std::string tail = read_at(in, label, footer_offset, kFooterRecordBytes + kMagic.size());
    if (std::string_view(tail).substr(kFooterRecordBytes) != kMagic ||
        static_cast<std::uint8_t>(tail[0]) != static_cast<std::uint8_t>(McapOpcode::kFooter) ||
        u64_at(tail, 1) != detail::kFooterContentBytes) {
      return;
    }
    has_footer = true;
    summary_start = u64_at(tail, 9);
    summary_offset_start = u64_at(tail, 17);
    summary_crc = ByteCursor(std::string_view(tail).substr(25, 4), footer_offset + 25, label).u32();
    data_end_limit = summary_start != 0 ? summary_start : footer_offset;
    if (data_end_limit > footer_offset || data_end_limit < kMagic.size() + kRecordPrefixBytes) {
      throw_at(label, footer_offset,
               sas::detail::concat("Footer summary_start ", summary_start,
                                   " lies outside the file's records"));
    }
  }

  void read_header() {
    if (reader.file_size_ < kMagic.size() + kRecordPrefixBytes) {
      throw_at(label, kMagic.size(), "the file ends before the Header record (truncated)");
    }
    const std::string prefix = read_at(in, label, kMagic.size(), kRecordPrefixBytes);
    if (static_cast<std::uint8_t>(prefix[0]) != static_cast<std::uint8_t>(McapOpcode::kHeader)) {
      throw_at(label, kMagic.size(),
               "the first record is a " + opcode_name(static_cast<std::uint8_t>(prefix[0])) +
                   " record, not the Header");
    }
    const std::uint64_t length = u64_at(prefix, 1);
    if (length > data_end_limit - kMagic.size() - kRecordPrefixBytes) {
      throw_at(label, kMagic.size(),
               sas::detail::concat("Header record of length ", length,
                                   " runs past the end of the data section"));
    }
    const std::string content = read_at(in, label, kMagic.size() + kRecordPrefixBytes, length);
    ByteCursor cursor(content, kMagic.size() + kRecordPrefixBytes, label);
    reader.profile_ = cursor.string();
    reader.library_ = cursor.string();
    data_start = kMagic.size() + kRecordPrefixBytes + length;
  }

  // An incomplete data section: corruption if the file has a Footer, else truncation, an error
  // unless allowed.
  void truncated(std::uint64_t offset, const std::string& reason) {
    if (has_footer) throw_at(label, offset, reason);
    if (!options.allow_truncated) {
      throw_at(label, offset,
               reason +
                   " (the file is truncated: no Footer; McapReadOptions::allow_truncated "
                   "reads the complete records before this offset)");
    }
    reader.truncation_ = McapTruncation{offset, reason};
  }

  void count_message(const McapMessage& message, std::uint64_t offset) {
    if (reader.channels_by_id_.count(message.channel_id) == 0) {
      throw_at(label, offset,
               sas::detail::concat("Message on channel ", message.channel_id,
                                   ", which no earlier Channel record declares"));
    }
    if (computed.message_count == 0) {
      computed.message_start_time_ns = message.log_time_ns;
      computed.message_end_time_ns = message.log_time_ns;
    }
    computed.message_start_time_ns = std::min(computed.message_start_time_ns, message.log_time_ns);
    computed.message_end_time_ns = std::max(computed.message_end_time_ns, message.log_time_ns);
    ++computed.message_count;
    ++computed.channel_message_counts[message.channel_id];
  }

  // A Chunk record at `offset`: CRC, then its Schema, Channel and Message records.
  void scan_chunk(ByteCursor& content, std::uint64_t offset, std::uint64_t record_length) {
    const ChunkView chunk = parse_chunk(content, offset, label);
    std::uint64_t messages_in_chunk = 0;
    for_each_record(chunk.records, chunk.records_offset, label, "the chunk", [&](RecordView inner) {
      switch (static_cast<McapOpcode>(inner.opcode)) {
        case McapOpcode::kSchema:
          reader.add_schema(detail::parse_schema(inner.content), inner.offset);
          break;
        case McapOpcode::kChannel:
          reader.add_channel(detail::parse_channel(inner.content), inner.offset);
          break;
        case McapOpcode::kMessage: {
          check_message_length(inner, label);
          const McapMessage message = detail::parse_message(inner.content);
          count_message(message, inner.offset);
          if (message.log_time_ns < chunk.start_time_ns ||
              message.log_time_ns > chunk.end_time_ns) {
            throw_at(label, inner.offset,
                     sas::detail::concat("Message log time ", message.log_time_ns,
                                         " ns lies outside its chunk's range [",
                                         chunk.start_time_ns, ", ", chunk.end_time_ns, "]"));
          }
          ++messages_in_chunk;
          break;
        }
        default:
          break;  // not allowed in a chunk, or from a later spec: skip
      }
    });
    ++computed.chunk_count;
    McapChunkIndex index;
    index.message_start_time_ns = chunk.start_time_ns;
    index.message_end_time_ns = chunk.end_time_ns;
    index.chunk_start_offset = offset;
    index.chunk_length = record_length;
    index.compression = chunk.compression;
    index.compressed_size = chunk.records.size();
    index.uncompressed_size = chunk.uncompressed_size;
    computed_chunks.push_back(index);
    if (messages_in_chunk > 0) {
      reader.sources_.push_back(
          {chunk.start_time_ns, chunk.end_time_ns, offset, record_length, true});
    }
  }

  // Every record from the Header to Data End, each read whole: lengths, CRCs, references.
  void scan_data_section() {
    Crc32 data_crc;  // from the first byte of the file up to Data End
    data_crc.update(read_at(in, label, 0, data_start));
    std::set<std::uint16_t> message_index_channels;  // after the last chunk
    std::uint64_t position = data_start;
    bool saw_data_end = false;
    while (position < data_end_limit && !saw_data_end) {
      if (data_end_limit - position < kRecordPrefixBytes) {
        truncated(position, sas::detail::concat("the data section ends inside a record prefix (",
                                                data_end_limit - position, " of 9 bytes)"));
        return;
      }
      const std::string prefix = read_at(in, label, position, kRecordPrefixBytes);
      const auto opcode = static_cast<std::uint8_t>(prefix[0]);
      const std::uint64_t length = u64_at(prefix, 1);
      if (length > data_end_limit - position - kRecordPrefixBytes) {
        truncated(position, sas::detail::concat(opcode_name(opcode), " record of length ", length,
                                                " runs past the end of the data section (",
                                                data_end_limit - position - kRecordPrefixBytes,
                                                " bytes left)"));
        return;
      }
      const std::string bytes = read_at(in, label, position + kRecordPrefixBytes, length);
      ByteCursor content(bytes, position + kRecordPrefixBytes, label);
      const std::uint64_t record_length = kRecordPrefixBytes + length;
      switch (static_cast<McapOpcode>(opcode)) {
        case McapOpcode::kSchema:
          reader.add_schema(detail::parse_schema(content), position);
          break;
        case McapOpcode::kChannel:
          reader.add_channel(detail::parse_channel(content), position);
          break;
        case McapOpcode::kMessage: {
          check_message_length(RecordView{opcode, position, content}, label);
          const McapMessage message = detail::parse_message(content);
          count_message(message, position);
          reader.sources_.push_back(
              {message.log_time_ns, message.log_time_ns, position, record_length, false});
          break;
        }
        case McapOpcode::kChunk:
          scan_chunk(content, position, record_length);
          message_index_channels.clear();
          break;
        case McapOpcode::kMessageIndex: {
          const std::uint16_t channel_id = content.u16();
          content.u64_pair_array();  // validates the framing
          if (!computed_chunks.empty() && message_index_channels.insert(channel_id).second) {
            computed_chunks.back().message_index_offsets[channel_id] = position;
            computed_chunks.back().message_index_length += record_length;
          }
          break;
        }
        case McapOpcode::kAttachment:
          ++computed.attachment_count;
          break;
        case McapOpcode::kMetadata:
          ++computed.metadata_count;
          break;
        case McapOpcode::kDataEnd: {
          const std::uint32_t stored = content.u32();
          if (stored != 0 && stored != data_crc.value()) {
            throw_at(label, position,
                     sas::detail::concat("data section CRC mismatch: Data End says ", hex(stored),
                                         ", bytes 0..", position, " give ", hex(data_crc.value())));
          }
          saw_data_end = true;
          break;
        }
        case McapOpcode::kHeader:
        case McapOpcode::kFooter:
        case McapOpcode::kChunkIndex:
        case McapOpcode::kAttachmentIndex:
        case McapOpcode::kStatistics:
        case McapOpcode::kMetadataIndex:
        case McapOpcode::kSummaryOffset:
          throw_at(label, position,
                   "a " + opcode_name(opcode) + " record is not allowed in the data section");
        default:
          break;  // opcodes of later versions or of applications: skip
      }
      data_crc.update(prefix);
      data_crc.update(bytes);
      position += record_length;
    }
    if (!saw_data_end) {
      truncated(position, has_footer ? "the data section has no Data End record"
                                     : "the file ends after a complete record but has no Data "
                                       "End and Footer");
      return;
    }
    if (has_footer && position != data_end_limit) {
      throw_at(label, position,
               sas::detail::concat("Data End is followed by ", data_end_limit - position,
                                   " bytes before the summary the Footer points to"));
    }
  }

  // The summary (CRC, then records checked against the data) and the Summary Offset section.
  void read_summary_section() {
    if (!has_footer || summary_start == 0) return;
    const std::uint64_t summary_end =
        summary_offset_start != 0 ? summary_offset_start : footer_offset;
    if (summary_end < summary_start || summary_end > footer_offset) {
      throw_at(label, footer_offset,
               sas::detail::concat("Footer summary_offset_start ", summary_offset_start,
                                   " lies outside [summary_start ", summary_start, ", Footer at ",
                                   footer_offset, "]"));
    }
    // The summary CRC runs from the summary start through the Footer's summary_offset_start.
    const std::string summary =
        read_at(in, label, summary_start, footer_offset + 25 - summary_start);
    const std::uint32_t computed_crc = crc32(summary);
    if (summary_crc != 0 && summary_crc != computed_crc) {
      throw_at(label, footer_offset,
               sas::detail::concat("summary CRC mismatch: the Footer says ", hex(summary_crc),
                                   ", bytes ", summary_start, "..", footer_offset + 25, " give ",
                                   hex(computed_crc)));
    }
    const std::string_view view(summary);
    reader.read_summary(view.substr(0, summary_end - summary_start), summary_start, computed,
                        computed_chunks);
    for_each_record(
        view.substr(summary_end - summary_start, footer_offset - summary_end), summary_end, label,
        "the summary offset section", [&](RecordView record) {
          if (record.opcode != static_cast<std::uint8_t>(McapOpcode::kSummaryOffset)) {
            throw_at(label, record.offset,
                     "a " + opcode_name(record.opcode) + " record in the summary offset section");
          }
          record.content.u8();
          const std::uint64_t group_start = record.content.u64();
          const std::uint64_t group_length = record.content.u64();
          if (group_start < summary_start || group_length > summary_end ||
              group_start > summary_end - group_length) {
            throw_at(label, record.offset,
                     sas::detail::concat("Summary Offset group [", group_start, ", +", group_length,
                                         ") lies outside the summary"));
          }
        });
  }
};

McapReader::McapReader(const std::filesystem::path& path, McapReadOptions options)
    : path_(path), label_(path.string()) {
  open(options);
}

McapReader::McapReader(std::shared_ptr<const std::string> bytes, const std::string& label)
    : bytes_(std::move(bytes)), label_(label) {}

McapReader McapReader::from_bytes(std::string bytes, const std::string& label,
                                  McapReadOptions options) {
  McapReader reader(std::make_shared<const std::string>(std::move(bytes)), label);
  reader.open(options);
  return reader;
}

std::unique_ptr<std::istream> McapReader::open_stream() const {
  if (bytes_) return std::make_unique<MemoryStream>(bytes_);
  return std::make_unique<std::ifstream>(path_, std::ios::binary);
}

void McapReader::open(McapReadOptions options) {
  Opening opening(*this, options);
  opening.check_magic();
  opening.read_footer();
  opening.read_header();
  opening.scan_data_section();
  // What the data holds; the summary, if any, replaces it after checking it agrees.
  statistics_ = opening.computed;
  statistics_.schema_count = static_cast<std::uint16_t>(schemas_by_id_.size());
  statistics_.channel_count = static_cast<std::uint32_t>(channels_by_id_.size());
  for (const auto& [id, channel] : channels_by_id_) statistics_.channel_message_counts[id] += 0;
  chunk_indexes_ = opening.computed_chunks;
  opening.read_summary_section();
  for (const auto& [id, schema] : schemas_by_id_) schemas_.push_back(schema);
  for (const auto& [id, channel] : channels_by_id_) channels_.push_back(channel);
}

void McapReader::add_schema(const McapSchema& schema, std::uint64_t offset) {
  if (schema.id == 0) return;  // invalid by the specification: ignored
  const auto [found, inserted] = schemas_by_id_.emplace(schema.id, schema);
  if (!inserted && !(found->second == schema)) {
    throw_at(label_, offset,
             sas::detail::concat("Schema ", schema.id, " '", schema.name,
                                 "' differs from an earlier Schema record with the same id"));
  }
}

void McapReader::add_channel(const McapChannel& channel, std::uint64_t offset) {
  if (channel.schema_id != 0 && schemas_by_id_.count(channel.schema_id) == 0) {
    throw_at(label_, offset,
             sas::detail::concat("Channel ", channel.id, " '", channel.topic, "' uses schema ",
                                 channel.schema_id, ", which no earlier Schema record declares"));
  }
  const auto [found, inserted] = channels_by_id_.emplace(channel.id, channel);
  if (!inserted && !(found->second == channel)) {
    throw_at(label_, offset,
             sas::detail::concat("Channel ", channel.id, " '", channel.topic,
                                 "' differs from an earlier Channel record with the same id"));
  }
}

void McapReader::read_summary(std::string_view summary, std::uint64_t summary_start,
                              const McapStatistics& computed,
                              const std::vector<McapChunkIndex>& computed_chunks) {
  has_summary_ = true;
  std::vector<McapChunkIndex> summary_chunks;
  std::optional<std::pair<McapStatistics, std::uint64_t>> summary_statistics;
  for_each_record(summary, summary_start, label_, "the summary", [&](RecordView record) {
    switch (static_cast<McapOpcode>(record.opcode)) {
      case McapOpcode::kSchema:
        add_schema(detail::parse_schema(record.content), record.offset);
        break;
      case McapOpcode::kChannel:
        add_channel(detail::parse_channel(record.content), record.offset);
        break;
      case McapOpcode::kStatistics:
        if (summary_statistics) {
          throw_at(label_, record.offset, "a second Statistics record in the summary");
        }
        summary_statistics.emplace(detail::parse_statistics(record.content), record.offset);
        break;
      case McapOpcode::kChunkIndex: {
        McapChunkIndex index = detail::parse_chunk_index(record.content);
        const auto same_chunk = [&](const McapChunkIndex& chunk) {
          return chunk.chunk_start_offset == index.chunk_start_offset &&
                 chunk.chunk_length == index.chunk_length;
        };
        if (std::none_of(computed_chunks.begin(), computed_chunks.end(), same_chunk)) {
          throw_at(label_, record.offset,
                   sas::detail::concat("Chunk Index points to a chunk at byte offset ",
                                       index.chunk_start_offset, " of length ", index.chunk_length,
                                       ", where the data section has no such Chunk record"));
        }
        summary_chunks.push_back(std::move(index));
        break;
      }
      case McapOpcode::kAttachmentIndex:
      case McapOpcode::kMetadataIndex:
        break;
      case McapOpcode::kHeader:
      case McapOpcode::kFooter:
      case McapOpcode::kMessage:
      case McapOpcode::kChunk:
      case McapOpcode::kMessageIndex:
      case McapOpcode::kAttachment:
      case McapOpcode::kMetadata:
      case McapOpcode::kSummaryOffset:
      case McapOpcode::kDataEnd:
        throw_at(label_, record.offset,
                 "a " + opcode_name(record.opcode) + " record is not allowed in the summary");
      default:
        break;
    }
  });
  if (!summary_chunks.empty()) {
    if (summary_chunks.size() != computed_chunks.size()) {
      throw_at(label_, summary_start,
               sas::detail::concat("the summary indexes ", summary_chunks.size(),
                                   " chunks, the data section holds ", computed_chunks.size()));
    }
    chunk_indexes_ = std::move(summary_chunks);
  }
  if (summary_statistics) {
    const McapStatistics& statistics = summary_statistics->first;
    const std::uint64_t offset = summary_statistics->second;
    const auto mismatch = [&](std::string_view field, std::uint64_t stored, std::uint64_t data) {
      if (stored != data) {
        throw_at(label_, offset,
                 sas::detail::concat("Statistics ", field, " is ", stored,
                                     ", the data section gives ", data));
      }
    };
    mismatch("message_count", statistics.message_count, computed.message_count);
    mismatch("chunk_count", statistics.chunk_count, computed.chunk_count);
    mismatch("message_start_time", statistics.message_start_time_ns,
             computed.message_start_time_ns);
    mismatch("message_end_time", statistics.message_end_time_ns, computed.message_end_time_ns);
    for (const auto& [channel_id, count] : statistics.channel_message_counts) {
      const auto found = computed.channel_message_counts.find(channel_id);
      mismatch(sas::detail::concat("channel_message_counts[", channel_id, "]"), count,
               found != computed.channel_message_counts.end() ? found->second : 0);
    }
    statistics_ = statistics;
  }
}

const McapSchema* McapReader::find_schema(std::uint16_t id) const {
  const auto found = schemas_by_id_.find(id);
  return found != schemas_by_id_.end() ? &found->second : nullptr;
}

const McapChannel* McapReader::find_channel(std::uint16_t id) const {
  const auto found = channels_by_id_.find(id);
  return found != channels_by_id_.end() ? &found->second : nullptr;
}

const McapChannel* McapReader::find_channel(const std::string& topic) const {
  for (const auto& [id, channel] : channels_by_id_) {
    if (channel.topic == topic) return &channel;
  }
  return nullptr;
}

std::vector<McapMessage> McapReader::load(std::istream& in, const Source& source) const {
  if (source.offset + source.length > file_size_) {
    throw_at(label_, source.offset, "the file shrank since it was opened");
  }
  const std::string record = read_at(in, label_, source.offset, source.length);
  ByteCursor content(std::string_view(record).substr(kRecordPrefixBytes),
                     source.offset + kRecordPrefixBytes, label_);
  std::vector<McapMessage> messages;
  if (!source.is_chunk) {
    messages.push_back(detail::parse_message(content));
    return messages;
  }
  const ChunkView chunk = parse_chunk(content, source.offset, label_);
  for_each_record(chunk.records, chunk.records_offset, label_, "the chunk", [&](RecordView inner) {
    if (inner.opcode == static_cast<std::uint8_t>(McapOpcode::kMessage)) {
      check_message_length(inner, label_);
      messages.push_back(detail::parse_message(inner.content));
    }
  });
  return messages;
}

void McapReader::for_each_message(const std::function<void(const McapMessage&)>& visit,
                                  McapTimeRange range) const {
  // Sources overlapping the range, by start time: a source is read only once no message still
  // to come from an unread source can precede the earliest one pending.
  std::vector<const Source*> sources;
  for (const Source& source : sources_) {
    if (source.end_time_ns >= range.start_ns && source.start_time_ns < range.end_ns) {
      sources.push_back(&source);
    }
  }
  std::stable_sort(sources.begin(), sources.end(), [](const Source* a, const Source* b) {
    return a->start_time_ns < b->start_time_ns;
  });
  struct Pending {
    McapMessage message;
    std::uint64_t source_offset;
    std::size_t position;  // in its source
  };
  const auto later = [](const Pending& a, const Pending& b) {
    if (a.message.log_time_ns != b.message.log_time_ns) {
      return a.message.log_time_ns > b.message.log_time_ns;
    }
    if (a.source_offset != b.source_offset) return a.source_offset > b.source_offset;
    return a.position > b.position;
  };
  std::priority_queue<Pending, std::vector<Pending>, decltype(later)> pending(later);
  const std::unique_ptr<std::istream> stream = open_stream();
  std::istream& in = *stream;
  if (!in) throw InputError(sas::detail::concat(label_, ": cannot open the recording"));
  std::size_t next = 0;
  while (next < sources.size() || !pending.empty()) {
    while (next < sources.size() &&
           (pending.empty() || sources[next]->start_time_ns <= pending.top().message.log_time_ns)) {
      std::vector<McapMessage> messages = load(in, *sources[next]);
      for (std::size_t i = 0; i < messages.size(); ++i) {
        if (messages[i].log_time_ns >= range.start_ns && messages[i].log_time_ns < range.end_ns) {
          pending.push({std::move(messages[i]), sources[next]->offset, i});
        }
      }
      ++next;
    }
    if (pending.empty()) continue;
    visit(pending.top().message);
    pending.pop();
  }
}

std::vector<McapMessage> McapReader::read_messages(McapTimeRange range) const {
  std::vector<McapMessage> messages;
  for_each_message([&](const McapMessage& message) { messages.push_back(message); }, range);
  return messages;
}

}  // namespace sas::recording
