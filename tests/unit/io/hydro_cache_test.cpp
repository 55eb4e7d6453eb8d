// The hydrodynamic-database cache as a library (sas/io/hydro_cache.h, shared by the command line
// and the onboard service), on the C11 with a tiny grid (a build takes about a second): the
// first call builds, reports progress through the injected callback and stores the file; the
// second reads it (same database, no progress); a corrupt file is reported through the
// injected notice, not stderr, and rebuilt; the default grid is the simulator's, bit for bit
// the command line's START:END:STEP arithmetic.
#include "sas/io/hydro_cache.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "sas/core/units.h"
#include "sas/hull/loading.h"
#include "sas/io/vessel_loader.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A cache in `dir` with a tiny grid: a build takes about a second.
sas::io::CacheOptions tiny_cache(const fs::path& dir) {
  sas::io::CacheOptions options;
  options.directory = dir;
  sas::strip::HydroGrid grid;
  grid.omega = {0.3, 0.5, 0.7};
  grid.speeds = {0.0};
  grid.headings = {0.0, sas::kPi};
  grid.heels = {0.0};
  grid.frank.panels_per_arc = 12;
  options.grid = grid;
  options.threads = 2;
  return options;
}

TEST(HydroCache, BuildsOnceReusesAndRebuildsACorruptFileWithANotice) {
  const sas::hull::Vessel vessel =
      sas::io::load_vessel(std::string(SAS_SOURCE_DIR) + "/config/vessels/c11");
  const sas::hull::LoadingCondition& config = vessel.loading("LC1");
  const sas::hull::ResolvedLoading loading = sas::hull::resolve_loading(vessel, config);
  const fs::path dir = fs::temp_directory_path() / ("hydro_cache_" + std::to_string(::getpid()));
  sas::io::CacheOptions options = tiny_cache(dir);
  std::size_t progress_calls = 0;
  std::vector<std::string> notices;
  options.progress = [&](std::size_t done, std::size_t total) {
    ++progress_calls;
    EXPECT_LE(done, total);
  };
  options.notice = [&](const std::string& line) { notices.push_back(line); };

  sas::io::CacheOutcome first;
  const sas::strip::HydroDatabase built =
      sas::io::cached_hydro_database(vessel, loading, config, options, &first);
  EXPECT_TRUE(first.built);
  EXPECT_TRUE(first.written);
  EXPECT_GT(progress_calls, 0U);
  EXPECT_EQ(first.path, sas::io::hydro_cache_path(dir, vessel, loading, config));
  EXPECT_TRUE(fs::exists(first.path));

  progress_calls = 0;
  sas::io::CacheOutcome second;
  const sas::strip::HydroDatabase read =
      sas::io::cached_hydro_database(vessel, loading, config, options, &second);
  EXPECT_FALSE(second.built);
  EXPECT_EQ(progress_calls, 0U);
  EXPECT_EQ(read.fingerprint, built.fingerprint);
  EXPECT_EQ(read.grid.omega, built.grid.omega);
  EXPECT_TRUE(notices.empty());

  std::ofstream(first.path, std::ios::trunc) << "corrupt";
  sas::io::CacheOutcome third;
  sas::io::cached_hydro_database(vessel, loading, config, options, &third);
  EXPECT_TRUE(third.built);
  ASSERT_EQ(notices.size(), 1U);
  EXPECT_THAT(notices[0], HasSubstr("cache file " + first.path.string() + " is unusable"));
  EXPECT_THAT(notices[0], HasSubstr("rebuilding"));

  // The simulator's grid: 0.15:1.6:0.025 rad/s (59 values), 0:20:4 kn, 0:180:30 deg, 0:15:5 deg.
  const sas::strip::HydroGrid simulator = sas::io::simulator_hydro_grid(vessel);
  ASSERT_EQ(simulator.omega.size(), 59U);
  EXPECT_EQ(simulator.omega[58], 0.15 + 1.0 * 58 * 0.025);
  EXPECT_EQ(simulator.headings.size(), 7U);
  EXPECT_EQ(simulator.heels.size(), 4U);
  std::error_code ignored;
  fs::remove_all(dir, ignored);
}

// Issue 25 (6): the cache is bounded. With room for 3 files and 4 older databases in it, a new
// build keeps itself and the 2 written last, removes the 2 oldest with a notice each, and
// leaves other files alone.
TEST(HydroCache, KeepsAtMostItsLimitDroppingTheOldest) {
  const sas::hull::Vessel vessel =
      sas::io::load_vessel(std::string(SAS_SOURCE_DIR) + "/config/vessels/c11");
  const sas::hull::LoadingCondition& config = vessel.loading("LC1");
  const sas::hull::ResolvedLoading loading = sas::hull::resolve_loading(vessel, config);
  const fs::path dir =
      fs::temp_directory_path() / ("hydro_cache_bound_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto now = fs::file_time_type::clock::now();
  for (int i = 0; i < 4; ++i) {  // older databases, the oldest first
    const fs::path old = dir / ("old-" + std::to_string(i) + ".hydro");
    std::ofstream(old) << "a database";
    fs::last_write_time(old, now - std::chrono::hours(10 - i));
  }
  std::ofstream(dir / "notes.txt") << "not a database";
  fs::last_write_time(dir / "notes.txt", now - std::chrono::hours(100));
  sas::io::CacheOptions options = tiny_cache(dir);
  options.max_files = 3;
  std::vector<std::string> notices;
  options.notice = [&](const std::string& line) { notices.push_back(line); };
  sas::io::CacheOutcome outcome;
  sas::io::cached_hydro_database(vessel, loading, config, options, &outcome);
  ASSERT_TRUE(outcome.written);
  EXPECT_TRUE(fs::exists(outcome.path));
  EXPECT_FALSE(fs::exists(dir / "old-0.hydro"));
  EXPECT_FALSE(fs::exists(dir / "old-1.hydro"));
  EXPECT_TRUE(fs::exists(dir / "old-2.hydro"));
  EXPECT_TRUE(fs::exists(dir / "old-3.hydro"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  ASSERT_EQ(notices.size(), 2U);
  EXPECT_THAT(notices[0], HasSubstr("cache holds more than 3 databases: removed the oldest " +
                                    (dir / "old-0.hydro").string()));
  std::error_code ignored;
  fs::remove_all(dir, ignored);
}

}  // namespace
