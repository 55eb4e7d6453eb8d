// libFuzzer: the GHS geometry reader (libs/io ghs_reader.h), from a stream, with and without
// dropping degenerate end sections.
#include <sstream>

#include "fuzz_support.h"
#include "sas/io/ghs_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (bool drop : {false, true}) {
    sas::fuzz::expect_only_input_errors([&] {
      std::istringstream in{std::string(sas::fuzz::as_text(data, size))};
      sas::io::GhsReadOptions options;
      options.drop_degenerate_end_sections = drop;
      sas::io::read_ghs_geometry(in, "fuzz.gf", options);
    });
  }
  return 0;
}
