// A vessel as the physics libraries see it: plain, validated data built once by sas::io from a
// configuration file, then shared read-only.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sas/core/constants.h"
#include "sas/hull/hull.h"
#include "sas/hull/roll_stabilisers.h"

namespace sas::hull {

struct Particulars {
  double lpp = 0.0;                              ///< [m]
  double beam = 0.0;                             ///< [m]
  double depth = 0.0;                            ///< [m]
  double design_draught = 0.0;                   ///< [m]
  std::optional<double> service_speed;           ///< [m/s]
  std::optional<double> published_displacement;  ///< [kg], for reports only
  std::optional<double> published_block_coefficient;
};

/// One bilge keel on each side (the port one given, starboard mirrored), hull frame [m].
struct BilgeKeel {
  double length = 0.0;
  double breadth = 0.0;
  double x_centre = 0.0;
  double root_y = 0.0;
  double root_z = 0.0;
};

/// Roll damping from a model or full-scale test: B1 p + B2 p |p| (p the roll rate), the part
/// not carried by the strip-theory radiation damping.
struct MeasuredRollDamping {
  double linear = 0.0;     ///< B1 [N m s/rad], >= 0
  double quadratic = 0.0;  ///< B2 [N m s^2/rad^2], >= 0
  std::string source;      ///< where it came from (the record), for reports
};

/// A loading condition as configured: exactly one of displacement or even-keel draught, and
/// exactly one of KG or GM.
struct LoadingCondition {
  std::string name;
  std::string description;
  std::optional<double> displacement;              ///< [kg]
  std::optional<double> even_keel_draught;         ///< [m]
  std::optional<double> lcg;                       ///< [m] from midship, forward positive
  std::optional<double> kg;                        ///< [m] above the baseline
  std::optional<double> gm;                        ///< [m], upright, at equilibrium
  std::optional<double> roll_radius_of_gyration;   ///< [m]
  std::optional<double> pitch_radius_of_gyration;  ///< [m]
  std::optional<double> yaw_radius_of_gyration;    ///< [m]
  std::optional<double> natural_roll_period;       ///< [s]
  /// Viscous roll damping measured for this loading (a decay test): when present it replaces
  /// Miller and Ikeda in the simulator.
  std::optional<MeasuredRollDamping> measured_roll_damping{};
};

struct Vessel {
  std::string name;
  std::string description;
  Particulars particulars;
  Water water;
  std::vector<BilgeKeel> bilge_keels;
  std::vector<LoadingCondition> loading_conditions;
  Hull hull;
  RollStabiliserConfig stabilisers{};  ///< none unless configured

  /// The loading condition called `name`; throws sas::InputError listing the known ones.
  const LoadingCondition& loading(const std::string& loading_name) const;
};

}  // namespace sas::hull
