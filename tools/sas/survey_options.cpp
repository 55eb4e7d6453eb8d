#include "survey_options.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "sas/core/check.h"
#include "sas/core/units.h"
#include "survey_report.h"
#include "value_range.h"

namespace sas::cli {

namespace survey_options {

// Sorted, without repeats: the survey is the same whichever way a range was written.
std::vector<double> axis(const std::string& text, const std::string& flag) {
  SAS_THROW_UNLESS(!text.empty(), "survey: ", flag, " is empty");
  std::vector<double> values = parse_range(text, "survey: " + flag);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end(),
                           [](double a, double b) { return std::abs(a - b) <= 1e-9; }),
               values.end());
  return values;
}

// A table of first guesses from an earlier survey's report: its headings, speeds and rolls.
std::shared_ptr<const damping::DampingTable> damping_table(const std::string& path) {
  auto table = std::make_shared<damping::DampingTable>();
  for (const ReportRow& row : read_report(path, false))
    if (std::isfinite(row.max_roll_deg))
      table->add(
          {deg_to_rad(row.heading_deg), kn_to_m_s(row.speed_kn), deg_to_rad(row.max_roll_deg)});
  SAS_THROW_UNLESS(table->size() > 0, "survey: --damping-table ", path, " holds no runs");
  return table;
}

}  // namespace survey_options

void add_survey_options(CLI::App& c, SurveyOptions& o) {
  // --loading is checked when the vessel is loaded: a cluster node takes it from the manifest.
  add_hull_options(c, o.hull, false);
  c.add_option("--db", o.db,
               "hydrodynamic database (sas hydro); default: the cache, as for sas simulate");
  c.add_option("--lambda-over-lpp", o.lambda_over_lpp,
               "regular waves: length over Lpp, START:END:STEP or a value");
  c.add_option("--height", o.height, "regular waves: height crest to trough [m], range or value");
  c.add_option("--spectrum", o.spectrum, "irregular seas: jonswap, ittc or pm")
      ->check(CLI::IsMember({"jonswap", "ittc", "pm"}));
  c.add_option("--hs", o.hs, "significant wave height [m], range or value");
  c.add_option("--tz", o.tz, "zero-crossing period Tm02 [s], range or value");
  c.add_option("--tp", o.tp, "peak period [s], range or value");
  c.add_option("--gamma", o.gamma, "JONSWAP peak enhancement, range or value (default 3.3)");
  c.add_option("--components", o.components, "wave components (default 41)");
  c.add_option("--realisations", o.realisations,
               "realisations per case, all run, the worst kept in the polar (default 1)");
  c.add_option("--seed", o.seed, "base seed the runs' seeds derive from (default 1)");
  c.add_option("--heading", o.heading,
               "relative wave headings [deg], 180 head seas, e.g. 0:180:2 (default 180)");
  c.add_option("--speed-kn", o.speed_kn, "ship speeds [kn], e.g. 0:15:0.75 (default 0)");
  c.add_option("--duration", o.duration_s, "simulated time per run [s] (default 1200)");
  c.add_option("--dt", o.dt_s, "RK4 time step [s] (default 0.25)");
  c.add_option("--output-interval", o.output_interval_s,
               "sampling of the roll record [s] (default 0.5)");
  c.add_option("--initial-roll", o.initial_roll_deg, "initial roll [deg] (default 2)");
  c.add_option("--threshold", o.threshold_deg,
               "roll for time_to_first_exceedance_s [deg] (default 25)");
  c.add_option("--retry-diverged", o.retry_diverged,
               "run a diverged run again at a quarter of the step, up to N times (default 0)");
  c.add_option("--roll-damping", o.roll_damping, "viscous roll damping: ikeda or none")
      ->check(CLI::IsMember({"ikeda", "none"}));
  c.add_option("--damping-amplitude", o.damping_amplitude_deg,
               "roll amplitude the Ikeda damping is evaluated at [deg] (default 10)");
  c.add_option("--damping-form", o.damping_form, "linear-quadratic or equivalent-linear")
      ->check(CLI::IsMember({"linear-quadratic", "equivalent-linear"}));
  c.add_option("--damping-multiplier", o.damping_multiplier,
               "factor on the viscous roll damping (default 1)");
  c.add_flag("--iterate-damping", o.iterate_damping,
             "iterate the Ikeda damping's amplitude until it agrees with the maximum roll");
  c.add_option("--damping-precision", o.damping_precision_deg,
               "agreement wanted by --iterate-damping [deg] (default 0.5)");
  c.add_option("--damping-max-tries", o.damping_max_tries,
               "simulations allowed to --iterate-damping (default 10)");
  c.add_option("--damping-table", o.damping_table,
               "report.csv of an earlier survey: each run's first guess for --iterate-damping is "
               "the maximum roll of its best match (nearest heading and speed)");
  c.add_flag("--heeled-coefficients", o.heeled_coefficients,
             "A and B follow the instantaneous roll between the database's heels");
  c.add_flag("--instantaneous-coefficients", o.instantaneous_coefficients,
             "A and B about the instantaneous surface (each station follows its immersion)");
  c.add_flag("--cummins", o.cummins, "radiation by the Cummins convolution");
  add_radiation_flags(c, o.radiation);
  c.add_flag("--linear-fk", o.linear_fk, "linear Froude-Krylov (calm upright hull)");
  c.add_flag("--no-tank", o.no_tank, "leave out the vessel's U-tube anti-roll tank");
  c.add_flag("--no-fins", o.no_fins, "leave out the vessel's fin stabilisers");
  c.add_option("--threads", o.threads, "worker threads (default: every core)");
  c.add_option("--out", o.out, "directory for report.csv and polar.pb");
  c.add_flag("--resume", o.resume, "continue the survey in --out, skipping the runs it holds");
  c.add_flag("--force", o.force,
             "run more than a million runs; overwrite a report in --out instead of resuming");
  c.add_flag("--json", o.json, "print one JSON object");
}

