// Shared by the fuzzers: what counts as a finding. A parser may reject its input only with
// sas::InputError (its message names the field and value); anything else that escapes (an
// InternalError, std::out_of_range, bad_alloc, ...) is rethrown and libFuzzer reports it, as it
// reports the sanitizers' findings (out-of-bounds, use after free, undefined behaviour, leaks).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "sas/core/check.h"

namespace sas::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `parse`; an InputError is an accepted rejection (printed when SAS_FUZZ_VERBOSE is set,
/// to see why a seed is rejected: `SAS_FUZZ_VERBOSE=1 build-fuzz/bin/fuzz_x seed`).
template <typename Parse>
void expect_only_input_errors(Parse&& parse) {
  static const bool verbose = std::getenv("SAS_FUZZ_VERBOSE") != nullptr;
  try {
    parse();
  } catch (const sas::InputError& error) {
    if (verbose) std::fprintf(stderr, "rejected: %s\n", error.what());
  }
}

/// A folder with a small valid hull (barge.csv, a 40 m box barge) and a vessel folder
/// (vessel/vessel.pbtxt with loading LC1) for the configuration fuzzers' relative paths.
inline const std::filesystem::path& fixture_dir() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path root = fs::temp_directory_path() / "sas_fuzz_fixture";
    fs::create_directories(root / "vessel");
    for (const fs::path& folder : {root, root / "vessel"}) {
      std::ofstream hull(folder / "barge.csv");
      hull << "station_x_m,y_m,z_m\n";
      for (int x : {-20, 0, 20})
        hull << x << ",0,0\n" << x << ",3.8,0\n" << x << ",4,0.8\n" << x << ",4,6\n";
    }
    std::ofstream(root / "vessel" / "vessel.pbtxt")
        << "schema_version: 1\nname: \"barge\"\n"
           "particulars { lpp_m: 40 beam_m: 8 depth_m: 6 design_draught_m: 3 }\n"
           "hull { file: \"barge.csv\" }\n"
           "loading_conditions { name: \"LC1\" even_keel_draught_m: 3 gm_m: 0.3 "
           "roll_radius_of_gyration_m: 3 pitch_radius_of_gyration_m: 10 "
           "yaw_radius_of_gyration_m: 10 }\n";
    return root;
  }();
  return dir;
}

}  // namespace sas::fuzz
