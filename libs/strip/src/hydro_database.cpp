#include "sas/strip/hydro_database.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "sas/core/check.h"
#include "sas/core/grid_bracket.h"
#include "sas/core/units.h"
#include "sas/hull/hydrostatics.h"
#include "sas/strip/diffraction.h"
#include "sas/strip/rigid_body.h"

namespace sas::strip {

namespace {

void check_increasing(const std::vector<double>& v, const char* name, bool allow_single) {
  SAS_THROW_UNLESS(!v.empty() && (allow_single || v.size() >= 2), "hydro database: grid ", name,
                   " needs at least ", allow_single ? 1 : 2, " values");
  for (std::size_t i = 0; i < v.size(); ++i) {
    SAS_THROW_UNLESS(std::isfinite(v[i]) && (i == 0 || v[i] > v[i - 1]), "hydro database: grid ",
                     name, " must increase, value ", i, " = ", v[i]);
  }
}

void fnv(std::uint64_t& h, const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
}

void fnv(std::uint64_t& h, double v) { fnv(h, &v, sizeof v); }

// The signs the mirror image (y -> -y) gives modes surge .. yaw: sway, roll and yaw change.
constexpr std::array<double, 6> kMirror{1.0, -1.0, 1.0, -1.0, 1.0, -1.0};

// Runs work(0 .. count - 1) on `threads` threads, tasks handed out one at a time; the calling
// thread works too and is the only one that calls done(tasks finished). The first exception
// stops the hand-out and is rethrown here.
void run_in_parallel(std::size_t count, int threads, const std::function<void(std::size_t)>& work,
                     const std::function<void(std::size_t)>& done) {
  std::atomic<std::size_t> next{0}, finished{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&](bool report) {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        work(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = count;
      }
      ++finished;
      if (report) done(finished.load());
    }
  };
  std::vector<std::thread> pool;
  const auto helpers = std::min<std::size_t>(static_cast<std::size_t>(threads) - 1, count);
  for (std::size_t t = 0; t < helpers; ++t) pool.emplace_back(worker, false);
  worker(true);
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

std::vector<double> HydroGrid::signed_heels() const {
  std::vector<double> out;
  if (heels.empty()) return out;
  for (std::size_t i = heels.size() - 1; i > 0; --i) out.push_back(-heels[i]);
  out.insert(out.end(), heels.begin(), heels.end());
  return out;
}

HydrodynamicCoefficients mirrored(const HydrodynamicCoefficients& coefficients) {
  HydrodynamicCoefficients out = coefficients;
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < 6; ++j) {
      if (kMirror[static_cast<std::size_t>(k)] * kMirror[static_cast<std::size_t>(j)] < 0.0) {
        out.added_mass(k, j) = -out.added_mass(k, j);
        out.damping(k, j) = -out.damping(k, j);
      }
    }
  }
  return out;
}

Vector6cd mirrored(const Vector6cd& force) {
  Vector6cd out = force;
  for (int k = 0; k < 6; ++k) {
    if (kMirror[static_cast<std::size_t>(k)] < 0.0) out[k] = -out[k];
  }
  return out;
}

HydrodynamicCoefficients HydroDatabase::radiation_at(double omega_e, double speed,
                                                     double heel) const {
  SAS_THROW_UNLESS(std::isfinite(omega_e) && std::isfinite(speed) && std::isfinite(heel),
                   "hydro database: radiation_at needs a finite frequency, speed and heel, got ",
                   omega_e, " rad/s, ", speed, " m/s, ", heel, " rad");
  const double w = std::abs(omega_e);
  const GridBracket e = bracket(grid.heels, std::abs(heel));
  const GridBracket s = bracket(grid.speeds, speed);
  const GridBracket f = bracket(grid.omega, w);
  HydrodynamicCoefficients out;
  out.omega_e = w;
  out.speed = speed;
  // Terms of zero weight are skipped: on a grid point the stored value comes back exactly.
  for (const auto& [h, wh] : {std::pair{e.lo, 1.0 - e.f}, std::pair{e.hi, e.f}}) {
    for (const auto& [i, wi] : {std::pair{s.lo, 1.0 - s.f}, std::pair{s.hi, s.f}}) {
      for (const auto& [j, wj] : {std::pair{f.lo, 1.0 - f.f}, std::pair{f.hi, f.f}}) {
        const double weight = wh * wi * wj;
        if (weight == 0.0) continue;
        out.added_mass += weight * radiation[h][i][j].added_mass;
        out.damping += weight * radiation[h][i][j].damping;
      }
    }
  }
  return heel < 0.0 ? mirrored(out) : out;
}

