// The MCAP reader's from-memory entry point (used by fuzz_mcap) reads what the file reader
// reads: the same schemas, channels, statistics and messages for a file written by McapWriter
// (unchunked and in small chunks), the same rejection text for a corrupt copy (label in place of
// the path), and the truncation it reports when allowed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "sas/core/check.h"
#include "sas/recording/mcap_reader.h"
#include "sas/recording/mcap_writer.h"

namespace {

namespace fs = std::filesystem;
using sas::recording::McapReader;

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path write_recording(const std::string& name, std::uint64_t chunk_bytes) {
  const fs::path file =
      fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".mcap");
  sas::recording::McapWriterOptions options;
  options.chunk_size_bytes = chunk_bytes;
  sas::recording::McapWriter writer(file, options);
  const auto schema = writer.add_schema("test.Text", "jsonschema", "{}");
  const auto nav = writer.add_channel(schema, "rt/nav/state", "json");
  const auto wave = writer.add_channel(schema, "rt/env/wave_spectrum", "json");
  for (std::uint32_t i = 0; i < 20; ++i) {
    // Out of log-time order on purpose: the reader sorts.
    writer.write(i % 2 == 0 ? nav : wave, i, 1000 + (i * 7919) % 20, 0,
                 "{\"i\":" + std::to_string(i) + "}");
  }
  writer.close();
  return file;
}

TEST(McapFromBytes, ReadsWhatTheFileReaderReads) {
  for (std::uint64_t chunk : {std::uint64_t{1} << 20, std::uint64_t{64}}) {
    const fs::path file = write_recording("from_bytes", chunk);
    const McapReader from_file(file);
    const McapReader from_memory = McapReader::from_bytes(bytes_of(file), "memory.mcap");
    EXPECT_EQ(from_memory.schemas(), from_file.schemas());
    EXPECT_EQ(from_memory.channels(), from_file.channels());
    EXPECT_EQ(from_memory.chunk_indexes().size(), from_file.chunk_indexes().size());
    EXPECT_EQ(from_memory.statistics().message_count, 20U);
    const auto messages = from_memory.read_messages();
    EXPECT_EQ(messages, from_file.read_messages());
    ASSERT_EQ(messages.size(), 20U);
    for (std::size_t i = 1; i < messages.size(); ++i) {
      EXPECT_LE(messages[i - 1].log_time_ns, messages[i].log_time_ns);
    }
    fs::remove(file);
  }
}

TEST(McapFromBytes, RejectsAndTruncatesAsTheFileReaderDoes) {
  const fs::path file = write_recording("from_bytes_bad", 64);
  std::string bytes = bytes_of(file);
  // A changed byte in the first message's data: its chunk's CRC fails.
  std::string corrupt = bytes;
  const std::size_t payload = corrupt.find("{\"i\":0}");
  ASSERT_NE(payload, std::string::npos);
  corrupt[payload + 5] = '9';
  const fs::path corrupt_file = file.string() + ".corrupt";
  std::ofstream(corrupt_file, std::ios::binary) << corrupt;
  std::string file_error;
  std::string memory_error;
  try {
    McapReader reader(corrupt_file);
  } catch (const sas::InputError& error) {
    file_error = error.what();
  }
  try {
    McapReader::from_bytes(corrupt, corrupt_file.string());
  } catch (const sas::InputError& error) {
    memory_error = error.what();
  }
  EXPECT_FALSE(file_error.empty());
  EXPECT_EQ(memory_error, file_error);
  // Cut short: an error by default, the complete chunks when allowed.
  const std::string cut = bytes.substr(0, bytes.size() / 2);
  EXPECT_THROW(McapReader::from_bytes(cut, "cut.mcap"), sas::InputError);
  sas::recording::McapReadOptions options;
  options.allow_truncated = true;
  const McapReader truncated = McapReader::from_bytes(cut, "cut.mcap", options);
  ASSERT_TRUE(truncated.truncation().has_value());
  EXPECT_LT(truncated.read_messages().size(), 20U);
  EXPECT_THROW(McapReader::from_bytes("", "empty.mcap"), sas::InputError);
  fs::remove(file);
  fs::remove(corrupt_file);
}

}  // namespace
