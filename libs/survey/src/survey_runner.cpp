#include "sas/survey/survey_runner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "sas/core/check.h"
#include "sas/core/units.h"
#include "sas/survey/pressure_model_cache.h"
#include "sas/survey/simulate_case.h"

namespace sas::survey {

namespace {

void check_speeds(const CaseContext& context, const SurveySpec& spec, const std::string& command) {
  const std::vector<double>& speeds = context.db->grid.speeds;
  SAS_THROW_UNLESS(!speeds.empty(), command, ": the hydrodynamic database has no speeds");
  for (double speed_kn : spec.speed_kn) {
    const double speed = kn_to_m_s(speed_kn);
    SAS_THROW_UNLESS(speed <= speeds.back() * (1.0 + 1e-9) + 1e-9 &&
                         speed >= speeds.front() * (1.0 - 1e-9) - 1e-9,
                     command, ": --speed-kn ", speed_kn, " is outside the database's speed range ",
                     m_s_to_kn(speeds.front()), "-", m_s_to_kn(speeds.back()), " kn");
  }
}

}  // namespace

void check_survey(const CaseContext& context, const SurveySpec& spec, const std::string& command) {
  spec.validate(command);
  check_speeds(context, spec, command);
}

std::vector<std::size_t> pending_runs(std::size_t run_count, std::span<const std::size_t> done) {
  std::vector<bool> finished(run_count, false);
  for (std::size_t index : done)
    if (index < run_count) finished[index] = true;
  std::vector<std::size_t> pending;
  for (std::size_t index = 0; index < run_count; ++index)
    if (!finished[index]) pending.push_back(index);
  return pending;
}

RunRecord run_one(const CaseContext& context, const SurveySpec& spec, const RunCase& run,
                  const std::vector<SurveySeaState>& states,
                  const motion::SimulationOptions& simulation, PressureModelCache& pressure) {
  const hull::Vessel& vessel = *context.vessel;
  const SurveySeaState& state = states[run.sea_state];
  const double heading = deg_to_rad(run.heading_deg);
  const double speed = kn_to_m_s(run.speed_kn);
  RunRecord record;
  record.run = run;
  std::vector<waves::WaveComponent> components;
  if (state.regular) {
    components = wave_components(vessel, *state.regular, heading);
    record.wave_frequency_rad_s = components.front().omega;
    record.lambda_over_lpp = state.regular->lambda_over_lpp;
    record.wave_amplitude_m = components.front().amplitude;
  } else {
    components = wave_components(vessel, *state.irregular, heading, run.seed, run.realisation);
    const double omega_peak = make_spectrum(*state.irregular)->peak_frequency();
    record.wave_frequency_rad_s = omega_peak;
    record.lambda_over_lpp =
        2.0 * kPi * vessel.water.gravity / (omega_peak * omega_peak) / vessel.particulars.lpp;
    record.wave_amplitude_m = 0.5 * state.irregular->hs_m;
  }
  const PressureModelCache::Model shared =
      pressure.get({run.sea_state, run.heading_index, run.realisation},
                   [&] { return case_pressure_model(context, components, spec.settings); });
  CaseOutcome outcome =
      simulate_case(context, components, heading, speed, spec.settings, simulation, shared);
  // A diverged run again at a quarter of the step (the same waves and seed: deterministic).
  CaseSettings finer = spec.settings;
  for (int retry = 0; retry < spec.settings.integration.diverged_retries &&
                      outcome.run.terminal == motion::TerminalState::kDiverged;
       ++retry) {
    finer.integration.time_step /= 4.0;
    motion::SimulationOptions options = simulation;
    options.time_step = finer.integration.time_step;
    options.validate();
    outcome = simulate_case(context, components, heading, speed, finer, options, shared);
  }
  const motion::RollSummary& summary = outcome.run.summary;
  record.max_roll_deg = rad_to_deg(summary.max_roll);
  record.significant_roll_deg = rad_to_deg(summary.significant_roll);
  record.first_exceedance_s = summary.exceedances.front().first_exceeded;
  record.vcg_m = context.loading->mass.centre_of_gravity.z();
  record.damping_coefficient_N_m_s = outcome.equivalent_linear_damping;
  record.phi_used_deg = rad_to_deg(outcome.amplitude_used);
  record.terminal = outcome.run.terminal;
  if (outcome.iteration) {
    record.damping_tries = outcome.iteration->tries;
    record.damping_converged = outcome.iteration->converged();
  }
  return record;
}

SurveyRunSummary run_survey(const CaseContext& context, const SurveySpec& spec,
                            std::span<const std::size_t> indices, const SurveyRunOptions& options,
                            const RunCallback& on_finished, const std::string& command) {
  check_survey(context, spec, command);
  const std::size_t run_count = spec.run_count();
  for (std::size_t index : indices)
    SAS_THROW_UNLESS(index < run_count, command, ": run index ", index, " is beyond the ",
                     run_count, " runs of the survey");
  const std::vector<SurveySeaState> states = sea_states(spec);
  motion::SimulationOptions simulation = simulation_options(context, spec.settings.integration);
  simulation.record_loads = false;  // the report and the polar read the roll only
  simulation.validate();

  unsigned threads = options.threads != 0 ? options.threads : std::thread::hardware_concurrency();
  threads = static_cast<unsigned>(
      std::clamp<std::size_t>(std::min<std::size_t>(threads, indices.size()), 1, 4096));
  // The workers take neighbouring indices: their keys are among the last threads + 1 headings' (or
  // speeds') realisations.
  PressureModelCache pressure((threads + 1) * spec.realisation_count());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex report_mutex;  // serialises the callback and guards `summary` and `error`
  SurveyRunSummary summary;
  std::exception_ptr error;
  const auto work = [&] {
    while (!options.stop.stop_requested() && !failed.load()) {
      const std::size_t slot = next.fetch_add(1);
      if (slot >= indices.size()) return;
      try {
        const RunRecord record =
            run_one(context, spec, run_case(spec, indices[slot]), states, simulation, pressure);
        const std::lock_guard lock(report_mutex);
        ++summary.completed;
        if (on_finished) on_finished(record);
      } catch (...) {
        const std::lock_guard lock(report_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
  }  // joined here
  if (error) std::rethrow_exception(error);
  summary.stopped = summary.completed < indices.size();
  return summary;
}

}  // namespace sas::survey
