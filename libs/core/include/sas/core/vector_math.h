// e^x, sin x and cos x for a block of values at once: the hull pressure model's decay factors
// e^{k_n d} (one per wave component and station at every force evaluation, a third of a
// roll-risk member's time with one std::exp each) and its Smith-table integrals.
//
// On x86-64 glibc these call glibc's vector maths library (libmvec: 4 lanes with AVX2 where
// the CPU has it, else 2 with SSE), within 4 ulp of the correctly rounded value as glibc
// documents for these variants (sin and cos for |x| up to 1e8 at least; they are called with
// arguments under 1e3 here); elsewhere std::exp, std::sin and std::cos. A library's
// polynomials, not our own.
#pragma once

#include <span>

namespace sas {

/// out[i] = e^{x[i]}; `out` at least as long as `x`. No allocation.
void exponentials(std::span<const double> x, std::span<double> out) noexcept;
/// out[i] = sin x[i]; `out` at least as long as `x`. No allocation.
void sines(std::span<const double> x, std::span<double> out) noexcept;
/// out[i] = cos x[i]; `out` at least as long as `x`. No allocation.
void cosines(std::span<const double> x, std::span<double> out) noexcept;

}  // namespace sas
