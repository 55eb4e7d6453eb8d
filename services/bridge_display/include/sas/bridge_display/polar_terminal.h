// The polar lookup drawn in a terminal: one row per speed (fastest at the top), one column per
// true heading (headings binned into columns when the grid is wider than the terminal, each
// column showing its worst cell). Characters say what colours repeat, so the grid reads without
// colour too:
//   ' ' no data   '.' max roll below half the threshold   'o' below the threshold
//   '#' at or above the threshold   'X' not recommended   '@' the ship's heading and speed
// With colour, cells get ANSI backgrounds (green, yellow, red) and the ship's cell is inverse.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sas/roll_advisor/outputs.h"

namespace sas::bridge_display {

struct PolarTerminalOptions {
  int max_columns = 72;                    ///< heading columns available (>= 1); labels take 9 more
  bool colour = false;                     ///< ANSI background colours
  std::optional<double> ship_heading_rad;  ///< true heading to mark
  std::optional<double> ship_speed_m_s;    ///< through water
};

/// The character of one cell (before the ship's mark), as in the legend above.
char polar_cell_char(const roll_advisor::PolarCell& cell, double roll_threshold_rad);

/// The grid's lines: a title, one line per speed, a heading axis, the legend. A lookup with no
/// headings or speeds gives one line saying so.
std::vector<std::string> polar_terminal_lines(const roll_advisor::PolarLookup& polar,
                                              const PolarTerminalOptions& options);

}  // namespace sas::bridge_display
