// The ship whose roll risk is assessed: a vessel in one loading condition with its
// hydrodynamic database, and what every assessment of it needs, computed once. Immutable after
// construction (its Smith-table cache apart, which is thread-safe), so any number of ensemble
// members on any threads read one AssessedShip.
#pragma once

#include <memory>

#include "sas/hull/loading.h"
#include "sas/hull/vessel.h"
#include "sas/risk/smith_table_cache.h"
#include "sas/strip/hydro_database.h"

namespace sas::risk {

class AssessedShip {
 public:
  /// Keeps references: vessel, loading, config and db must outlive this object and every job
  /// made from it. Throws sas::InputError when the loading has no upright roll stability, lacks
  /// radii of gyration, or the database has no speeds.
  AssessedShip(const hull::Vessel& vessel, const hull::ResolvedLoading& loading,
               const hull::LoadingCondition& config, const strip::HydroDatabase& db);

  const hull::Vessel& vessel() const { return *vessel_; }
  const hull::ResolvedLoading& loading() const { return *loading_; }
  const hull::LoadingCondition& config() const { return *config_; }
  const strip::HydroDatabase& database() const { return *db_; }

  /// Natural roll frequency of the simulator's equations at zero speed [rad/s].
  double natural_roll_frequency() const { return natural_roll_frequency_; }
  /// T_R for the screening [s]: the loading condition's measured or configured period, else
  /// 2 pi / natural_roll_frequency().
  double natural_roll_period() const { return natural_roll_period_; }
  /// Calm-water angle of vanishing stability (80 deg when GZ stays positive to 90 deg) [rad]:
  /// a member whose roll passes it counts as capsized.
  double capsize_roll() const { return capsize_roll_; }
  /// The database's speed range [m/s]: assessments and alternatives stay within it.
  double min_speed() const { return min_speed_; }
  double max_speed() const { return max_speed_; }

  /// The Smith wave-number table for long-crested waves at a relative heading of sine
  /// `sin_heading` over [k_min, k_max] [rad/m] at this loading's draught (smith_table_cache.h):
  /// shared by every member and alternative on that heading. Thread-safe.
  std::shared_ptr<const motion::SmithWavenumberTable> smith_wavenumber_table(
      double sin_heading, double k_min, double k_max,
      const motion::HullPressureOptions& options) const;

 private:
  const hull::Vessel* vessel_;
  const hull::ResolvedLoading* loading_;
  const hull::LoadingCondition* config_;
  const strip::HydroDatabase* db_;
  double natural_roll_frequency_ = 0.0;
  double natural_roll_period_ = 0.0;
  double capsize_roll_ = 0.0;
  double min_speed_ = 0.0, max_speed_ = 0.0;
  std::shared_ptr<SmithTableCache> smith_tables_ = std::make_shared<SmithTableCache>();
};

}  // namespace sas::risk
