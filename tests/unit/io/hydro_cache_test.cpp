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

namespace {

// The largest difference between two tables of complex forces or coefficients, relative to
// the largest magnitude in the first.
template <typename Matrix>
double relative_difference(const std::vector<Matrix>& a, const std::vector<Matrix>& b) {
  double difference = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    difference = std::max(difference, (a[i] - b[i]).cwiseAbs().maxCoeff());
    largest = std::max(largest, a[i].cwiseAbs().maxCoeff());
  }
  return difference / largest;
}

// Issue 25 (6): each distinct GM or KG built a new database. A loading that differs only in the
// height of G (GM 1.973 -> 1.2 m) and a radius of gyration takes the cached tables of the first
// (read, not built: no progress, the file named), and is the database a build for it gives:
// the mass and restoring matrices its own (to 1e-12), and every radiation coefficient and
// exciting force, upright and at 10 deg of heel, within 1e-4 of the largest. The tables are
// about the body-frame origin on the equilibrium planes; G's height moves those only through the
// free trim (G's horizontal lever x cos(trim) + z sin(trim)), by less than the key's 1 mm and
// 1e-5 rad, which changed the tables by 2.6e-5 of the largest here: 190 times inside issue
// 20's 0.5 % accuracy bound on the database, and far inside strip theory's own 10-15 %.
TEST(HydroCache, ALoadingThatDiffersOnlyInTheHeightOfGReusesTheTables) {
  const sas::hull::Vessel vessel =
      sas::io::load_vessel(std::string(SAS_SOURCE_DIR) + "/config/vessels/c11");
  const sas::hull::LoadingCondition& first_config = vessel.loading("LC1");
  sas::hull::LoadingCondition second_config = first_config;
  second_config.name = "LC1 low GM";
  second_config.kg.reset();
  second_config.gm = 1.2;
  second_config.roll_radius_of_gyration = *first_config.roll_radius_of_gyration + 1.0;
  const sas::hull::ResolvedLoading first = sas::hull::resolve_loading(vessel, first_config);
  const sas::hull::ResolvedLoading second = sas::hull::resolve_loading(vessel, second_config);
  ASSERT_NE(first.mass.centre_of_gravity.z(), second.mass.centre_of_gravity.z());
  const fs::path dir = fs::temp_directory_path() / ("hydro_reuse_" + std::to_string(::getpid()));
  sas::io::CacheOptions options = tiny_cache(dir);
  options.grid->heels = {0.0, sas::deg_to_rad(10.0)};
  sas::io::CacheOutcome built_first;
  sas::io::cached_hydro_database(vessel, first, first_config, options, &built_first);
  ASSERT_TRUE(built_first.built);

  std::size_t progress_calls = 0;
  options.progress = [&](std::size_t, std::size_t) { ++progress_calls; };
  sas::io::CacheOutcome reused_outcome;
  const sas::strip::HydroDatabase reused =
      sas::io::cached_hydro_database(vessel, second, second_config, options, &reused_outcome);
  EXPECT_FALSE(reused_outcome.built);
  EXPECT_EQ(reused_outcome.reused_from, built_first.path);
  EXPECT_EQ(progress_calls, 0U);
  EXPECT_EQ(reused.loading, "LC1 low GM");

  const sas::strip::HydroDatabase direct =
      sas::strip::build_hydro_database(vessel, second, second_config, *options.grid, 2);
  EXPECT_EQ(reused.fingerprint, direct.fingerprint);
  EXPECT_LE((reused.mass - direct.mass).cwiseAbs().maxCoeff(),
            1e-12 * direct.mass.cwiseAbs().maxCoeff());
  EXPECT_LE((reused.restoring - direct.restoring).cwiseAbs().maxCoeff(),
            1e-12 * direct.restoring.cwiseAbs().maxCoeff());
  double worst = 0.0;
  for (std::size_t h = 0; h < direct.radiation.size(); ++h) {
    for (std::size_t s = 0; s < direct.radiation[h].size(); ++s) {
      std::vector<sas::strip::Matrix6d> a, b, ra, rb;
      for (std::size_t k = 0; k < direct.radiation[h][s].size(); ++k) {
        a.push_back(direct.radiation[h][s][k].added_mass);
        b.push_back(reused.radiation[h][s][k].added_mass);
        ra.push_back(direct.radiation[h][s][k].damping);
        rb.push_back(reused.radiation[h][s][k].damping);
      }
      worst = std::max({worst, relative_difference(a, b), relative_difference(ra, rb)});
    }
  }
  for (std::size_t l = 0; l < direct.froude_krylov.size(); ++l) {
    for (std::size_t s = 0; s < direct.froude_krylov[l].size(); ++s) {
      for (std::size_t j = 0; j < direct.froude_krylov[l][s].size(); ++j) {
        worst = std::max(
            {worst,
             relative_difference(direct.froude_krylov[l][s][j], reused.froude_krylov[l][s][j]),
             relative_difference(direct.diffraction[l][s][j], reused.diffraction[l][s][j])});
      }
    }
  }
  std::printf("reused tables against a build for the new height of G: %.3g of the largest\n",
              worst);
  EXPECT_LE(worst, 1e-4);
  // The restoring in roll is the new loading's: rho g V GM.
  EXPECT_NEAR(reused.restoring(3, 3) / direct.restoring(3, 3), 1.0, 1e-12);
  std::error_code ignored;
  fs::remove_all(dir, ignored);
}

}  // namespace
