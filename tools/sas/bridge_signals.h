// SIGINT and SIGTERM as a stop request for the DDS tools (`sas bridge`, `sas hil`): the handler
// only sets a flag that the tool's loop polls, so the tool leaves DDS and the terminal cleanly.
#pragma once

namespace sas::cli {

/// Installs the handlers for the lifetime of the object and restores the previous ones after.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  /// True once SIGINT or SIGTERM arrived.
  static bool requested();
};

}  // namespace sas::cli
