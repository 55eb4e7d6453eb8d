// The command line's use of the hydrodynamic-database cache (sas/io/hydro_cache.h, shared with
// the onboard service): the same cache with a progress bar on stderr while a database is built.
#pragma once

#include "sas/io/hydro_cache.h"

namespace sas::cli {

using io::CacheOutcome;
using io::default_cache_directory;
using io::hydro_cache_path;
using io::simulator_hydro_grid;

struct CacheOptions {
  bool progress = true;  ///< a progress bar on stderr while building
};

/// io::cached_hydro_database on the default directory and grid, all cores, with the bar.
strip::HydroDatabase cached_hydro_database(const hull::Vessel& vessel,
                                           const hull::ResolvedLoading& loading,
                                           const hull::LoadingCondition& config,
                                           const CacheOptions& options,
                                           CacheOutcome* outcome = nullptr);

}  // namespace sas::cli
