// The service's RiskEvaluator on libs/risk: the short-horizon roll ensemble of the current
// track and of the alternatives around it (sas/risk/roll_ensemble.h, course_advice.h) on a few
// threads, the parametric-roll screening (parametric_screening.h) and the nearest safe advice
// that lowers the risk (with hysteresis on the last advice), converted to the service's
// RollRisk. Alternatives get a live ensemble only when the screening clears them (it flags
// the tracks the advice may not recommend), the nearest first and at most
// RiskParameters::live_alternatives of them, so that a wide fan (+-90 deg, the speed range)
// fits the evaluation's budget. Built only when libs/risk is (SAS_HAVE_RISK).
//
// It assesses either one fixed sas::risk::AssessedShip (tests) or the current model of a
// ShipModelSource (the service): a loading from rt/ship/loading is passed on to the source,
// which builds the new ship in the background; until it is ready the previous ship is used,
// and the result names the loading and GM actually assessed. Before the first model is ready
// status() says so and evaluate() throws EvaluatorNotReady.
//
// The sea is the DOMINANT partition of the spectrum (largest Hs) as a parametric sea: JONSWAP
// (gamma from the message), Pierson-Moskowitz as JONSWAP with gamma 1, Bretschneider as ITTC;
// cos-2s spreading exponent s > 0 becomes the circular spread sqrt(2 / (s + 1)). A spectrum of
// bins alone is refused on receipt (conversions.cpp), so the last assessable one is kept; should
// one reach the evaluator it is an sas::InputError (a failed evaluation).
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "sas/risk/assessed_ship.h"
#include "sas/risk/course_advice.h"
#include "sas/risk/parametric_screening.h"
#include "sas/risk/roll_ensemble.h"
#include "sas/roll_advisor/risk_evaluator.h"
#include "sas/roll_advisor/ship_model_source.h"

namespace sas::roll_advisor {

struct RiskEngineSettings {
  /// Time step, components, seeds, ... (horizon, members and thresholds come from the inputs).
  risk::EnsembleSettings ensemble;
  risk::AdviceSettings advice;
};

/// The loading a ship was built for: its name, and the stamp of the sample it came from (0:
/// the configuration's initial loading; none: not known, the service names the inputs').
struct AssessedLoading {
  std::string name;
  std::optional<TimeNs> stamp_ns;
};

class RiskEngineEvaluator final : public RiskEvaluator {
 public:
  /// `ship` must outlive the evaluator. `loading_name` names the ship's loading in results.
  RiskEngineEvaluator(const risk::AssessedShip& ship, std::string loading_name,
                      RiskEngineSettings settings = {});
  /// The ship of `source`'s current model; `source` must outlive the evaluator.
  explicit RiskEngineEvaluator(ShipModelSource& source, RiskEngineSettings settings = {});
  ~RiskEngineEvaluator() override;

  std::optional<EvaluationResult> evaluate(const EvaluationInputs& inputs,
                                           std::stop_token stop) override;
  EvaluatorStatus status() const override;
  void on_loading(const LoadingCondition& loading) override;
  void set_ready_callback(std::function<void()> ready) override;
  /// The current track's risk is handed on as soon as its members are done (before the
  /// alternatives'), when there are alternatives to wait for.
  void set_current_risk_callback(std::function<void(const RollRisk&)> current) override;
  /// Each alternative's risk is handed on as its members are done (the nearest first, as they
  /// are planned), with the current track's and those finished before it.
  void set_partial_risk_callback(std::function<void(const RollRisk&)> partial) override;

 private:
  std::optional<EvaluationResult> evaluate_ship(const risk::AssessedShip& ship,
                                                const AssessedLoading& loading,
                                                const EvaluationInputs& inputs,
                                                std::stop_token stop) const;
  // Of the alternatives `around`, those given a live ensemble: cleared by the screening, the
  // nearest first (by the advice's change cost), at most `limit` (0: all).
  std::vector<risk::Alternative> live_alternatives(const risk::AssessedShip& ship,
                                                   const risk::ScreeningWave& wave,
                                                   const risk::MeasuredSea& sea,
                                                   std::vector<risk::Alternative> around,
                                                   unsigned limit, double damping_amplitude) const;

  // The last evaluation's caution on a speed outside the database ("" when inside), for
  // status(): the health report's reason, the service degraded while it lasts.
  void remember_speed_caution(std::string caution) const;
  mutable std::mutex caution_mutex_;
  mutable std::string speed_caution_;

  // The track advised by the last finished evaluation, for the advice's hysteresis
  // (risk::choose_advice): evaluations are const and may overlap a superseded one.
  std::optional<risk::ShipTrackOverWater> last_advice() const;
  void remember_advice(const std::optional<Recommendation>& advice) const;

  const risk::AssessedShip* ship_ = nullptr;  // fixed ship, or
  ShipModelSource* source_ = nullptr;         // the source's current model
  std::string loading_name_;
  RiskEngineSettings settings_;
  std::function<void(const RollRisk&)> current_risk_callback() const;
  std::function<void(const RollRisk&)> partial_risk_callback() const;

  std::mutex ready_mutex_;
  mutable std::mutex current_mutex_;
  std::function<void(const RollRisk&)> current_;
  std::function<void(const RollRisk&)> partial_;
  mutable std::mutex advice_mutex_;
  mutable std::optional<risk::ShipTrackOverWater> last_advice_;
  std::function<void()> ready_;
};

}  // namespace sas::roll_advisor
