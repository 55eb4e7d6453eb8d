// libFuzzer: the roll advisor's service configuration (services/roll_advisor service_config.h)
// from text; relative paths resolve in a fixture folder holding vessel/vessel.pbtxt.
#include "fuzz_support.h"
#include "sas/roll_advisor/service_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sas::fuzz::expect_only_input_errors([&] {
    sas::roll_advisor::parse_service_config(std::string(sas::fuzz::as_text(data, size)),
                                            "fuzz.pbtxt", sas::fuzz::fixture_dir());
  });
  return 0;
}