namespace {

// Where a signed heel falls on HydroGrid::signed_heels(), without building that grid: a
// negative heel is found on the heels >= 0 and its indices and weight mirrored about heel 0.
GridBracket signed_heel_bracket(const std::vector<double>& heels, double heel) {
  const std::size_t upright = heels.size() - 1;
  if (!(heel < 0.0)) {  // -0.0 is upright
    const GridBracket b = bracket(heels, heel);
    return {upright + b.lo, upright + b.hi, b.f};
  }
  const GridBracket b = bracket(heels, -heel);
  if (b.lo == b.hi) return {upright - b.lo, upright - b.lo, 0.0};
  return {upright - b.hi, upright - b.lo, 1.0 - b.f};
}

// One set of force tables at (omega, heading, speed, heel): linear in each, clamped, the
// heading folded into [0, pi] by the mirror rule F(phi, mu) = S F(-phi, -mu).
Vector6cd interpolate_forces(const HydroGrid& grid, const std::vector<ForceTable>& tables,
                             double omega, double heading, double speed, double heel) {
  SAS_THROW_UNLESS(
      std::isfinite(omega) && std::isfinite(heading) && std::isfinite(speed) && std::isfinite(heel),
      "hydro database: exciting forces need a finite frequency, heading, speed and "
      "heel, got ",
      omega, " rad/s, ", heading, " rad, ", speed, " m/s, ", heel, " rad");
  double mu = std::remainder(heading, 2.0 * kPi);
  const bool mirror = mu < 0.0;
  mu = std::abs(mu);
  const GridBracket e = signed_heel_bracket(grid.heels, mirror ? -heel : heel);
  const GridBracket s = bracket(grid.speeds, speed);
  const GridBracket h = bracket(grid.headings, mu);
  const GridBracket f = bracket(grid.omega, omega);
  Vector6cd out = Vector6cd::Zero();
  for (const auto& [l, wl] : {std::pair{e.lo, 1.0 - e.f}, std::pair{e.hi, e.f}}) {
    for (const auto& [i, wi] : {std::pair{s.lo, 1.0 - s.f}, std::pair{s.hi, s.f}}) {
      for (const auto& [j, wj] : {std::pair{h.lo, 1.0 - h.f}, std::pair{h.hi, h.f}}) {
        for (const auto& [k, wk] : {std::pair{f.lo, 1.0 - f.f}, std::pair{f.hi, f.f}}) {
          const double weight = wl * wi * wj * wk;
          if (weight == 0.0) continue;
          out += weight * tables[l][i][j][k];
        }
      }
    }
  }
  return mirror ? mirrored(out) : out;
}

void check_force_table(const HydroGrid& grid, const ForceTable& table, const char* name,
                       double heel) {
  SAS_THROW_UNLESS(table.size() == grid.speeds.size(), "hydro database: ", name, " at heel ", heel,
                   " rad for ", table.size(), " speeds, the grid has ", grid.speeds.size());
  for (const auto& by_heading : table) {
    SAS_THROW_UNLESS(by_heading.size() == grid.headings.size(), "hydro database: ", name,
                     " at heel ", heel, " rad for ", by_heading.size(), " headings, the grid has ",
                     grid.headings.size());
    for (const auto& by_omega : by_heading) {
      SAS_THROW_UNLESS(by_omega.size() == grid.omega.size(), "hydro database: ", name, " at heel ",
                       heel, " rad has ", by_omega.size(), " frequencies, the grid ",
                       grid.omega.size());
    }
  }
}

void check_force_tables(const HydroGrid& grid, const std::vector<ForceTable>& tables,
                        const char* name) {
  const std::vector<double> heels = grid.signed_heels();
  SAS_THROW_UNLESS(tables.size() == heels.size(), "hydro database: ", name, " for ", tables.size(),
                   " heels, expected ", heels.size(),
                   " (the grid's heels mirrored: -max .. 0 .. max)");
  for (std::size_t i = 0; i < heels.size(); ++i) check_force_table(grid, tables[i], name, heels[i]);
}

void check_grid(const HydroGrid& grid) {
  check_increasing(grid.omega, "omega", false);
  check_increasing(grid.speeds, "speeds", true);
  check_increasing(grid.headings, "headings", true);
  check_increasing(grid.heels, "heels", true);
  SAS_THROW_UNLESS(grid.heels.front() == 0.0,
                   "hydro database: the first heel must be 0 (upright), got ", grid.heels.front(),
                   " rad");
  SAS_THROW_UNLESS(grid.heels.back() < 0.5 * kPi,
                   "hydro database: heels must lie below 90 deg, got ", grid.heels.back(), " rad");
}

}  // namespace

