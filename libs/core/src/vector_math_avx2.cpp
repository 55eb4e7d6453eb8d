#include "vector_math_avx2.h"

#include <immintrin.h>

// glibc's 4-lane AVX2 variants (the x86-64 vector function ABI's names, d = AVX2).
extern "C" {
__m256d _ZGVdN4v_exp(__m256d);
__m256d _ZGVdN4v_sin(__m256d);
__m256d _ZGVdN4v_cos(__m256d);
}

namespace sas::vector_math {

std::size_t apply_avx2(Function f, const double* x, double* out, std::size_t n) noexcept {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m256d v = _mm256_loadu_pd(x + i);
    _mm256_storeu_pd(out + i, f == Function::kExp   ? _ZGVdN4v_exp(v)
                              : f == Function::kSin ? _ZGVdN4v_sin(v)
                                                    : _ZGVdN4v_cos(v));
  }
  return i;
}

}  // namespace sas::vector_math
