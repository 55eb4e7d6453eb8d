#include "sas/survey/case_settings.h"

#include <cmath>

#include "sas/core/check.h"

namespace sas::survey {

namespace {

void require_positive(double value, const std::string& context, const char* flag,
                      const char* unit) {
  SAS_THROW_UNLESS(std::isfinite(value) && value > 0.0, context, ": ", flag, " must be > 0 ", unit,
                   ", got ", value);
}

}  // namespace

void DampingSettings::validate(const std::string& context) const {
  require_positive(rad_to_deg(amplitude), context, "--damping-amplitude", "deg");
  require_positive(rad_to_deg(precision), context, "--damping-precision", "deg");
  SAS_THROW_UNLESS(max_tries >= 1, context, ": --damping-max-tries must be >= 1, got ", max_tries);
  SAS_THROW_UNLESS(!iterate || model == ViscousDamping::kIkeda, context,
                   ": --iterate-damping needs --roll-damping ikeda");
  SAS_THROW_UNLESS(!first_guesses || iterate, context,
                   ": --damping-table seeds --iterate-damping; give both");
  SAS_THROW_UNLESS(std::isfinite(multiplier) && multiplier >= 0.0, context,
                   ": --damping-multiplier must be >= 0, got ", multiplier);
}

void IntegrationSettings::validate(const std::string& context) const {
  require_positive(time_step, context, "--dt", "s");
  require_positive(duration, context, "--duration", "s");
  require_positive(output_interval, context, "--output-interval", "s");
  SAS_THROW_UNLESS(std::isfinite(initial_roll) && std::abs(rad_to_deg(initial_roll)) < 90.0,
                   context, ": --initial-roll must be within (-90, 90) deg, got ",
                   rad_to_deg(initial_roll));
  require_positive(rad_to_deg(threshold), context, "--threshold", "deg");
  SAS_THROW_UNLESS(diverged_retries >= 0 && diverged_retries <= 4, context,
                   ": --retry-diverged must be within 0..4, got ", diverged_retries);
}

}  // namespace sas::survey
