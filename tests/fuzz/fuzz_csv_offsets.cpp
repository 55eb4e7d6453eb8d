// libFuzzer: the CSV offsets hull reader (libs/io csv_offsets_reader.h), from a stream.
#include <sstream>

#include "fuzz_support.h"
#include "sas/io/csv_offsets_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sas::fuzz::expect_only_input_errors([&] {
    std::istringstream in{std::string(sas::fuzz::as_text(data, size))};
    sas::io::read_csv_offsets(in, "fuzz.csv");
  });
  return 0;
}
