#include "sas/motion/vessel_roll_damping.h"

#include <cmath>

#include "sas/core/check.h"
#include "sas/damping/linear_quadratic.h"
#include "sas/parametric/ikeda_roll_damping.h"

namespace sas::motion {

VesselRollDamping vessel_roll_damping(const hull::Vessel& vessel,
                                      const hull::ResolvedLoading& loading,
                                      const RollDampingRequest& request) {
  SAS_THROW_UNLESS(std::isfinite(request.multiplier) && request.multiplier >= 0.0,
                   "roll damping: multiplier must be >= 0, got ", request.multiplier);
  // A measured damping in the loading (sas decay --write-loading) replaces the estimate.
  const hull::LoadingCondition* config = nullptr;
  for (const hull::LoadingCondition& c : vessel.loading_conditions)
    if (c.name == loading.name) config = &c;
  if (config && config->measured_roll_damping) {
    SAS_THROW_UNLESS(std::isfinite(request.roll_frequency) && request.roll_frequency > 0.0 &&
                         std::isfinite(request.roll_amplitude) && request.roll_amplitude > 0.0,
                     "roll damping: roll_frequency and roll_amplitude must be > 0, got ",
                     request.roll_frequency, " rad/s and ", request.roll_amplitude, " rad");
    const damping::LinearQuadraticDamping measured = damping::scaled(
        {config->measured_roll_damping->linear, config->measured_roll_damping->quadratic},
        request.multiplier);
    VesselRollDamping out;
    out.measured = true;
    out.equivalent_linear = damping::harmonic_equivalent_damping(measured, request.roll_frequency,
                                                                 request.roll_amplitude);
    out.damping = request.form == RollDampingForm::kLinearQuadratic
                      ? RollViscousDamping{measured.linear, measured.quadratic}
                      : RollViscousDamping{out.equivalent_linear, 0.0};
    return out;
  }
  parametric::IkedaRollDampingRequest in;
  in.roll_frequency = request.roll_frequency;
  in.roll_amplitude = request.roll_amplitude;
  in.speed = request.speed;
  in.kinematic_viscosity = request.kinematic_viscosity;
  // The simulator takes a vessel without bilge keels as one that has none.
  in.ship_has_no_bilge_keels = vessel.bilge_keels.empty();
  damping::SimplifiedIkedaResult ikeda =
      parametric::ikeda_roll_damping(vessel, loading, in, "roll damping").ikeda;
  // The wave part is the potential radiation damping, already in the strip-theory B44.
  ikeda.total.dimensional -= ikeda.wave.dimensional;
  ikeda.total.nondimensional -= ikeda.wave.nondimensional;
  ikeda.wave = {};

  VesselRollDamping out;
  out.warnings = std::move(ikeda.warnings);
  const damping::LinearQuadraticDamping split =
      damping::scaled(damping::linear_quadratic_from_ikeda(ikeda), request.multiplier);
  out.equivalent_linear =
      damping::harmonic_equivalent_damping(split, request.roll_frequency, request.roll_amplitude);
  if (request.form == RollDampingForm::kLinearQuadratic)
    out.damping = {split.linear, split.quadratic};
  else
    out.damping = {out.equivalent_linear, 0.0};
  return out;
}

}  // namespace sas::motion
