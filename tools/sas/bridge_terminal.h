// The terminal of `sas bridge`: raw key input (no echo, no line buffering) on the alternate
// screen with the cursor hidden, restored on destruction; keys with a timeout; the size.
// Plain termios and ANSI escape sequences (no ncurses).
#pragma once

#include <termios.h>
#include <string>

namespace sas::cli {

enum class BridgeKey { kNone, kUp, kDown, kAcknowledge, kSilence, kExport, kQuit };

class RawTerminal {
 public:
  /// Throws sas::InputError when stdin or stdout is not a terminal (use --plain then).
  RawTerminal();
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;

  /// The next key within `timeout_ms`, kNone when none came.
  BridgeKey read_key(int timeout_ms);
  /// Columns and rows (80 x 24 when unknown).
  static void size(int& columns, int& rows);
  /// Replaces the screen's contents with `text` (lines separated by "\n").
  static void draw(const std::string& text);

 private:
  termios saved_{};
};

}  // namespace sas::cli
