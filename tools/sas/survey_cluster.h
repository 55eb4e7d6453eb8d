// The survey's cluster mode: a manifest splits a survey into chunks that nodes run independently
// (a Slurm job array, a Kubernetes Indexed Job) and a merge joins them into the report.csv and
// polar.pb the local run gives.
//
//   sas survey <survey flags> --out DIR --write-manifest M.json --chunks N
//   sas survey --manifest M.json --index i      (i in 0..N-1; default $SLURM_ARRAY_TASK_ID or
//                                                $JOB_COMPLETION_INDEX)
//   sas survey merge --manifest M.json [--out DIR]
//
// The manifest (JSON, schema "sas.survey.manifest.v1") holds the survey's flags with their paths
// made absolute, the run count and the chunk count. Chunk i holds the runs whose index is i
// modulo N (interleaved, so that slow and fast parts of the grid spread over the chunks). Its
// rows go to DIR/chunks/chunk_<i>.csv.partial and the file is renamed to chunk_<i>.csv when the
// chunk is complete: running a finished chunk again does nothing, and a chunk cut off (a
// preempted or cancelled job) continues where it stopped. Seeds derive from the runs, so a chunk
// gives the rows the local run would.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "survey_options.h"
#include "survey_report.h"

namespace sas::cli {

struct ClusterOptions {
  std::string write_manifest;
  int chunks = 0;
  std::string manifest;
  std::optional<long long> index;
  std::string merge_manifest;
  std::string merge_out;
  bool merge_json = false;
};

/// Adds --write-manifest, --chunks, --manifest and --index to `survey`, and its `merge`
/// subcommand (returned).
CLI::App* add_cluster_options(CLI::App& survey, ClusterOptions& options);

/// Writes the manifest of the survey `survey_options` describe (checked, not run).
void write_manifest(const SurveyOptions& survey_options, const ClusterOptions& options);

/// Runs one chunk of a manifest; `survey_options.threads` applies.
void run_chunk(const SurveyOptions& survey_options, const ClusterOptions& options);

/// Merges every chunk of a manifest into report.csv and polar.pb.
void merge_chunks(const ClusterOptions& options);

/// Writes the manifest of the survey `survey_options` describe, whose flags (after "survey") are
/// `survey_flags`, split into `chunks` (>= 1; at most one per run) chunks. Returns the chunk
/// count. Throws sas::InputError as the survey would (checked against the vessel and database).
std::size_t write_survey_manifest(const SurveyOptions& survey_options,
                                  const std::vector<std::string>& survey_flags, int chunks,
                                  const std::string& manifest_path);

/// Every run of a manifest's finished chunks, checked, in index order.
struct MergedSurvey {
  SurveyOptions options;
  survey::SurveySpec spec;
  std::vector<ReportRow> rows;
  std::string out;
  std::size_t chunks = 0;
};
/// Throws sas::InputError naming the chunks not finished and a chunk of another survey.
MergedSurvey merged_survey(const std::string& manifest_path);

/// Whether each chunk of a manifest is finished (its chunk_<i>.csv exists).
std::vector<bool> finished_chunks(const std::string& manifest_path);

/// The task index a scheduler gives: $SLURM_ARRAY_TASK_ID (Slurm job array), else
/// $JOB_COMPLETION_INDEX (Kubernetes Indexed Job); -1 when neither is set.
long long scheduler_task_index();

}  // namespace sas::cli
