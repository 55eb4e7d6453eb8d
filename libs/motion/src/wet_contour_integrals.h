// The Smith correction's integrals over a heeled section's contour below the calm surface
// (sas/motion/hull_pressure_model.h): the wet edges, and the exact integrals of e^{kZ + i ks Y}
// and of 1 + i ks Y with the contour normal along them. Private to libs/motion.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "sas/hull/section.h"

namespace sas::motion::wet_contour {

// A contour edge below Z = 0 of a heeled section, from (y0, z0) to (y0 + dy, z0 + dz);
// `follows` when it starts where the previous edge ended (no cut in between).
struct WetEdge {
  double y0, z0, dy, dz;
  bool follows;
};

// The edges of `section` heeled by `heel` about O that lie below Z = 0, cut at Z = 0. Loops
// are counter-clockwise, so the inward normal times dl is (-dz, dy).
void wet_edges(const hull::Section& section, double draught, double heel,
               std::vector<WetEdge>& out);

// Over the wet edges, for every component n at once: (int g N_Y dl, int g N_Z dl,
// int g (Y N_Z - Z N_Y) dl) for g = e^{k_n Z + i ks_n Y}, exactly: along an edge the exponent is
// linear in the edge parameter t, so g = e^{alpha + beta t} integrates in closed form. g at an
// edge's end is carried to the next edge's start, so a contour costs one complex exponential
// per cut, not per edge. The components are the inner loop, so that the exponentials, sines
// and cosines go in blocks (sas/core/vector_math.h). Writes out[(part * 3 + m) * N + n], part
// 0 the real and 1 the imaginary part of integral m.
class ExponentialIntegrals {
 public:
  ExponentialIntegrals(std::span<const double> k, std::span<const double> ks)
      : k_(k), ks_(ks), scratch_(11 * k.size()) {}
  void integrate(std::span<const WetEdge> edges, double* out);

 private:
  // magnitude = e^{real_exponent}, (cosine, sine) of phase.
  static void cis(std::size_t n, const double* real_exponent, const double* phase,
                  double* magnitude, double* cosine, double* sine);
  // E0 = int_0^1 e^{b t} dt and E1 = int_0^1 t e^{b t} dt by their series, b = br + i bi.
  static void series_moments(double br, double bi, double& e0r, double& e0i, double& e1r,
                             double& e1i);

  std::span<const double> k_, ks_;
  std::vector<double> scratch_;
};

// The same integrals for g = 1 + i ks Y, exactly (polynomial in t). Each is R + i ks I with R
// and I real and independent of the component, so a station's sum over the components of
// Re{q_n (R + i ks_n I)} is R zeta + I h_Y (zeta = sum Re q_n, h_Y = -sum ks_n Im q_n): the
// table keeps R (out[0..2]) and I (out[3..5]) once per heel, not per component.
std::array<double, 6> polynomial_integrals(std::span<const WetEdge> edges);

}  // namespace sas::motion::wet_contour
