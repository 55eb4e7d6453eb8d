// The short-horizon roll-risk ensemble of one condition: N irregular realisations of the
// measured sea, each a time-domain run of the ship (sas/motion/simulation.h) over the horizon,
// summarised by sas/risk/ensemble_statistics.h.
//
// SEEDS. Member i meets realisation i of the seed sea_realisation_seed(sea, base_seed), a hash
// of the sea's parameters (rounded: Hs to 1 mm, periods to 1 ms, gamma to 1e-4, directions and
// spread to 1e-4 deg) and the base seed. The ship's heading and speed are not in it: every
// heading and speed assessed in one sea meets the SAME wave trains (common random numbers), so
// the comparison of alternatives is not blurred by sampling noise. Same inputs, bit-identical
// results, on any thread and in any order.
//
// PARALLEL WORK. plan_ensemble() returns one independent job per member; a worker pool runs
// them in any order and on any threads (they share the immutable AssessedShip and the prepared
// sea), and collect_ensemble() puts the results together. CANCELLATION: a job checks its
// std::stop_token when it starts, after building its model and before every step of its run
// (a C11 member over 600 s at 1 s steps takes about 70 ms of one core,
// tests/bench/roll_risk_bench.cpp, so a stop is seen within a fraction of a millisecond).
//
// Each member: components from the spectrum (long-crested from the mean direction, or
// short-crested with cos-2s spreading), the ship model built for them (the simulator's
// defaults: each mode's radiation at its own frequency, nonlinear Froude-Krylov),
// simplified-Ikeda viscous roll damping (linear plus quadratic, evaluated at
// damping_amplitude) and a run from the calm equilibrium with `initial_roll` added: the seed
// parametric roll needs in long-crested head or following seas, where nothing else excites roll.
// With a measured roll in the condition the members start from it instead, each within the
// measurement's uncertainty (a normal stream of its own, seeded from the sea's seed and the
// member), so the time to onset counts from the roll the ship has now.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stop_token>
#include <vector>

#include "sas/risk/assessed_condition.h"
#include "sas/risk/assessed_ship.h"
#include "sas/risk/ensemble_statistics.h"

namespace sas::risk {

struct EnsembleSettings {
  double horizon = 600.0;    ///< simulated time per member [s], > 0
  double time_step = 0.5;    ///< RK4 step [s], > 0 (1 s: C11 max roll within 0.4 %, motion_bench)
  std::size_t members = 10;  ///< realisations, 1..10000
  std::uint64_t base_seed = 1;
  /// Roll thresholds [rad], increasing, > 0: the probabilities are given for each; the lowest
  /// is the onset threshold.
  std::vector<double> thresholds{0.2617993877991494, 0.3490658503988659,
                                 0.4363323129985824};  // 15, 20, 25 deg
  int wave_components = 41;                            ///< per realisation, 1..1000
  double initial_roll = 0.0349066;    ///< roll seed at t = 0 [rad] (2 deg), |.| < 0.5
  double damping_amplitude = 0.2618;  ///< roll amplitude of the Ikeda evaluation [rad] (15 deg)
  double ramp_duration = 60.0;        ///< waves grow over this time [s], >= 0, < horizon
  /// Heel step of the hull pressure model's Smith-correction tables [rad], (0, 0.2]. Building
  /// the rows its roll reaches is a fifth of a member's cost (each member has its own wave
  /// components) and grows as 1 / step: 0.1 rad halves it against the simulator's 0.05.
  double smith_table_heel_step = 0.1;
  /// In long-crested seas, the members' Smith tables come from one series in the wave number
  /// per relative heading (AssessedShip::smith_wavenumber_table), equal to the members' own
  /// integrals to rounding; false integrates each member's own.
  bool share_smith_tables = true;
  /// Throws sas::InputError naming the field and the value.
  void validate() const;
};

/// The seed of the sea's realisations (see the header comment).
std::uint64_t sea_realisation_seed(const MeasuredSea& sea, std::uint64_t base_seed);

struct PreparedEnsemble;  // the condition's shared, immutable set-up

/// One member of an ensemble: cheap to copy, safe to run on any thread.
class EnsembleJob {
 public:
  EnsembleJob(std::shared_ptr<const PreparedEnsemble> ensemble, std::size_t member_index);
  std::size_t member_index() const { return member_index_; }
  /// Runs the member over the horizon; empty when `stop` was requested before it started or
  /// before its run (after the model was built).
  /// Throws sas::InputError only on inputs plan_ensemble() accepted but the model builder
  /// rejects (none known).
  std::optional<MemberResult> run(std::stop_token stop = {}) const;

 private:
  std::shared_ptr<const PreparedEnsemble> ensemble_;
  std::size_t member_index_;
};

/// Validates everything and prepares what the members share (spectrum, damping, seed). Throws
/// sas::InputError naming the field on a bad sea, track or setting, or a speed outside the
/// database's range.
std::vector<EnsembleJob> plan_ensemble(const AssessedShip& ship, const AssessedCondition& condition,
                                       const EnsembleSettings& settings);

/// The roll risk of one condition.
struct RollRisk {
  AssessedCondition condition;
  std::size_t members_planned = 0;
  std::size_t members_run = 0;
  bool complete = false;  ///< every planned member ran (not cancelled)
  /// The members started from the measured roll (condition.measured_roll), not from the seed.
  bool from_measured_roll = false;
  std::vector<MemberResult> members;  ///< by member index
  EnsembleStatistics statistics;      ///< over `members`
};

/// Puts finished members together (any order; missing members make it incomplete).
RollRisk collect_ensemble(const AssessedCondition& condition, const EnsembleSettings& settings,
                          std::vector<MemberResult> members);

/// Plans and runs every member on the calling thread, checking `stop` between members; a
/// cancelled ensemble returns what ran, marked incomplete.
RollRisk run_ensemble(const AssessedShip& ship, const AssessedCondition& condition,
                      const EnsembleSettings& settings, std::stop_token stop = {});

}  // namespace sas::risk
