// Ranges given on the command line as START:END:STEP (either order; STEP > 0), one value, or a
// list of them.
#pragma once

#include <string>
#include <vector>

namespace sas::cli {

/// "0.2:2.0:0.1" -> 0.2, 0.3, ..., 2.0; "2:0:0.5" -> 2, 1.5, 1, 0.5, 0; "1.5" -> 1.5; a
/// comma-separated list of these, e.g. "7,9:11:2" -> 7, 9, 11.
/// The end is included when it lies on the grid (to 1e-9 of a step).
/// Throws sas::InputError naming `option` and the text on a malformed or non-finite range.
std::vector<double> parse_range(const std::string& text, const std::string& option);

}  // namespace sas::cli
