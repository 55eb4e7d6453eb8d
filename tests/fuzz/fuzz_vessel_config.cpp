// libFuzzer: the vessel configuration (libs/io vessel_loader.h, protobuf text format and its
// validation) from text; relative hull paths resolve in a fixture folder holding barge.csv.
#include "fuzz_support.h"
#include "sas/io/vessel_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sas::fuzz::expect_only_input_errors([&] {
    sas::io::load_vessel_from_text(std::string(sas::fuzz::as_text(data, size)), "fuzz.pbtxt",
                                   sas::fuzz::fixture_dir().string());
  });
  return 0;
}
