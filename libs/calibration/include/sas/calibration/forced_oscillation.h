// Forced-oscillation analysis: added mass and damping of one mode from a record of an imposed
// harmonic motion x(t) and the force (or moment) F(t) the oscillator applies, for
//   F = (M + A) x'' + B x' + C x,
// M the body's own inertia in the mode (0 when the record's force is already hydrodynamic), C
// the restoring (given: one frequency cannot tell C from A, since x'' = -omega^2 x).
//
// Harmonic least squares: over a window of whole periods, x and F are each fitted with
// a cos(w t) + b sin(w t) + mean; with complex amplitudes X and F, Z = F / X =
// C - w^2 (M + A) + i w B, so the force's part in phase with the motion gives A and its
// quadrature part gives B. w is the motion's frequency: from its zero crossings, refined by
// maximising the harmonic fit of the motion.
//
// Steady state: the same fit per period gives Z_k. The window is the longest run of periods at
// the end of the record whose Z_k lie within a tolerance of the run's mean (1 % or four of the
// per-period standard errors, whichever is larger); its start is reported. A record is flagged
// unsettled, never averaged silently, when fewer than five periods qualify or the force
// amplitude still drifts across the window by more than the tolerance.
#pragma once

#include <span>
#include <string>

namespace sas::calibration {

struct ForcedOscillationInput {
  double inertia = 0.0;    ///< M [kg or kg m^2], >= 0
  double restoring = 0.0;  ///< C [N/m or N m/rad], >= 0
};

struct ForcedOscillationAnalysis {
  double omega = 0.0;               ///< [rad/s]
  double motion_amplitude = 0.0;    ///< |X| [m or rad]
  double force_amplitude = 0.0;     ///< |F| [N or N m]
  double in_phase_force = 0.0;      ///< Re(Z) |X|: the part in phase with the motion
  double quadrature_force = 0.0;    ///< Im(Z) |X|: the part in phase with the velocity
  double added_mass = 0.0;          ///< A [kg or kg m^2]
  double damping = 0.0;             ///< B [N s/m or N m s/rad]
  double force_r_squared = 0.0;     ///< of the harmonic force fit over the window
  double force_rms_residual = 0.0;  ///< [N or N m]
  double window_start = 0.0;        ///< steady-state window [s]
  double window_end = 0.0;
  std::size_t window_periods = 0;      ///< whole periods in the window (analysed)
  std::size_t steady_periods = 0;      ///< periods at the end that agree (= window when settled)
  std::size_t record_periods = 0;      ///< whole periods in the record
  double tolerance = 0.0;              ///< relative scatter allowed between periods
  double force_amplitude_drift = 0.0;  ///< relative change of |F| across the window (trend)
  bool settled = false;
  std::string message;  ///< why it is not settled, if it is not
};

/// time [s] strictly increasing, motion [m or rad], force [N or N m], the same count.
/// Throws sas::InputError naming the column and row for a non-monotonic or non-finite time, a
/// non-finite value, fewer than 20 samples, a motion without oscillation, or a record shorter
/// than one period of the motion; or naming the input field for a negative inertia or restoring.
ForcedOscillationAnalysis analyse_forced_oscillation(std::span<const double> time,
                                                     std::span<const double> motion,
                                                     std::span<const double> force,
                                                     const ForcedOscillationInput& input);

}  // namespace sas::calibration
