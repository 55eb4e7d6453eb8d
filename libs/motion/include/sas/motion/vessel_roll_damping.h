// The viscous roll damping of a vessel in a loading condition for the simulator, from the
// damping library: simplified Ikeda (friction, eddy, bilge keels, lift; its wave component is
// left out because the strip-theory B44 already carries the wave radiation), as linear plus
// quadratic in the roll rate, or linearised at the roll amplitude; times a multiplier.
#pragma once

#include <string>
#include <vector>

#include "sas/hull/loading.h"
#include "sas/hull/vessel.h"
#include "sas/motion/ship_model.h"

namespace sas::motion {

enum class RollDampingForm {
  kLinearQuadratic,   ///< B1 p + B2 p |p| (B2 from the eddy and bilge-keel parts)
  kEquivalentLinear,  ///< everything linearised at the roll amplitude (harmonic)
};

struct RollDampingRequest {
  double roll_frequency = 0.0;  ///< [rad/s], the natural roll frequency, > 0
  double roll_amplitude = 0.0;  ///< [rad], > 0: the amplitude the damping is evaluated at
  double speed = 0.0;           ///< [m/s], >= 0
  RollDampingForm form = RollDampingForm::kLinearQuadratic;
  double multiplier = 1.0;               ///< >= 0
  double kinematic_viscosity = 1.19e-6;  ///< sea water at 15 C [m^2/s]
};

struct VesselRollDamping {
  RollViscousDamping damping;         ///< what the simulator uses
  double equivalent_linear = 0.0;     ///< B44 at the request's amplitude [N m s/rad]
  std::vector<std::string> warnings;  ///< the method's validity warnings
  /// From the loading's measured_roll_damping, not Ikeda.
  bool measured = false;
};

/// The loading's measured roll damping when it has one (times the multiplier), else Ikeda.
/// Throws sas::InputError on a bad request, or a vessel with bilge keels of unequal sizes.
VesselRollDamping vessel_roll_damping(const hull::Vessel& vessel,
                                      const hull::ResolvedLoading& loading,
                                      const RollDampingRequest& request);

}  // namespace sas::motion
