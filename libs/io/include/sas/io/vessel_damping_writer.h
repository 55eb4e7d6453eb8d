// Writes a measured roll damping into a loading condition of a vessel configuration (what
// `sas decay --write-loading` does), so the simulator uses it in place of Miller or Ikeda.
#pragma once

#include <string>

#include "sas/hull/vessel.h"

namespace sas::io {

/// Reads the configuration `vessel_path` (a folder or its .pbtxt), puts a measured_roll_damping
/// block into loading `loading` (replacing one it has) and writes the result to `output_path`,
/// in the same folder (the hull file is named relative to it); it may be the same file. Every
/// other line and comment is kept. Written to a temporary file, loaded back to check it, then
/// renamed. Throws sas::InputError naming the file on an unknown loading, another folder, a file
/// that cannot be read or written, or a result that does not load.
void write_measured_roll_damping(const std::string& vessel_path, const std::string& loading,
                                 const hull::MeasuredRollDamping& damping,
                                 const std::string& output_path);

}  // namespace sas::io
