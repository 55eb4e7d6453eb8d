// The full-screen bridge display as text: service health, the active alerts (the selected one
// marked '>'), the risk figures and advice, the polar grid and the keys. Pure: the caller
// writes the lines to the terminal (ANSI colours only when `colour`).
#pragma once

#include <string>
#include <vector>

#include "sas/bridge_display/bridge_state.h"

namespace sas::bridge_display {

struct ScreenOptions {
  int width = 100;      ///< terminal columns (>= 40)
  int height = 40;      ///< terminal rows (>= 5): lines beyond are dropped, keys line kept
  bool colour = false;  ///< ANSI colours (priority colours, polar cells)
  TimeNs now_ns = 0;    ///< wall time for the header, UTC
  std::string status;   ///< last action, e.g. "acknowledge sent for 3001.1"
};

/// One string per screen line, each at most `width` visible characters.
std::vector<std::string> screen_lines(const BridgeState& state, const ScreenOptions& options);

}  // namespace sas::bridge_display