Vector6cd HydroDatabase::froude_krylov_at(double omega, double heading, double speed,
                                          double heel) const {
  return interpolate_forces(grid, froude_krylov, omega, heading, speed, heel);
}

Vector6cd HydroDatabase::diffraction_at(double omega, double heading, double speed,
                                        double heel) const {
  if (!includes_diffraction) return Vector6cd::Zero();
  return interpolate_forces(grid, diffraction, omega, heading, speed, heel);
}

Vector6cd HydroDatabase::excitation_at(double omega, double heading, double speed,
                                       double heel) const {
  return froude_krylov_at(omega, heading, speed, heel) +
         diffraction_at(omega, heading, speed, heel);
}

void HydroDatabase::validate() const {
  check_grid(grid);
  SAS_THROW_UNLESS(sectional.size() == grid.heels.size(), "hydro database: ", sectional.size(),
                   " sectional tables for ", grid.heels.size(), " heel angles");
  for (std::size_t h = 0; h < sectional.size(); ++h) {
    SAS_THROW_UNLESS(sectional[h].heel == grid.heels[h], "hydro database: sectional table ", h,
                     " is for heel ", sectional[h].heel, " rad, the grid's heel ", h, " is ",
                     grid.heels[h], " rad");
  }
  SAS_THROW_UNLESS(radiation.size() == grid.heels.size(), "hydro database: radiation for ",
                   radiation.size(), " heels, the grid has ", grid.heels.size());
  for (std::size_t h = 0; h < radiation.size(); ++h) {
    SAS_THROW_UNLESS(radiation[h].size() == grid.speeds.size(),
                     "hydro database: radiation at heel ", grid.heels[h], " rad for ",
                     radiation[h].size(), " speeds, the grid has ", grid.speeds.size());
    for (const auto& r : radiation[h]) {
      SAS_THROW_UNLESS(r.size() == grid.omega.size(), "hydro database: radiation at heel ",
                       grid.heels[h], " rad has ", r.size(), " frequencies, the grid ",
                       grid.omega.size());
    }
  }
  check_force_tables(grid, froude_krylov, "Froude-Krylov excitation");
  if (includes_diffraction) {
    check_force_tables(grid, diffraction, "diffraction excitation");
  } else {
    SAS_THROW_UNLESS(diffraction.empty(),
                     "hydro database: diffraction forces are present but includes_diffraction "
                     "is false");
  }
  for (const SectionalTable& t : sectional) {
    SAS_THROW_UNLESS(
        t.station_x.size() == t.coefficients.size() && t.station_x.size() == t.immersed_area.size(),
        "hydro database: a sectional table's station arrays differ in size");
    for (std::size_t s = 0; s < t.coefficients.size(); ++s) {
      SAS_THROW_UNLESS(t.immersed_area[s] <= 0.0 || t.coefficients[s].size() == grid.omega.size(),
                       "hydro database: station ", s, " has ", t.coefficients[s].size(),
                       " frequencies, the grid ", grid.omega.size());
    }
  }
}

namespace {

// FNV-1a over the hull's stations and points.
std::uint64_t hull_hash(const hull::Hull& hull) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const hull::Section& s : hull.sections()) {
    fnv(h, s.x);
    for (const hull::SectionLoop& loop : s.loops) {
      for (const hull::SectionPoint& p : loop) {
        fnv(h, p.y);
        fnv(h, p.z);
      }
    }
  }
  return h;
}

std::string hex(std::uint64_t h) {
  std::ostringstream out;
  out << std::hex << h;
  return out.str();
}

}  // namespace

std::string hydro_fingerprint(const hull::Hull& hull, const hull::ResolvedLoading& loading,
                              double roll_radius, double pitch_radius, double yaw_radius) {
  std::uint64_t h = hull_hash(hull);
  fnv(h, loading.mass.mass);
  for (int i = 0; i < 3; ++i) fnv(h, loading.mass.centre_of_gravity[i]);
  fnv(h, roll_radius);
  fnv(h, pitch_radius);
  fnv(h, yaw_radius);
  return hex(h);
}

