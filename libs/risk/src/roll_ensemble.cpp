#include "sas/risk/roll_ensemble.h"

#include <algorithm>
#include <cmath>

#include "sas/core/check.h"
#include "sas/core/units.h"
#include "sas/motion/ship_model_builder.h"
#include "sas/motion/simulation.h"
#include "sas/motion/vessel_roll_damping.h"
#include "sas/waves/directional_spectrum.h"
#include "sas/waves/dispersion.h"
#include "sas/waves/random_stream.h"
#include "sas/waves/short_crested_realisation.h"
#include "sas/waves/wave_components.h"
#include "sas/waves/wave_field.h"

namespace sas::risk {

struct PreparedEnsemble {
  const AssessedShip* ship = nullptr;
  AssessedCondition condition;
  EnsembleSettings settings;
  std::uint64_t seed = 0;
  std::shared_ptr<const waves::WaveSpectrum> spectrum;
  std::optional<waves::DirectionalSpectrum> directional;  // short-crested seas only
  motion::RollViscousDamping viscous;
};

void EnsembleSettings::validate() const {
  SAS_THROW_UNLESS(std::isfinite(horizon) && horizon > 0.0,
                   "roll ensemble: horizon must be > 0 s, got ", horizon);
  SAS_THROW_UNLESS(std::isfinite(time_step) && time_step > 0.0 && time_step <= horizon,
                   "roll ensemble: time_step must be within (0, horizon] s, got ", time_step);
  SAS_THROW_UNLESS(members >= 1 && members <= 10000,
                   "roll ensemble: members must be within 1..10000, got ", members);
  SAS_THROW_UNLESS(!thresholds.empty(), "roll ensemble: thresholds must not be empty");
  for (std::size_t i = 0; i < thresholds.size(); ++i) {
    SAS_THROW_UNLESS(std::isfinite(thresholds[i]) && thresholds[i] > 0.0 &&
                         (i == 0 || thresholds[i] > thresholds[i - 1]),
                     "roll ensemble: thresholds must be > 0 rad and increasing, got ",
                     thresholds[i], " at index ", i);
  }
  SAS_THROW_UNLESS(wave_components >= 1 && wave_components <= 1000,
                   "roll ensemble: wave_components must be within 1..1000, got ", wave_components);
  SAS_THROW_UNLESS(std::isfinite(initial_roll) && std::abs(initial_roll) < 0.5,
                   "roll ensemble: initial_roll must be within (-0.5, 0.5) rad, got ",
                   initial_roll);
  SAS_THROW_UNLESS(std::isfinite(damping_amplitude) && damping_amplitude > 0.0,
                   "roll ensemble: damping_amplitude must be > 0 rad, got ", damping_amplitude);
  SAS_THROW_UNLESS(std::isfinite(ramp_duration) && ramp_duration >= 0.0 && ramp_duration < horizon,
                   "roll ensemble: ramp_duration must be within [0, horizon) s, got ",
                   ramp_duration);
  SAS_THROW_UNLESS(std::isfinite(smith_table_heel_step) && smith_table_heel_step > 0.0 &&
                       smith_table_heel_step <= 0.2,
                   "roll ensemble: smith_table_heel_step must be within (0, 0.2] rad, got ",
                   smith_table_heel_step);
}

namespace {

// A value rounded to `resolution` as 64 bits for the hash (two's complement of the rounded
// integer, so -0.0 and 0.0 agree).
std::uint64_t quantised(double value, double resolution) {
  return static_cast<std::uint64_t>(std::llround(value / resolution));
}

std::uint64_t mix(std::uint64_t hash, std::uint64_t value) {
  return waves::splitmix64(hash ^ waves::splitmix64(value));
}

constexpr int kDirectionBins = 72;  // 5 deg, for the short-crested realisation
constexpr int kFrequencyBins = 90;  // over the realisation band
constexpr double kOmegaMin = 0.2;   // the band of waves::RealisationOptions [rad/s]
constexpr double kOmegaMax = 2.0;

waves::DirectionalSpectrum directional_spectrum(const waves::WaveSpectrum& spectrum,
                                                const MeasuredSea& sea) {
  std::vector<double> omega, directions;
  const double d_omega = (kOmegaMax - kOmegaMin) / kFrequencyBins;
  for (int i = 0; i < kFrequencyBins; ++i) omega.push_back(kOmegaMin + (i + 0.5) * d_omega);
  for (int j = 0; j < kDirectionBins; ++j) directions.push_back(2.0 * kPi * j / kDirectionBins);
  const waves::Spreading spreading = waves::Spreading::cos_2s_from_spread(
      *sea.spreading_sigma, wrap_to_two_pi(sea.direction_from));
  return waves::DirectionalSpectrum::from_parametric(spectrum, spreading, std::move(omega),
                                                     std::move(directions));
}

MemberOutcome outcome_of(motion::TerminalState state) {
  switch (state) {
    case motion::TerminalState::kCapsized:
      return MemberOutcome::kCapsized;
    case motion::TerminalState::kDiverged:
      return MemberOutcome::kDiverged;
    case motion::TerminalState::kCompleted:
    case motion::TerminalState::kCancelled:  // (a cancelled member gives no result at all)
      break;
  }
  return MemberOutcome::kCompleted;
}

}  // namespace

std::uint64_t sea_realisation_seed(const MeasuredSea& sea, std::uint64_t base_seed) {
  constexpr double kAngle = 1e-4 * kPi / 180.0;
  std::uint64_t h = waves::splitmix64(base_seed);
  h = mix(h, static_cast<std::uint64_t>(sea.shape));
  h = mix(h, quantised(sea.hs, 1e-3));
  h = mix(h, sea.tp ? quantised(*sea.tp, 1e-3) : ~quantised(*sea.tz, 1e-3));
  h = mix(h, quantised(sea.gamma, 1e-4));
  h = mix(h, quantised(wrap_to_two_pi(sea.direction_from), kAngle));
  h = mix(h, sea.spreading_sigma ? quantised(*sea.spreading_sigma, kAngle) : ~std::uint64_t{0});
  return h;
}

EnsembleJob::EnsembleJob(std::shared_ptr<const PreparedEnsemble> ensemble, std::size_t member_index)
    : ensemble_(std::move(ensemble)), member_index_(member_index) {
  SAS_DEMAND(ensemble_ != nullptr);
}

std::optional<MemberResult> EnsembleJob::run(std::stop_token stop) const {
  if (stop.stop_requested()) return std::nullopt;
  const PreparedEnsemble& e = *ensemble_;
  const AssessedShip& ship = *e.ship;
  const hull::Vessel& vessel = ship.vessel();
  const EnsembleSettings& s = e.settings;

  // This member's sea.
  waves::RealisationOptions band;
  band.components = s.wave_components;
  band.omega_min = kOmegaMin;
  band.omega_max = kOmegaMax;
  const std::vector<waves::WaveComponent> components =
      e.directional
          ? waves::realise_short_crested(*e.directional, e.seed, member_index_, band, vessel.water)
          : waves::realise_long_crested(*e.spectrum, e.condition.sea.direction_from, e.seed,
                                        member_index_, band, vessel.water);
  const waves::ShipTrack track{e.condition.track.heading, e.condition.track.speed};
  const waves::WaveField sea(components, track, vessel.water);

  motion::ShipModelOptions model_options;
  model_options.viscous = e.viscous;
  model_options.ramp_duration = s.ramp_duration;
  model_options.pressure.table_heel_step = s.smith_table_heel_step;
  if (s.share_smith_tables && !e.directional) {
    // Every component of a long-crested sea meets the ship at the same relative heading.
    const double mu = motion::encountered_components(sea).front().heading;
    model_options.smith_wavenumber_table = ship.smith_wavenumber_table(
        std::sin(mu), waves::wave_number(kOmegaMin, vessel.water.gravity),
        waves::wave_number(kOmegaMax, vessel.water.gravity), model_options.pressure);
  }
  // A main component met at (almost) zero encounter frequency gives no radiation frequency:
  // take the coefficients at the natural roll frequency then (as sas simulate does).
  std::size_t strongest = 0;
  for (std::size_t n = 0; n < components.size(); ++n)
    if (components[n].amplitude > components[strongest].amplitude) strongest = n;
  if (std::abs(sea.encounter_frequency(strongest)) <= 1e-3)
    model_options.radiation_omega_e = ship.natural_roll_frequency();
  const motion::ShipModel model = motion::build_ship_model(
      vessel, ship.loading(), ship.config(), ship.database(), sea, track, model_options);

  if (stop.stop_requested()) return std::nullopt;  // the model took most of the time

  motion::SimulationOptions run;
  run.duration = s.horizon;
  run.time_step = s.time_step;
  run.output_interval = s.time_step;  // every step: the maximum is not missed between samples
  run.initial_position = motion::equilibrium_position(ship.loading());
  if (const std::optional<MeasuredRoll>& measured = e.condition.measured_roll) {
    // Box-Muller on the member's own stream (not the waves'): two independent normals.
    waves::RandomStream stream(waves::splitmix64(e.seed ^ 0x6d656173757265ULL), member_index_);
    const double radius = std::sqrt(-2.0 * std::log(1.0 - stream.uniform()));
    const double angle = 2.0 * kPi * stream.uniform();
    run.initial_position[3] += measured->angle + measured->angle_sigma * radius * std::cos(angle);
    run.initial_velocity[3] = measured->rate + measured->rate_sigma * radius * std::sin(angle);
  } else {
    run.initial_position[3] += s.initial_roll;
  }
  run.capsize_roll = ship.capsize_roll();
  run.thresholds.angles = s.thresholds;
  run.record_loads = false;  // the statistics read the roll only
  run.stop = stop;           // a superseded evaluation stops inside the run
  const motion::SimulationResult r = motion::simulate(model, run);
  if (r.terminal == motion::TerminalState::kCancelled) return std::nullopt;

  MemberResult m;
  m.member_index = member_index_;
  m.outcome = outcome_of(r.terminal);
  m.max_roll = r.summary.max_roll;
  m.significant_roll = r.summary.significant_roll;
  for (const motion::ThresholdExceedance& x : r.summary.exceedances)
    m.first_exceedance.push_back(x.first_exceeded);
  return m;
}

std::vector<EnsembleJob> plan_ensemble(const AssessedShip& ship, const AssessedCondition& condition,
                                       const EnsembleSettings& settings) {
  validate(condition.sea);
  validate(condition.track);
  if (condition.measured_roll) validate(*condition.measured_roll);
  settings.validate();
  const double speed = condition.track.speed;
  SAS_THROW_UNLESS(speed >= ship.min_speed() - 1e-9 && speed <= ship.max_speed() + 1e-9,
                   "roll risk: track.speed ", speed, " m/s (", m_s_to_kn(speed),
                   " kn) is outside the database's speed range ", ship.min_speed(), "..",
                   ship.max_speed(), " m/s");
  auto prepared = std::make_shared<PreparedEnsemble>();
  prepared->ship = &ship;
  prepared->condition = condition;
  prepared->settings = settings;
  prepared->seed = sea_realisation_seed(condition.sea, settings.base_seed);
  prepared->spectrum = make_spectrum(condition.sea);
  if (condition.sea.spreading_sigma)
    prepared->directional.emplace(directional_spectrum(*prepared->spectrum, condition.sea));
  motion::RollDampingRequest request;
  request.roll_frequency = ship.natural_roll_frequency();
  request.roll_amplitude = settings.damping_amplitude;
  request.speed = speed;
  prepared->viscous = motion::vessel_roll_damping(ship.vessel(), ship.loading(), request).damping;

  std::shared_ptr<const PreparedEnsemble> shared = std::move(prepared);
  std::vector<EnsembleJob> jobs;
  jobs.reserve(settings.members);
  for (std::size_t i = 0; i < settings.members; ++i) jobs.emplace_back(shared, i);
  return jobs;
}

RollRisk collect_ensemble(const AssessedCondition& condition, const EnsembleSettings& settings,
                          std::vector<MemberResult> members) {
  std::sort(members.begin(), members.end(), [](const MemberResult& a, const MemberResult& b) {
    return a.member_index < b.member_index;
  });
  RollRisk risk;
  risk.condition = condition;
  risk.members_planned = settings.members;
  risk.members_run = members.size();
  risk.complete = members.size() == settings.members;
  risk.from_measured_roll = condition.measured_roll.has_value();
  risk.statistics = summarise_ensemble(members, settings.thresholds);
  risk.members = std::move(members);
  return risk;
}

RollRisk run_ensemble(const AssessedShip& ship, const AssessedCondition& condition,
                      const EnsembleSettings& settings, std::stop_token stop) {
  std::vector<MemberResult> members;
  for (const EnsembleJob& job : plan_ensemble(ship, condition, settings)) {
    std::optional<MemberResult> m = job.run(stop);
    if (!m) break;
    members.push_back(std::move(*m));
  }
  return collect_ensemble(condition, settings, std::move(members));
}

}  // namespace sas::risk
