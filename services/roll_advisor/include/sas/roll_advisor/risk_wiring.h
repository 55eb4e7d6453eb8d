// The executable's evaluation chain from its configuration: the ship model source (the
// initial loading's database from hydro_database_path or the `sas` cache, rebuilt in the
// background for new loadings), the ensemble evaluator on it, the polar lookup on top when
// polar databases are configured, and the alert settings. Built when libs/risk is.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sas/roll_advisor/polar_lookup_evaluator.h"
#include "sas/roll_advisor/risk_alert_logic.h"
#include "sas/roll_advisor/risk_engine_evaluator.h"
#include "sas/roll_advisor/service_config.h"
#include "sas/roll_advisor/ship_model_source.h"

namespace sas::roll_advisor {

struct RiskWiring {
  // Declared in the order of construction: destroyed polar first, source last.
  std::unique_ptr<ShipModelSource> source;
  std::unique_ptr<RiskEngineEvaluator> engine;
  std::unique_ptr<PolarLookupEvaluator> polar;  // null without polar databases
  RiskEvaluator* evaluator = nullptr;           // the outermost
  RiskAlertLogicSettings alert_settings;
  std::vector<std::string> polar_rejections;  // databases refused at load
};

/// Loads the vessel and the polar databases and starts the initial ship model's build.
/// Throws sas::InputError on a bad vessel or loading name.
std::unique_ptr<RiskWiring> wire_risk(const ServiceConfig& config);

/// The cache options of a configuration (directory, grid, threads).
io::CacheOptions cache_options(const HydroCacheSettings& settings);

}  // namespace sas::roll_advisor
