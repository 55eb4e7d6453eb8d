// The flags of `sas survey`: those of `sas simulate`, where the sea, heading and speed take
// ranges START:END:STEP (either order) or single values, plus the survey's own. Shared by the
// local survey and the cluster mode, which stores the flags in its manifest and parses them again
// on every node.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "hull_context.h"
#include "radiation_flags.h"
#include "sas/survey/survey_spec.h"

namespace sas::cli {

struct SurveyOptions {
  HullOptions hull;
  std::string db;
  std::string lambda_over_lpp, height;  // ranges
  std::string spectrum;
  std::string hs, tz, tp, gamma = "3.3";  // ranges
  int components = 41;
  int realisations = 1;
  std::uint64_t seed = 1;
  std::string heading = "180", speed_kn = "0";  // ranges
  double duration_s = 1200.0;
  double dt_s = 0.25;
  double output_interval_s = 0.5;
  double initial_roll_deg = 2.0;
  double threshold_deg = 25.0;
  int retry_diverged = 0;
  std::string roll_damping = "ikeda";
  double damping_amplitude_deg = 10.0;
  std::string damping_form = "linear-quadratic";
  double damping_multiplier = 1.0;
  bool iterate_damping = false;
  double damping_precision_deg = 0.5;
  int damping_max_tries = 10;
  std::string damping_table;
  bool cummins = false;
  RadiationFlags radiation;
  bool heeled_coefficients = false;
  bool instantaneous_coefficients = false;
  bool linear_fk = false;
  bool no_tank = false;
  bool no_fins = false;
  unsigned threads = 0;
  std::string out;
  bool resume = false;
  bool force = false;
  bool json = false;
};

/// Adds the options above (those that describe the survey and its output) to `command`.
void add_survey_options(CLI::App& command, SurveyOptions& options);

/// The survey the flags describe, with each axis sorted and without repeats (so either order of
/// a range gives the same runs). Throws sas::InputError naming the flag on a malformed range or
/// a bad survey (survey_spec.h), before anything is loaded or run.
survey::SurveySpec survey_spec(const SurveyOptions& options);

}  // namespace sas::cli
