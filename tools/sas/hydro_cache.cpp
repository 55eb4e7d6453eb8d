#include "hydro_cache.h"

#include <optional>

#include "progress_bar.h"

namespace sas::cli {

strip::HydroDatabase cached_hydro_database(const hull::Vessel& vessel,
                                           const hull::ResolvedLoading& loading,
                                           const hull::LoadingCondition& config,
                                           const CacheOptions& options, CacheOutcome* outcome) {
  // The bar is made on the first progress report, so a cache hit prints nothing.
  std::optional<ProgressBar> bar;
  io::CacheOptions io_options;
  if (options.progress) {
    io_options.progress = [&](std::size_t done, std::size_t total) {
      if (!bar) bar.emplace("hydro " + vessel.name + " " + loading.name + " (cache)");
      bar->update(done, total);
    };
  }
  strip::HydroDatabase db = io::cached_hydro_database(vessel, loading, config, io_options, outcome);
  if (bar) bar->finish();
  return db;
}

}  // namespace sas::cli
