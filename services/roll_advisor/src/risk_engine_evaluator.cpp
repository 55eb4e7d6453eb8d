#include "sas/roll_advisor/risk_engine_evaluator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "sas/core/check.h"
#include "sas/core/constants.h"
#include "sas/core/units.h"
#include "sas/risk/parametric_screening.h"

namespace sas::roll_advisor {

namespace {

risk::MeasuredSea measured_sea(const WaveSpectrum& spectrum) {
  const WavePartition* dominant = spectrum.dominant_partition();
  SAS_THROW_UNLESS(dominant != nullptr && dominant->hs_m > 0.0,
                   "roll risk: the spectrum has no parametric partition with energy (a binned-only "
                   "spectrum is not assessed yet)");
  risk::MeasuredSea sea;
  sea.shape = spectrum.type == SpectrumType::kBretschneider ? risk::SpectrumShape::kIttc
                                                            : risk::SpectrumShape::kJonswap;
  sea.hs = dominant->hs_m;
  sea.tp = dominant->tp_s;
  sea.gamma = spectrum.type == SpectrumType::kPiersonMoskowitz ? 1.0 : dominant->jonswap_gamma;
  sea.direction_from = dominant->mean_direction_from_rad;
  if (dominant->spreading_exponent > 0.0) {
    sea.spreading_sigma = std::sqrt(2.0 / (dominant->spreading_exponent + 1.0));
  }
  return sea;
}

// The service's risk of the current track from its ensemble and screening (no advice, no
// alternatives: the caller adds them).
RollRisk to_risk(const risk::AssessedShip& ship, const AssessedLoading& loading,
                 const EvaluationInputs& inputs, const risk::MeasuredSea& sea,
                 const risk::RollRisk& now, const risk::ParametricScreening& screening,
                 double horizon_s) {
  RollRisk out;
  out.from_measured_roll = now.from_measured_roll;
  out.condition.heading_rad = now.condition.track.heading;
  out.condition.speed_m_s = now.condition.track.speed;  // as assessed (clamped to the database)
  out.condition.loading_name = loading.name;
  // The stamp of the loading the ship was built for (a newer sample may have been refused or
  // be building): the service names it (0 is its own to fill: the inputs' in tests).
  if (loading.stamp_ns) out.loading_stamp_ns = *loading.stamp_ns;
  out.initial_loading_assessed = loading.stamp_ns && *loading.stamp_ns == 0;
  out.condition.gm_m = ship.loading().gm;  // the ship assessed (a new one may be building)
  out.condition.natural_roll_period_s = ship.natural_roll_period();
  out.condition.hs_m = inputs.spectrum.total_hs_m();
  out.condition.tp_s = sea.tp.value_or(kNaN);
  out.condition.wave_direction_from_rad = sea.direction_from;
  out.condition.relative_wave_heading_rad = risk::mean_relative_heading(now.condition);
  out.condition.encounter_period_s = kNaN;
  out.horizon_s = horizon_s;
  out.expected_max_roll_rad = now.statistics.expected_max_roll;
  out.p95_max_roll_rad = now.statistics.max_roll_p95;
  for (const risk::ThresholdRisk& threshold : now.statistics.thresholds) {
    out.exceedance.push_back({threshold.threshold, threshold.exceedance.fraction});
  }
  out.time_to_onset_s = now.statistics.time_to_onset.value_or(kNaN);
  out.screening =
      screening.parametric_roll_conditions ? Screening::kSusceptible : Screening::kClear;
  out.ensemble_size = static_cast<unsigned>(now.members_planned);
  return out;
}

AlternativeRisk alternative_risk(const risk::RollRisk& r) {
  AlternativeRisk out;
  out.heading_rad = r.condition.track.heading;
  out.speed_m_s = r.condition.track.speed;
  out.expected_max_roll_rad = r.statistics.expected_max_roll;
  out.p95_max_roll_rad = r.statistics.max_roll_p95;
  for (const risk::ThresholdRisk& threshold : r.statistics.thresholds) {
    out.exceedance_probability.push_back(threshold.exceedance.fraction);
  }
  return out;
}

std::string speed_caution(double reported, double assessed, const risk::AssessedShip& ship) {
  char text[160];
  std::snprintf(text, sizeof text,
                "speed %.1f kn outside the database's %.1f-%.1f kn: assessed at %.1f kn",
                m_s_to_kn(reported), m_s_to_kn(ship.min_speed()), m_s_to_kn(ship.max_speed()),
                m_s_to_kn(assessed));
  return text;
}

}  // namespace

void RiskEngineEvaluator::remember_speed_caution(std::string caution) const {
  const std::lock_guard lock(caution_mutex_);
  speed_caution_ = std::move(caution);
}

std::vector<risk::Alternative> RiskEngineEvaluator::live_alternatives(
    const risk::AssessedShip& ship, const risk::ScreeningWave& wave, const risk::MeasuredSea& sea,
    std::vector<risk::Alternative> around, unsigned limit, double damping_amplitude) const {
  // The screening first: a track it flags is never advised, so its ensemble would be spent
  // for nothing. Then the nearest first, as the advice prefers them: a farther track matters
  // only when every nearer one is unsafe or rolls more.
  std::vector<std::pair<double, risk::Alternative>> cleared;
  for (risk::Alternative& a : around) {
    if (risk::screen_parametric_roll(ship, wave, {sea, a.track}, damping_amplitude)
            .parametric_roll_conditions)
      continue;
    cleared.emplace_back(risk::change_cost(a, settings_.advice), std::move(a));
  }
  std::stable_sort(cleared.begin(), cleared.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  if (limit > 0 && cleared.size() > limit) cleared.resize(limit);
  std::vector<risk::Alternative> out;
  for (auto& [cost, a] : cleared) out.push_back(std::move(a));
  return out;
}

RiskEngineEvaluator::RiskEngineEvaluator(const risk::AssessedShip& ship, std::string loading_name,
                                         RiskEngineSettings settings)
    : ship_(&ship), loading_name_(std::move(loading_name)), settings_(std::move(settings)) {
  settings_.advice.validate();
}

RiskEngineEvaluator::RiskEngineEvaluator(ShipModelSource& source, RiskEngineSettings settings)
    : source_(&source), settings_(std::move(settings)) {
  settings_.advice.validate();
  source_->set_on_change([this] {
    std::lock_guard lock(ready_mutex_);
    if (ready_) ready_();
  });
}

RiskEngineEvaluator::~RiskEngineEvaluator() {
  if (source_ != nullptr) source_->set_on_change({});
}

EvaluatorStatus RiskEngineEvaluator::status() const {
  std::string caution;
  {
    const std::lock_guard lock(caution_mutex_);
    caution = speed_caution_;
  }
  if (source_ == nullptr) {
    EvaluatorStatus fixed;
    fixed.reason = caution;
    return fixed;
  }
  const ShipModelSource::Status model = source_->status();
  EvaluatorStatus out;
  out.ready = model.ready;
  out.failed = !model.ready && !model.failed.empty();  // the initial model could not be built
  std::string reason;
  const auto add = [&reason](const std::string& part) {
    if (part.empty()) return;
    if (!reason.empty()) reason += "; ";
    reason += part;
  };
  add(model.failed.empty() ? "" : "no ship model: " + model.failed);
  add(model.rejected);
  add(model.building);
  add(caution);
  out.reason = reason;
  return out;
}

void RiskEngineEvaluator::on_loading(const LoadingCondition& loading) {
  if (source_ != nullptr) source_->request(loading);
}

void RiskEngineEvaluator::set_ready_callback(std::function<void()> ready) {
  std::lock_guard lock(ready_mutex_);
  ready_ = std::move(ready);
}

void RiskEngineEvaluator::set_current_risk_callback(std::function<void(const RollRisk&)> current) {
  std::lock_guard lock(current_mutex_);
  current_ = std::move(current);
}

std::function<void(const RollRisk&)> RiskEngineEvaluator::current_risk_callback() const {
  std::lock_guard lock(current_mutex_);
  return current_;
}

void RiskEngineEvaluator::set_partial_risk_callback(std::function<void(const RollRisk&)> partial) {
  std::lock_guard lock(current_mutex_);
  partial_ = std::move(partial);
}

std::function<void(const RollRisk&)> RiskEngineEvaluator::partial_risk_callback() const {
  std::lock_guard lock(current_mutex_);
  return partial_;
}

std::optional<EvaluationResult> RiskEngineEvaluator::evaluate(const EvaluationInputs& inputs,
                                                              std::stop_token stop) {
  if (ship_ != nullptr) return evaluate_ship(*ship_, {loading_name_, std::nullopt}, inputs, stop);
  // The model is held for the whole evaluation: a rebuild meanwhile does not pull it away.
  const std::shared_ptr<const ShipModel> model = source_->current();
  if (!model) throw EvaluatorNotReady("no ship model yet: " + source_->status().building);
  // The initial model's request carries no sample (stamp 0): the configuration's loading.
  return evaluate_ship(*model->ship, {model->config.name, model->requested.stamp_ns}, inputs, stop);
}

std::optional<EvaluationResult> RiskEngineEvaluator::evaluate_ship(const risk::AssessedShip& ship,
                                                                   const AssessedLoading& loading,
                                                                   const EvaluationInputs& inputs,
                                                                   std::stop_token stop) const {
  const risk::MeasuredSea sea = measured_sea(inputs.spectrum);
  // A speed the navigation may report but the database does not reach (issue 25: 21 kn
  // against 20 kn) is assessed at the nearest speed it has, with a caution in health, rather
  // than failing every evaluation while it lasts; the risk names the speed assessed.
  const double speed = std::clamp(inputs.nav.speed_m_s(), ship.min_speed(), ship.max_speed());
  remember_speed_caution(speed == inputs.nav.speed_m_s()
                             ? std::string()
                             : speed_caution(inputs.nav.speed_m_s(), speed, ship));
  const risk::ShipTrackOverWater track{inputs.nav.heading_rad, speed};
  // The ship rolls as measured whichever course it then takes: every condition starts there.
  std::optional<risk::MeasuredRoll> measured;
  if (inputs.measured_roll)
    measured = risk::MeasuredRoll{inputs.measured_roll->angle_rad, inputs.measured_roll->rate_rad_s,
                                  inputs.measured_roll->angle_sigma_rad,
                                  inputs.measured_roll->rate_sigma_rad};
  const risk::AssessedCondition current{sea, track, measured};
  risk::EnsembleSettings ensemble = settings_.ensemble;
  ensemble.horizon = inputs.parameters.horizon_s;
  ensemble.members = inputs.parameters.ensemble_size;
  ensemble.thresholds = inputs.parameters.roll_thresholds_rad;

  // The current track first, then the alternatives (offsets around it, 0 included so that a
  // speed change alone or a heading change alone is a candidate).
  risk::AlternativeSettings around;
  around.heading_offsets_deg = {0.0};
  around.speed_offsets_kn = {0.0};
  for (double offset : inputs.parameters.alternative_heading_offsets_rad) {
    around.heading_offsets_deg.push_back(sas::rad_to_deg(offset));
  }
  for (double offset : inputs.parameters.alternative_speed_offsets_m_s) {
    around.speed_offsets_kn.push_back(sas::m_s_to_kn(offset));
  }
  const risk::ScreeningWave wave = risk::screening_wave(ship, sea);
  const std::vector<risk::Alternative> alternatives =
      live_alternatives(ship, wave, sea, risk::alternatives_around(ship, track, around),
                        inputs.parameters.live_alternatives, ensemble.damping_amplitude);
  std::vector<risk::AssessedCondition> conditions{current};
  for (const risk::Alternative& alternative : alternatives) {
    conditions.push_back({sea, alternative.track, measured});
  }

  // Every member of every condition is one job; a few threads take them in turn.
  struct Job {
    std::size_t condition;
    risk::EnsembleJob job;
  };
  std::vector<Job> jobs;
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    for (const risk::EnsembleJob& job : risk::plan_ensemble(ship, conditions[c], ensemble)) {
      jobs.push_back({c, job});
    }
  }
  std::vector<std::optional<risk::MemberResult>> results(jobs.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const risk::ParametricScreening screening =
      risk::screen_parametric_roll(ship, wave, current, ensemble.damping_amplitude);
  // The current track's members are the first jobs, so the workers finish them first; the one
  // that finishes the last of them hands the current risk on before the alternatives are done.
  const std::function<void(const RollRisk&)> on_current = current_risk_callback();
  const std::function<void(const RollRisk&)> on_partial = partial_risk_callback();
  // Members still running per condition: the worker that takes one to zero hands it on.
  std::vector<std::atomic<std::size_t>> running(conditions.size());
  for (const Job& job : jobs) ++running[job.condition];
  const auto finished = [&](std::size_t c) { return running[c].load() == 0; };
  const auto members_of = [&](std::size_t c) {
    std::vector<risk::MemberResult> members;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      if (jobs[i].condition == c && results[i]) members.push_back(*results[i]);
    }
    return members;
  };
  const auto early_risk = [&] {
    const risk::RollRisk now = risk::collect_ensemble(current, ensemble, members_of(0));
    RollRisk early = to_risk(ship, loading, inputs, sea, now, screening, ensemble.horizon);
    early.advice = AdviceStatus::kPending;
    early.alternatives_planned = static_cast<unsigned>(alternatives.size());
    return early;
  };
  // The stages handed on one at a time (the current one first, then each partial one with more
  // alternatives than the one before), so they are published in their order.
  std::mutex partial_mutex;
  std::size_t partial_published = 0;
  const auto hand_on_current = [&] {
    const std::lock_guard lock(partial_mutex);
    RollRisk early = early_risk();
    early.stage = RiskStage::kCurrentCondition;
    on_current(early);
  };
  const auto hand_on_partial = [&] {
    const std::lock_guard lock(partial_mutex);
    if (!finished(0)) return;  // the current track's risk comes first
    RollRisk partial = early_risk();
    partial.stage = RiskStage::kAlternativesPartial;
    for (std::size_t c = 1; c < conditions.size(); ++c) {
      if (!finished(c)) continue;
      partial.alternatives.push_back(
          alternative_risk(risk::collect_ensemble(conditions[c], ensemble, members_of(c))));
    }
    const std::size_t done = partial.alternatives.size();
    if (done <= partial_published || done == alternatives.size()) return;
    partial_published = done;
    partial.alternatives_evaluated = static_cast<unsigned>(done);
    on_partial(partial);
  };
  const auto work = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      if (stop.stop_requested()) return;
      try {
        results[i] = jobs[i].job.run(stop);
        if (!results[i] || stop.stop_requested()) continue;
        const std::size_t c = jobs[i].condition;
        if (--running[c] != 0) continue;
        if (c == 0 && on_current && alternatives.size() > 0) hand_on_current();
        if (on_partial && alternatives.size() > 1) hand_on_partial();
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        return;
      }
    }
  };
  {
    const unsigned threads = std::max(1U, inputs.parameters.worker_threads);
    std::vector<std::jthread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
  }
  if (failure) std::rethrow_exception(failure);
  if (stop.stop_requested()) return std::nullopt;

  std::vector<std::vector<risk::MemberResult>> members(conditions.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (results[i]) members[jobs[i].condition].push_back(std::move(*results[i]));
  }
  const risk::RollRisk now = risk::collect_ensemble(current, ensemble, std::move(members[0]));
  std::vector<risk::AssessedAlternative> assessed;
  for (std::size_t a = 0; a < alternatives.size(); ++a) {
    assessed.push_back({alternatives[a], risk::collect_ensemble(conditions[a + 1], ensemble,
                                                                std::move(members[a + 1]))});
  }
  EvaluationResult result;
  RollRisk& out = result.risk;
  out = to_risk(ship, loading, inputs, sea, now, screening, ensemble.horizon);
  // Advice only when the current track is not safe, by the ensemble or by the screening (the
  // roll alert policy warns on either): it recommends, it never steers. Only tracks clear of
  // the screening were assessed (live_alternatives()), so a recommended track clears the
  // warning too.
  if (!risk::is_safe(now, settings_.advice) || screening.parametric_roll_conditions) {
    const risk::AdviceDecision decision =
        risk::choose_advice(assessed, now, settings_.advice, last_advice());
    switch (decision.outcome) {
      case risk::AdviceOutcome::kAdvised:
        out.advice = AdviceStatus::kAdvised;
        out.recommendation =
            Recommendation{decision.advice->alternative.track.heading,
                           decision.advice->alternative.track.speed, decision.advice->max_roll_p95};
        break;
      case risk::AdviceOutcome::kNothingSafe:
        out.advice = AdviceStatus::kNothingSafe;
        break;
      case risk::AdviceOutcome::kNothingImproves:
        out.advice = AdviceStatus::kNothingImproves;
        break;
    }
  }
  remember_advice(out.recommendation);
  // Every evaluated track for the polar lookup's live cells.
  const auto live_track = [](const risk::RollRisk& r, bool current_track) {
    LiveTrack t;
    t.heading_rad = r.condition.track.heading;
    t.speed_m_s = r.condition.track.speed;
    t.expected_max_roll_rad = r.statistics.expected_max_roll;
    t.p95_max_roll_rad = r.statistics.max_roll_p95;
    for (const risk::ThresholdRisk& threshold : r.statistics.thresholds) {
      t.exceedance.push_back({threshold.threshold, threshold.exceedance.fraction});
    }
    t.current = current_track;
    return t;
  };
  result.live.push_back(live_track(now, true));
  for (const risk::AssessedAlternative& a : assessed) {
    result.live.push_back(live_track(a.risk, false));
    out.alternatives.push_back(alternative_risk(a.risk));
  }
  out.ensemble_size = static_cast<unsigned>(ensemble.members);
  out.alternatives_planned = static_cast<unsigned>(alternatives.size());
  out.alternatives_evaluated = static_cast<unsigned>(alternatives.size());
  out.stage = RiskStage::kComplete;
  return result;
}

std::optional<risk::ShipTrackOverWater> RiskEngineEvaluator::last_advice() const {
  const std::lock_guard lock(advice_mutex_);
  return last_advice_;
}

void RiskEngineEvaluator::remember_advice(const std::optional<Recommendation>& advice) const {
  const std::lock_guard lock(advice_mutex_);
  if (advice)
    last_advice_ = risk::ShipTrackOverWater{advice->heading_rad, advice->speed_m_s};
  else
    last_advice_.reset();
}

}  // namespace sas::roll_advisor
