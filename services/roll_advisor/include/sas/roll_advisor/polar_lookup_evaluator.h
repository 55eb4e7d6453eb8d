// A RiskEvaluator that adds the polar lookup (polar_guidance.h) to every result of another one:
// the database of the current loading, interpolated to the measured sea, with the live
// ensemble's tracks filled in and marked where they disagree. Databases rejected at load are
// reported in status() (health degraded, naming file and reason); the service keeps running
// with the ones that loaded.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "sas/roll_advisor/polar_guidance.h"
#include "sas/roll_advisor/risk_evaluator.h"

namespace sas::roll_advisor {

/// The query for a spectrum: its dominant partition (Hs, Tp, direction) and the Tz of that
/// partition's spectrum (JONSWAP with its gamma, Pierson-Moskowitz, ITTC). Throws
/// sas::InputError for a spectrum without a parametric partition.
PolarSeaQuery polar_sea_query(const WaveSpectrum& spectrum);

class PolarLookupEvaluator final : public RiskEvaluator {
 public:
  /// `inner` must outlive this. `rejections`: what the catalogue refused at load.
  PolarLookupEvaluator(RiskEvaluator& inner, PolarCatalogue catalogue, PolarSettings settings,
                       std::vector<std::string> rejections);

  /// The inner evaluation plus the lookup. A lookup that cannot be made (a sea the databases
  /// cannot be asked about) leaves the live risk without a polar and is reported in status().
  std::optional<EvaluationResult> evaluate(const EvaluationInputs& inputs,
                                           std::stop_token stop) override;
  EvaluatorStatus status() const override;
  void on_loading(const LoadingCondition& loading) override { inner_.on_loading(loading); }
  void set_current_risk_callback(std::function<void(const RollRisk&)> current) override {
    inner_.set_current_risk_callback(std::move(current));
  }
  void set_partial_risk_callback(std::function<void(const RollRisk&)> partial) override {
    inner_.set_partial_risk_callback(std::move(partial));
  }
  void set_ready_callback(std::function<void()> ready) override {
    inner_.set_ready_callback(std::move(ready));
  }
  /// Why the latest lookup's database cells are flagged ("" = they are not).
  std::string last_flag() const;

 private:
  RiskEvaluator& inner_;
  PolarCatalogue catalogue_;
  PolarSettings settings_;
  std::vector<std::string> rejections_;
  mutable std::mutex mutex_;
  std::string last_flag_;
  std::string lookup_failure_;  // why the latest lookup could not be made ("" = it was)
};

}  // namespace sas::roll_advisor