survey::SurveySpec survey_spec(const SurveyOptions& o) {
  using namespace survey_options;
  survey::SurveySpec spec;
  const bool regular = !o.lambda_over_lpp.empty() || !o.height.empty();
  const bool irregular = !o.spectrum.empty();
  SAS_THROW_UNLESS(!(regular && irregular),
                   "survey: give either regular waves "
                   "(--lambda-over-lpp, --height) or a spectrum "
                   "(--spectrum), not both");
  if (regular) {
    SAS_THROW_UNLESS(!o.lambda_over_lpp.empty() && !o.height.empty(),
                     "survey: regular waves need both --lambda-over-lpp and --height");
    spec.regular = survey::RegularAxes{axis(o.lambda_over_lpp, "--lambda-over-lpp"),
                                       axis(o.height, "--height")};
  } else if (irregular) {
    survey::IrregularAxes sea;
    sea.spectrum = o.spectrum;
    SAS_THROW_UNLESS(!o.hs.empty(), "survey: --spectrum needs --hs");
    sea.hs_m = axis(o.hs, "--hs");
    SAS_THROW_UNLESS(o.tz.empty() != o.tp.empty(), "survey: give exactly one of --tz and --tp");
    if (!o.tz.empty()) sea.tz_s = axis(o.tz, "--tz");
    if (!o.tp.empty()) sea.tp_s = axis(o.tp, "--tp");
    sea.gamma = axis(o.gamma, "--gamma");
    sea.components = o.components;
    sea.realisations = o.realisations;
    sea.seed = o.seed;
    spec.irregular = sea;
  }
  spec.heading_deg = axis(o.heading, "--heading");
  spec.speed_kn = axis(o.speed_kn, "--speed-kn");
  spec.force = o.force;

  survey::CaseSettings& s = spec.settings;
  s.model.linear_froude_krylov = o.linear_fk;
  s.model.cummins = o.cummins;
  apply_radiation_flags(o.radiation, s.model, "survey");
  s.model.heeled_coefficients = o.heeled_coefficients;
  s.model.instantaneous_coefficients = o.instantaneous_coefficients;
  s.model.u_tube_tank = !o.no_tank;
  s.model.fins = !o.no_fins;
  s.damping.model =
      o.roll_damping == "none" ? survey::ViscousDamping::kNone : survey::ViscousDamping::kIkeda;
  s.damping.amplitude = deg_to_rad(o.damping_amplitude_deg);
  s.damping.form = o.damping_form == "equivalent-linear"
                       ? motion::RollDampingForm::kEquivalentLinear
                       : motion::RollDampingForm::kLinearQuadratic;
  s.damping.multiplier = o.damping_multiplier;
  s.damping.iterate = o.iterate_damping;
  s.damping.precision = deg_to_rad(o.damping_precision_deg);
  s.damping.max_tries = o.damping_max_tries;
  s.integration.duration = o.duration_s;
  s.integration.time_step = o.dt_s;
  s.integration.output_interval = o.output_interval_s;
  s.integration.initial_roll = deg_to_rad(o.initial_roll_deg);
  s.integration.threshold = deg_to_rad(o.threshold_deg);
  s.integration.diverged_retries = o.retry_diverged;
  spec.validate("survey");
  if (!o.damping_table.empty()) {
    SAS_THROW_UNLESS(o.iterate_damping,
                     "survey: --damping-table seeds --iterate-damping; give both");
    s.damping.first_guesses = damping_table(o.damping_table);
  }
  return spec;
}

}  // namespace sas::cli
