// The AVX2 lanes of sas/core/vector_math.h, in their own translation unit compiled with
// -mavx2 -mfma (so that the 256-bit vector ABI of glibc's variants is the unit's own, for
// clang as for gcc) and called only where the CPU has AVX2 and FMA. Private to libs/core.
#pragma once

#include <cstddef>

namespace sas::vector_math {

enum class Function { kExp, kSin, kCos };

/// out[i] = f(x[i]) for the first multiple of 4 of the n values; returns how many it did.
std::size_t apply_avx2(Function f, const double* x, double* out, std::size_t n) noexcept;

}  // namespace sas::vector_math
