#include "sas/core/vector_math.h"

#include <cmath>
#include <cstddef>

#if defined(__x86_64__) && defined(__GLIBC__) && defined(SAS_HAVE_LIBMVEC)
#include <immintrin.h>

#include "vector_math_avx2.h"

// glibc's 2-lane SSE variants (the x86-64 vector function ABI's names, b = SSE); the 4-lane
// AVX2 ones are called from vector_math_avx2.cpp.
extern "C" {
__m128d _ZGVbN2v_exp(__m128d);
__m128d _ZGVbN2v_sin(__m128d);
__m128d _ZGVbN2v_cos(__m128d);
}

namespace sas {
namespace {

using vector_math::Function;

bool have_avx2() noexcept {
  static const bool have = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return have;
}

std::size_t apply_sse(Function f, const double* x, double* out, std::size_t n) noexcept {
  std::size_t i = 0;
  for (; i + 2 <= n; i += 2) {
    const __m128d v = _mm_loadu_pd(x + i);
    _mm_storeu_pd(out + i, f == Function::kExp   ? _ZGVbN2v_exp(v)
                           : f == Function::kSin ? _ZGVbN2v_sin(v)
                                                 : _ZGVbN2v_cos(v));
  }
  return i;
}

void apply(Function f, std::span<const double> x, std::span<double> out) noexcept {
  const std::size_t n = x.size();
  std::size_t i = have_avx2() ? vector_math::apply_avx2(f, x.data(), out.data(), n)
                              : apply_sse(f, x.data(), out.data(), n);
  for (; i < n; ++i)
    out[i] = f == Function::kExp   ? std::exp(x[i])
             : f == Function::kSin ? std::sin(x[i])
                                   : std::cos(x[i]);
}

}  // namespace

void exponentials(std::span<const double> x, std::span<double> out) noexcept {
  apply(Function::kExp, x, out);
}
void sines(std::span<const double> x, std::span<double> out) noexcept {
  apply(Function::kSin, x, out);
}
void cosines(std::span<const double> x, std::span<double> out) noexcept {
  apply(Function::kCos, x, out);
}

}  // namespace sas

#else

namespace sas {

void exponentials(std::span<const double> x, std::span<double> out) noexcept {
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = std::exp(x[i]);
}
void sines(std::span<const double> x, std::span<double> out) noexcept {
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = std::sin(x[i]);
}
void cosines(std::span<const double> x, std::span<double> out) noexcept {
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = std::cos(x[i]);
}

}  // namespace sas

#endif
