// Keeps the roll advisor's durable state (durable_state.h) on disk while the service runs and
// brings it back at start. It sits in front of the service's alert sink (every alert passes
// through to the sink and is remembered while not normal) and runs a writer thread that every
// `min_write_interval_s` takes the advisor's latest valid inputs and writes the file when an
// input or an alert changed since the last write: at most one write per interval, at most one
// interval late. stop() writes a last time. A killed service loses at most one interval.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "sas/roll_advisor/durable_state.h"
#include "sas/roll_advisor/risk_evaluator.h"

namespace sas::roll_advisor {

class RollAdvisor;

/// What restore_and_start found.
struct RestoreReport {
  bool found = false;       // a state file existed
  std::string error;        // why it was not used ("" = read fine); the file is kept as .corrupt
  int inputs_restored = 0;  // inputs still fresh by their staleness limits
  int inputs_stale = 0;     // inputs in the file but too old (not restored)
  int alerts_restored = 0;
};

class DurableStateRecorder final : public AlertSink {
 public:
  /// `downstream` (the DDS alert writer) must outlive the recorder. Throws sas::InputError on an
  /// interval outside 0.1..3600 s.
  DurableStateRecorder(std::filesystem::path file, double min_write_interval_s,
                       AlertSink& downstream);
  ~DurableStateRecorder() override;
  DurableStateRecorder(const DurableStateRecorder&) = delete;
  DurableStateRecorder& operator=(const DurableStateRecorder&) = delete;

  /// Before advisor.start(): reads the file (an unreadable one is logged, renamed to FILE.corrupt
  /// and ignored), restores its fresh inputs and its alerts into `advisor`, then starts the
  /// writer thread on `advisor`'s inputs. `advisor` must outlive stop().
  RestoreReport restore_and_start(RollAdvisor& advisor);
  /// Stops the writer and writes the current state a last time. Idempotent.
  void stop();

  void publish(const Alert& alert) override;

  std::uint64_t writes() const;
  std::uint64_t write_failures() const;

 private:
  void writer_loop(std::stop_token stop);
  void write_if_changed();

  std::filesystem::path file_;
  double min_write_interval_s_;
  AlertSink& downstream_;
  RollAdvisor* advisor_ = nullptr;

  mutable std::mutex mutex_;
  std::condition_variable_any wake_;
  std::vector<Alert> alerts_;  // not normal, in the order first raised
  bool alerts_changed_ = false;
  TimeNs written_nav_ns_ = -1, written_spectrum_ns_ = -1, written_loading_ns_ = -1;
  std::optional<AlertLogicState> written_logic_;  // the alert logic as last written
  std::uint64_t written_evaluation_ids_ = 0, written_assessment_ids_ = 0;  // reserved, written
  std::uint64_t writes_ = 0, failures_ = 0, consecutive_failures_ = 0;
  std::mutex write_mutex_;  // one writer of the file at a time (thread and stop())
  std::jthread writer_;
};

}  // namespace sas::roll_advisor
