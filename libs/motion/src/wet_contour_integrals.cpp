#include "wet_contour_integrals.h"

#include <algorithm>
#include <cmath>

#include "sas/core/vector_math.h"

namespace sas::motion::wet_contour {

namespace {

struct ContourPoint {
  double y, z;
};

}  // namespace

void wet_edges(const hull::Section& section, double draught, double heel,
               std::vector<WetEdge>& out) {
  const double c = std::cos(heel), s = std::sin(heel);
  out.clear();
  for (const hull::SectionLoop& loop : section.loops) {
    bool previous_whole = false;  // the previous edge of this loop was kept uncut at its end
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const hull::SectionPoint& a = loop[i];
      const hull::SectionPoint& b = loop[(i + 1) % loop.size()];
      ContourPoint p0{a.y * c - (a.z - draught) * s, a.y * s + (a.z - draught) * c};
      ContourPoint p1{b.y * c - (b.z - draught) * s, b.y * s + (b.z - draught) * c};
      if (p0.z >= 0.0 && p1.z >= 0.0) {
        previous_whole = false;
        continue;
      }
      const bool follows = previous_whole && p0.z <= 0.0;
      previous_whole = p1.z <= 0.0;
      if (p0.z > 0.0 || p1.z > 0.0) {
        const double t = p0.z / (p0.z - p1.z);
        const ContourPoint cut{p0.y + t * (p1.y - p0.y), 0.0};
        (p0.z > 0.0 ? p0 : p1) = cut;
      }
      out.push_back({p0.y, std::min(p0.z, 0.0), p1.y - p0.y,
                     std::min(p1.z, 0.0) - std::min(p0.z, 0.0), follows});
    }
  }
}

void ExponentialIntegrals::integrate(std::span<const WetEdge> edges, double* out) {
  const std::size_t n_waves = k_.size();
  double* start_re = &scratch_[0];
  double* start_im = start_re + n_waves;
  double* real_exponent = start_im + n_waves;
  double* phase = real_exponent + n_waves;
  double* magnitude = phase + n_waves;
  double* cosine = magnitude + n_waves;
  double* sine = cosine + n_waves;
  double* i0_re = sine + n_waves;
  double* i0_im = i0_re + n_waves;
  double* i1_re = i0_im + n_waves;
  double* i1_im = i1_re + n_waves;
  std::fill(out, out + 6 * n_waves, 0.0);
  for (const WetEdge& e : edges) {
    if (!e.follows) {  // g at a cut's start: e^{k z0 + i ks y0}
      for (std::size_t n = 0; n < n_waves; ++n) {
        real_exponent[n] = k_[n] * e.z0;
        phase[n] = ks_[n] * e.y0;
      }
      cis(n_waves, real_exponent, phase, magnitude, cosine, sine);
      for (std::size_t n = 0; n < n_waves; ++n) {
        start_re[n] = magnitude[n] * cosine[n];
        start_im[n] = magnitude[n] * sine[n];
      }
    }
    // e^beta, beta = (k dz, ks dy), and the moments E0 = int e^{beta t} dt and
    // E1 = int t e^{beta t} dt, in closed form here and by series where |beta| < 0.1.
    for (std::size_t n = 0; n < n_waves; ++n) {
      real_exponent[n] = k_[n] * e.dz;
      phase[n] = ks_[n] * e.dy;
    }
    cis(n_waves, real_exponent, phase, magnitude, cosine, sine);
    // In real arithmetic: a std::complex product carries the NaN-recovery branches of C
    // Annex G and a division a call to __divdc3, and neither vectorises.
    for (std::size_t n = 0; n < n_waves; ++n) {
      const double br = real_exponent[n], bi = phase[n];
      const double xr = magnitude[n] * cosine[n], xi = magnitude[n] * sine[n];  // e^b
      const double norm = br * br + bi * bi;
      const double ur = br / norm, ui = -bi / norm;             // 1 / b
      const double vr = ur * ur - ui * ui, vi = 2.0 * ur * ui;  // 1 / b^2
      const double tr = xr * (br - 1.0) - xi * bi + 1.0, ti = xr * bi + xi * (br - 1.0);
      double s0r, s0i, s1r, s1i;
      series_moments(br, bi, s0r, s0i, s1r, s1i);
      // Both forms, then a choice: a branch per component would not vectorise.
      const bool small = norm < 0.01;
      const double e0r = small ? s0r : (xr - 1.0) * ur - xi * ui;
      const double e0i = small ? s0i : (xr - 1.0) * ui + xi * ur;
      const double e1r = small ? s1r : tr * vr - ti * vi;
      const double e1i = small ? s1i : tr * vi + ti * vr;
      const double sr = start_re[n], si = start_im[n];
      i0_re[n] = sr * e0r - si * e0i;  // int g dt
      i0_im[n] = sr * e0i + si * e0r;
      i1_re[n] = sr * e1r - si * e1i;  // int t g dt
      i1_im[n] = sr * e1i + si * e1r;
      start_re[n] = sr * xr - si * xi;  // g at the edge's end
      start_im[n] = sr * xi + si * xr;
    }
    const double moment0 = e.y0 * e.dy + e.z0 * e.dz, moment1 = e.dy * e.dy + e.dz * e.dz;
    for (std::size_t n = 0; n < n_waves; ++n) {
      out[0 * n_waves + n] += i0_re[n] * -e.dz;
      out[1 * n_waves + n] += i0_re[n] * e.dy;
      out[2 * n_waves + n] += i0_re[n] * moment0 + i1_re[n] * moment1;
      out[3 * n_waves + n] += i0_im[n] * -e.dz;
      out[4 * n_waves + n] += i0_im[n] * e.dy;
      out[5 * n_waves + n] += i0_im[n] * moment0 + i1_im[n] * moment1;
    }
  }
}

