#include "sas/risk/assessed_ship.h"

#include "sas/core/check.h"
#include "sas/core/units.h"
#include "sas/hull/gz_curve.h"
#include "sas/motion/natural_roll_frequency.h"

namespace sas::risk {

AssessedShip::AssessedShip(const hull::Vessel& vessel, const hull::ResolvedLoading& loading,
                           const hull::LoadingCondition& config, const strip::HydroDatabase& db)
    : vessel_(&vessel), loading_(&loading), config_(&config), db_(&db) {
  SAS_THROW_UNLESS(config.roll_radius_of_gyration && config.pitch_radius_of_gyration &&
                       config.yaw_radius_of_gyration,
                   "roll risk: loading condition '", config.name,
                   "' needs roll, pitch and yaw radii of gyration");
  SAS_THROW_UNLESS(!db.grid.speeds.empty(), "roll risk: the hydrodynamic database has no speeds");
  natural_roll_frequency_ = motion::natural_roll_frequency(db);
  natural_roll_period_ = config.natural_roll_period.value_or(2.0 * kPi / natural_roll_frequency_);
  const hull::GzCurve gz = hull::compute_gz_curve(vessel.hull, vessel.water, loading.mass,
                                                  deg_to_rad(90.0), deg_to_rad(1.0));
  capsize_roll_ = gz.vanishing_angle.value_or(deg_to_rad(80.0));
  min_speed_ = db.grid.speeds.front();
  max_speed_ = db.grid.speeds.back();
}

std::shared_ptr<const motion::SmithWavenumberTable> AssessedShip::smith_wavenumber_table(
    double sin_heading, double k_min, double k_max,
    const motion::HullPressureOptions& options) const {
  return smith_tables_->get(vessel_->hull, loading_->upright.plane.draught_at_midship(),
                            sin_heading, k_min, k_max, options);
}

}  // namespace sas::risk
