// Runs the runs of a survey on a pool of worker threads (std::jthread), every core by default.
// Each worker takes the next pending run, simulates it (simulate_case.h) against the shared,
// immutable context and reports the record through the callback; the callback is called from
// the workers but never by two at once, so it may write a file or draw a progress bar without
// its own lock. Records arrive in the order runs finish, not in index order; each record
// depends only on its run, so any number of threads gives bit-identical records.
//
// STOPPING: the stop token is checked before each run: a stop lets the runs in progress finish
// (and be reported), starts no more, and returns. The first exception a run throws stops the
// pool the same way and is rethrown once every worker has ended.
#pragma once

#include <functional>
#include <span>
#include <stop_token>
#include <vector>

#include "sas/survey/case_context.h"
#include "sas/survey/run_record.h"
#include "sas/survey/survey_spec.h"

namespace sas::survey {

struct SurveyRunOptions {
  unsigned threads = 0;  ///< workers; 0: std::thread::hardware_concurrency()
  std::stop_token stop;  ///< checked between runs
};

using RunCallback = std::function<void(const RunRecord&)>;

struct SurveyRunSummary {
  std::size_t completed = 0;  ///< runs reported
  bool stopped = false;       ///< the stop token ended it before every run was done
};

/// The indices of `run_count` runs not in `done` (in any order, repeats allowed), increasing.
std::vector<std::size_t> pending_runs(std::size_t run_count, std::span<const std::size_t> done);

/// Checks the spec, and every speed against the database's range: throws sas::InputError
/// starting with `command` and naming the flag. run_survey does it first; a caller may do it
/// before it creates any file.
void check_survey(const CaseContext& context, const SurveySpec& spec, const std::string& command);

/// Runs `indices` (each < spec.run_count()) of `spec`, after check_survey.
SurveyRunSummary run_survey(const CaseContext& context, const SurveySpec& spec,
                            std::span<const std::size_t> indices, const SurveyRunOptions& options,
                            const RunCallback& on_finished, const std::string& command = "survey");

/// The record of one run of `spec` (what each worker does); a diverged run is retried at a
/// quarter of the step up to spec.settings.integration.diverged_retries times.
RunRecord run_one(const CaseContext& context, const SurveySpec& spec, const RunCase& run,
                  const std::vector<SurveySeaState>& states,
                  const motion::SimulationOptions& simulation);

}  // namespace sas::survey