void ExponentialIntegrals::cis(std::size_t n, const double* real_exponent, const double* phase,
                               double* magnitude, double* cosine, double* sine) {
  exponentials({real_exponent, n}, {magnitude, n});
  cosines({phase, n}, {cosine, n});
  sines({phase, n}, {sine, n});
}

// E0 = sum b^n / (n + 1)!, E1 = sum b^n / (n! (n + 2)), by Horner, to b^7: for |b| < 0.1
// the remainder is under 0.1^8 / 8! ~ 3e-13, where the closed forms (e^b - 1)/b and
// (e^b (b - 1) + 1)/b^2 lose to cancellation (at most ~2e-14 above it). b = br + i bi.
void ExponentialIntegrals::series_moments(double br, double bi, double& e0r, double& e0i,
                                          double& e1r, double& e1i) {
  static constexpr std::array<double, 8> c0{1.0,       1.0 / 2,   1.0 / 6,    1.0 / 24,
                                            1.0 / 120, 1.0 / 720, 1.0 / 5040, 1.0 / 40320};
  static constexpr std::array<double, 8> c1{1.0 / 2,   1.0 / 3,   1.0 / 8,    1.0 / 30,
                                            1.0 / 144, 1.0 / 840, 1.0 / 5760, 1.0 / 45360};
  e0r = c0[7];
  e0i = 0.0;
  e1r = c1[7];
  e1i = 0.0;
  for (std::size_t n = 7; n-- > 0;) {
    const double a0r = e0r * br - e0i * bi + c0[n], a0i = e0r * bi + e0i * br;
    const double a1r = e1r * br - e1i * bi + c1[n], a1i = e1r * bi + e1i * br;
    e0r = a0r;
    e0i = a0i;
    e1r = a1r;
    e1i = a1i;
  }
}

std::array<double, 6> polynomial_integrals(std::span<const WetEdge> edges) {
  std::array<double, 6> out{};
  for (const WetEdge& e : edges) {
    const double mid_y = e.y0 + 0.5 * e.dy;  // int y dt
    const double c0 = e.y0 * e.dy + e.z0 * e.dz, c1 = e.dy * e.dy + e.dz * e.dz;
    out[0] -= e.dz;
    out[1] += e.dy;
    out[2] += c0 + 0.5 * c1;
    out[3] -= e.dz * mid_y;
    out[4] += e.dy * mid_y;
    // int (y0 + t dy) (c0 + c1 t) dt
    out[5] += e.y0 * c0 + 0.5 * (e.y0 * c1 + e.dy * c0) + e.dy * c1 / 3.0;
  }
  return out;
}

}  // namespace sas::motion::wet_contour
