#include "sas/hull/chunked_section.h"

#include <algorithm>

#include "sas/core/cpu_clones.h"

namespace sas::hull {

ChunkedSection::ChunkedSection(const Section& section, int run_length) : section_(section) {
  const std::size_t per_run = static_cast<std::size_t>(std::max(run_length, 1));
  for (const SectionLoop& loop : section_.loops) {
    const std::size_t n = loop.size();
    if (n < 3) continue;
    const std::size_t loop_start = points_.size();
    GreenSums sums;
    for (std::size_t i = 0; i <= n; ++i) {
      const SectionPoint& b = loop[i % n];  // the first point again closes the loop
      if (i > 0) {
        const SectionPoint& a = loop[i - 1];
        const double cross = a.y * b.z - b.y * a.z;
        sums.cross += cross;
        sums.cross_y += (a.y + b.y) * cross;
        sums.cross_z += (a.z + b.z) * cross;
      }
      points_.push_back({b.y, b.z});
      prefix_.push_back(sums);
    }
    for (std::size_t first = 0; first < n; first += per_run) {
      Run run;
      run.first_point = loop_start + first;
      run.edges = std::min(per_run, n - first);
      const Point* p = &points_[run.first_point];
      run.y_min = run.y_max = p[0].y;
      run.z_min = run.z_max = p[0].z;
      for (std::size_t k = 1; k <= run.edges; ++k) {
        run.y_min = std::min(run.y_min, p[k].y);
        run.y_max = std::max(run.y_max, p[k].y);
        run.z_min = std::min(run.z_min, p[k].z);
        run.z_max = std::max(run.z_max, p[k].z);
      }
      runs_.push_back(run);
    }
  }
}

SAS_CPU_CLONES SubmergedArea
ChunkedSection::clip(const SectionWaterline& waterline) const noexcept {
  const double ny = waterline.normal_y, nz = waterline.normal_z, c = waterline.offset;
  const double ty = nz, tz = -ny;
  GreenSums wet;  // over the wet edges and edge parts
  // Signed crossings (+1 entering the water, -1 leaving it): sums of sign s and sign s^2, s the
  // crossing's position along the waterline.
  double crossing_s = 0.0, crossing_s2 = 0.0;
  const auto add = [&wet](const GreenSums& g, double sign) {
    wet.cross += sign * g.cross;
    wet.cross_y += sign * g.cross_y;
    wet.cross_z += sign * g.cross_z;
  };
  const auto add_edge = [&wet](double ya, double za, double yb, double zb) {
    const double cross = ya * zb - yb * za;
    wet.cross += cross;
    wet.cross_y += (ya + yb) * cross;
    wet.cross_z += (za + zb) * cross;
  };
  for (const Run& run : runs_) {
    const GreenSums* sums = &prefix_[run.first_point];
    const double highest =
        ny * (ny > 0.0 ? run.y_max : run.y_min) + nz * (nz > 0.0 ? run.z_max : run.z_min);
    if (highest < c) {  // wholly wet
      add(sums[run.edges], 1.0);
      add(sums[0], -1.0);
      continue;
    }
    const double lowest =
        ny * (ny > 0.0 ? run.y_min : run.y_max) + nz * (nz > 0.0 ? run.z_min : run.z_max);
    if (lowest >= c) continue;  // wholly dry
    // Crossed: a wet stretch from vertex i to vertex j adds sums[j] - sums[i]; the cut edges
    // add their wet parts.
    const Point* p = &points_[run.first_point];
    double da = c - (ny * p[0].y + nz * p[0].z);
    bool wet_a = da > 0.0;
    if (wet_a) add(sums[0], -1.0);
    for (std::size_t e = 0; e < run.edges; ++e) {
      const double db = c - (ny * p[e + 1].y + nz * p[e + 1].z);
      const bool wet_b = db > 0.0;
      if (wet_a != wet_b) {
        const double f = da / (da - db);
        const double yc = p[e].y + f * (p[e + 1].y - p[e].y);
        const double zc = p[e].z + f * (p[e + 1].z - p[e].z);
        const double s = ty * yc + tz * zc;
        if (wet_a) {  // leaves the water: the stretch ends at vertex e
          add(sums[e], 1.0);
          add_edge(p[e].y, p[e].z, yc, zc);
          crossing_s -= s;
          crossing_s2 -= s * s;
        } else {  // enters it: a stretch starts at vertex e + 1
          add_edge(yc, zc, p[e + 1].y, p[e + 1].z);
          add(sums[e + 1], -1.0);
          crossing_s += s;
          crossing_s2 += s * s;
        }
        wet_a = wet_b;
      }
      da = db;
    }
    if (wet_a) add(sums[run.edges], 1.0);
  }
  // Chords along the waterline p(s) = c n + s t: the antiderivatives of the origin-based
  // integrands, summed over the signed crossings.
  SubmergedArea out;
  out.area = 0.5 * wet.cross - 0.5 * c * crossing_s;
  out.first_moment_y = wet.cross_y / 6.0 - c / 6.0 * (2.0 * c * ny * crossing_s + ty * crossing_s2);
  out.first_moment_z = wet.cross_z / 6.0 - c / 6.0 * (2.0 * c * nz * crossing_s + tz * crossing_s2);
  return out;
}

}  // namespace sas::hull