std::string hydro_geometry_fingerprint(const hull::Hull& hull,
                                       const hull::ResolvedLoading& loading) {
  std::uint64_t h = hull_hash(hull);
  fnv(h, loading.mass.mass);
  fnv(h, loading.mass.centre_of_gravity.x());
  fnv(h, loading.mass.centre_of_gravity.y());
  // G's height moves the free-trim equilibria a little (the horizontal lever of G is
  // x cos(trim) + z sin(trim)): the upright plane, to the millimetre and 1e-5 rad, is part of
  // the key, so a loading whose planes moved is rebuilt.
  fnv(h, std::round(loading.upright.plane.draught_at_midship() * 1e3));
  fnv(h, std::round(loading.upright.plane.trim * 1e5));
  return hex(h);
}

namespace {

// The mass and restoring matrices of `loading` (upright, about O): all a database holds that
// depends on the height of G and the radii of gyration.
void set_mass_properties(HydroDatabase& db, const hull::Vessel& vessel,
                         const hull::ResolvedLoading& loading,
                         const hull::LoadingCondition& config) {
  SAS_THROW_UNLESS(config.roll_radius_of_gyration && config.pitch_radius_of_gyration &&
                       config.yaw_radius_of_gyration,
                   "hydro database: loading condition ", config.name,
                   " needs roll, pitch and yaw radii of gyration");
  const double draught = loading.upright.plane.draught_at_midship();
  const Eigen::Vector3d radii(*config.roll_radius_of_gyration, *config.pitch_radius_of_gyration,
                              *config.yaw_radius_of_gyration);
  db.mass = rigid_body_mass_matrix(rigid_body_mass(loading.mass, draught, radii));
  const hull::Hydrostatics hs = hull::compute_hydrostatics(
      vessel.hull, vessel.water, loading.upright.plane,
      {vessel.particulars.lpp, vessel.particulars.beam}, loading.mass.centre_of_gravity.z());
  db.restoring = restoring_matrix(hs, vessel.water);
  db.fingerprint =
      hydro_fingerprint(vessel.hull, loading, *config.roll_radius_of_gyration,
                        *config.pitch_radius_of_gyration, *config.yaw_radius_of_gyration);
}

}  // namespace

void adapt_mass_properties(HydroDatabase& db, const hull::Vessel& vessel,
                           const hull::ResolvedLoading& loading,
                           const hull::LoadingCondition& config) {
  set_mass_properties(db, vessel, loading, config);
  db.loading = config.name;
  db.validate();
}

