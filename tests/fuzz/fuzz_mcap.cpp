// libFuzzer: the MCAP recording reader (libs/recording mcap_reader.h) from memory: open and
// validate, then read every message, as strict and as allowing truncation.
#include "fuzz_support.h"
#include "sas/recording/mcap_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (bool allow_truncated : {false, true}) {
    sas::fuzz::expect_only_input_errors([&] {
      sas::recording::McapReadOptions options;
      options.allow_truncated = allow_truncated;
      const auto reader = sas::recording::McapReader::from_bytes(
          std::string(sas::fuzz::as_text(data, size)), "fuzz.mcap", options);
      std::size_t bytes = 0;
      reader.for_each_message(
          [&](const sas::recording::McapMessage& message) { bytes += message.data.size(); });
    });
  }
  return 0;
}
