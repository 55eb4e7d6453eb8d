// libFuzzer: the STL reader (libs/io stl_reader.h), ASCII and binary, from bytes.
#include "fuzz_support.h"
#include "sas/io/stl_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sas::fuzz::expect_only_input_errors(
      [&] { sas::io::parse_stl(sas::fuzz::as_text(data, size), "fuzz.stl"); });
  return 0;
}