HydroDatabase build_hydro_database(const hull::Vessel& vessel, const hull::ResolvedLoading& loading,
                                   const hull::LoadingCondition& config, const HydroGrid& grid,
                                   int threads,
                                   const std::function<void(std::size_t, std::size_t)>& progress) {
  check_grid(grid);
  SAS_THROW_UNLESS(grid.omega.front() > 0.0, "hydro database: frequencies must be > 0 rad/s");
  SAS_THROW_UNLESS(grid.speeds.front() >= 0.0, "hydro database: speeds must be >= 0 m/s");
  SAS_THROW_UNLESS(grid.headings.front() >= 0.0 && grid.headings.back() <= kPi + 1e-12,
                   "hydro database: headings must lie within 0..180 deg");
  SAS_THROW_UNLESS(threads >= 1, "hydro database: threads must be >= 1, got ", threads);
  SAS_THROW_UNLESS(config.roll_radius_of_gyration && config.pitch_radius_of_gyration &&
                       config.yaw_radius_of_gyration,
                   "hydro database: loading condition ", config.name,
                   " needs roll, pitch and yaw radii of gyration");
  const hull::Hull& hull = vessel.hull;
  const Water& water = vessel.water;
  HydroDatabase db;
  db.vessel = vessel.name;
  db.loading = config.name;
  db.grid = grid;
  db.water = water;
  db.fingerprint =
      hydro_fingerprint(hull, loading, *config.roll_radius_of_gyration,
                        *config.pitch_radius_of_gyration, *config.yaw_radius_of_gyration);
  const std::size_t n_heel = grid.heels.size(), n_speed = grid.speeds.size();
  const std::size_t n_heading = grid.headings.size(), n_omega = grid.omega.size();
  // Steps: a sectional solve per station and heel, the STF sums per heel, and the exciting
  // forces per heel and heading.
  const std::size_t steps = n_heel * hull.sections().size() + n_heel + n_heel * n_heading;
  std::size_t done = 0;
  auto report = [&](std::size_t extra) {
    if (progress) progress(done + extra, steps);
  };

  // Sectional tables and the radiation potentials (for the diffraction forces, kept in memory
  // only) on the water plane of the free-floating hull at each heel.
  std::vector<hull::WaterPlane> planes;
  std::vector<SectionalPotentials> potentials(n_heel);
  for (std::size_t h = 0; h < n_heel; ++h) {
    const double heel = grid.heels[h];
    planes.push_back(heel == 0.0 ? loading.upright.plane
                                 : hull::solve_equilibrium(hull, water, loading.mass, heel).plane);
    db.sectional.push_back(compute_sectional_table(
        hull, planes[h], water, grid.omega, grid.frank, threads,
        [&](std::size_t d, std::size_t) { report(d); }, &potentials[h]));
    done += hull.sections().size();
  }

  // Global radiation coefficients at each heel and speed over the encounter-frequency grid:
  // only STF sums over the tables above, cheap.
  db.radiation.assign(n_heel, RadiationTable(n_speed));
  for (std::size_t h = 0; h < n_heel; ++h) {
    for (double w : grid.omega) {
      const auto stations = db.sectional[h].stations_at(w);  // once per frequency
      for (std::size_t s = 0; s < n_speed; ++s) {
        db.radiation[h][s].push_back(
            strip_theory_coefficients(stations, hull.weights(), w, grid.speeds[s]));
      }
    }
    ++done;
    report(0);
  }

  // Exciting forces at every signed heel, speed, heading and frequency: Froude-Krylov
  // (independent of the speed, the sectional terms computed once) and diffraction (the
  // potentials at omega_e, or at w itself for DiffractionFrequency::kWave: a grid point). One
  // task per heel >= 0 and heading; a heeled task also computes the mirrored waves (-mu), which
  // give the tables at -phi by the mirror rule.
  const std::size_t upright = grid.upright_signed_heel();
  const double draught = loading.upright.plane.draught_at_midship();
  db.froude_krylov.assign(2 * n_heel - 1,
                          ForceTable(n_speed, std::vector<std::vector<Vector6cd>>(
                                                  n_heading, std::vector<Vector6cd>(n_omega))));
  db.diffraction = db.froude_krylov;
  auto excite = [&](std::size_t task) {
    const std::size_t h = task / n_heading, j = task % n_heading;
    for (const double side : {1.0, -1.0}) {
      if (h == 0 && side < 0.0) break;  // upright, -mu is the heading fold itself
      const double mu = side * grid.headings[j];
      const std::size_t l = side > 0.0 ? upright + h : upright - h;
      for (std::size_t k = 0; k < n_omega; ++k) {
        const double w = grid.omega[k];
        const WaveEncounter still{w, mu, 0.0};
        // Upright as schema 2 did it (even keel at the midship draught), heeled on the plane.
        const auto sections = h == 0
                                  ? froude_krylov_sections(hull, draught, still, water.gravity)
                                  : froude_krylov_sections(hull, planes[h], still, water.gravity);
        const Vector6cd froude_krylov = froude_krylov_forces(hull, sections, water);
        // Waves that ride with the ship (omega_e = 0 exactly) excite no oscillation; the
        // sectional terms of the others in one pass over the stations.
        std::vector<std::size_t> moving;
        std::vector<double> speeds;
        for (std::size_t s = 0; s < n_speed; ++s) {
          db.froude_krylov[l][s][j][k] = side > 0.0 ? froude_krylov : mirrored(froude_krylov);
          db.diffraction[l][s][j][k] = Vector6cd::Zero();
          if (WaveEncounter{w, mu, grid.speeds[s]}.encounter_frequency(water.gravity) == 0.0)
            continue;
          moving.push_back(s);
          speeds.push_back(grid.speeds[s]);
        }
        if (moving.empty()) continue;
        const auto at_speeds = diffraction_sections_at_speeds(
            potentials[h], w, mu, speeds, water.gravity, grid.diffraction_frequency);
        for (std::size_t m = 0; m < moving.size(); ++m) {
          const std::size_t s = moving[m];
          const Vector6cd diffraction =
              diffraction_forces(hull, at_speeds[m], WaveEncounter{w, mu, speeds[m]}, water);
          db.diffraction[l][s][j][k] = side > 0.0 ? diffraction : mirrored(diffraction);
        }
      }
    }
  };
  run_in_parallel(n_heel * n_heading, threads, excite, report);
  done += n_heel * n_heading;
  report(0);
  db.includes_diffraction = true;
  set_mass_properties(db, vessel, loading, config);
  db.validate();
  return db;
}

}  // namespace sas::strip
