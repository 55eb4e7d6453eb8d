#include "sas/roll_advisor/polar_lookup_evaluator.h"

#include <cmath>

#include "sas/core/check.h"
#include "sas/waves/spectrum_factory.h"

namespace sas::roll_advisor {

PolarSeaQuery polar_sea_query(const WaveSpectrum& spectrum) {
  const WavePartition* dominant = spectrum.dominant_partition();
  SAS_THROW_UNLESS(dominant != nullptr && dominant->hs_m > 0.0 && dominant->tp_s > 0.0,
                   "polar lookup: the spectrum has no parametric partition with energy");
  PolarSeaQuery query;
  query.spectrum_type = spectrum.type;
  query.hs_m = dominant->hs_m;
  query.tp_s = dominant->tp_s;
  query.wave_direction_from_rad = dominant->mean_direction_from_rad;
  waves::SpectrumSpec spec;
  spec.kind = spectrum.type == SpectrumType::kBretschneider      ? "ittc"
              : spectrum.type == SpectrumType::kPiersonMoskowitz ? "pm"
                                                                 : "jonswap";
  spec.hs_m = dominant->hs_m;
  spec.tp_s = dominant->tp_s;
  spec.gamma = dominant->jonswap_gamma;
  query.tz_s = waves::make_spectrum(spec, "polar lookup")->moments().tm02();
  return query;
}

PolarLookupEvaluator::PolarLookupEvaluator(RiskEvaluator& inner, PolarCatalogue catalogue,
                                           PolarSettings settings,
                                           std::vector<std::string> rejections)
    : inner_(inner),
      catalogue_(std::move(catalogue)),
      settings_(settings),
      rejections_(std::move(rejections)) {}

std::optional<EvaluationResult> PolarLookupEvaluator::evaluate(const EvaluationInputs& inputs,
                                                               std::stop_token stop) {
  std::optional<EvaluationResult> result = inner_.evaluate(inputs, stop);
  if (!result || result->polar) return result;
  // The current loading selects the database: its name, else the nearest GM (the assessed
  // ship's when the loading gives KG only).
  const double gm =
      std::isnan(inputs.loading.gm_m) ? result->risk.condition.gm_m : inputs.loading.gm_m;
  // A loading no database names is interpolated in GM between the two that bracket it.
  const PolarCatalogue::LoadingBlend loadings = catalogue_.blend_loading(inputs.loading.name, gm);
  if (loadings.entries.empty()) return result;
  std::string flag;
  std::string failure;
  try {
    result->polar =
        make_polar_lookup(loadings, inputs.loading.name, gm, polar_sea_query(inputs.spectrum),
                          result->live, settings_, &flag);
    result->polar->source_risk_evaluation_id = 0;  // the service numbers the risk afterwards
    result->polar->database_reason = flag;
  } catch (const sas::InputError& error) {
    // The live risk stands on its own: the bridge loses the polar, not the assessment.
    failure = error.what();
  }
  std::lock_guard lock(mutex_);
  last_flag_ = flag;
  lookup_failure_ = failure;
  return result;
}

EvaluatorStatus PolarLookupEvaluator::status() const {
  EvaluatorStatus status = inner_.status();
  for (const std::string& rejection : rejections_) {
    status.reason += (status.reason.empty() ? "" : "; ") + rejection;
  }
  std::lock_guard lock(mutex_);
  if (!lookup_failure_.empty()) {
    status.reason += (status.reason.empty() ? "" : "; ") + ("no polar: " + lookup_failure_);
  }
  // A lookup outside the databases' range (or not interpolated in GM) says so in health too.
  if (!last_flag_.empty()) {
    status.reason += (status.reason.empty() ? "" : "; ") + ("polar: " + last_flag_);
  }
  return status;
}

std::string PolarLookupEvaluator::last_flag() const {
  std::lock_guard lock(mutex_);
  return last_flag_;
}

}  // namespace sas::roll_advisor
