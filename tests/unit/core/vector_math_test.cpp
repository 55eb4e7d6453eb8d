// The block exponential, sine and cosine (sas/core/vector_math.h) against long-double expl,
// sinl and cosl (x87 80-bit, 11 more bits than a double: an independent reference to well
// under an ulp). Tolerance 4 ulp, glibc's documented bound for its vector variants. Covers the
// hull pressure model's arguments (k d from -40 to +10, phases to a few hundred rad), every
// block length up to 9 (the vector paths' tails) and the special values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sas/core/vector_math.h"

namespace sas {
namespace {

constexpr double kUlp = std::numeric_limits<double>::epsilon();

std::vector<double> arguments(double lo, double hi, int count) {
  std::vector<double> x;
  for (int i = 0; i < count; ++i) x.push_back(lo + (hi - lo) * i / (count - 1));
  return x;
}

TEST(VectorMath, ExponentialsWithin4UlpOfLongDouble) {
  const std::vector<double> x = arguments(-40.0, 10.0, 10007);
  std::vector<double> y(x.size());
  exponentials(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const long double reference = expl(static_cast<long double>(x[i]));
    EXPECT_LE(std::abs(static_cast<long double>(y[i]) - reference), 4.0L * kUlp * reference)
        << "x = " << x[i];
  }
}

TEST(VectorMath, SinesAndCosinesWithin4UlpOfLongDouble) {
  const std::vector<double> x = arguments(-300.0, 300.0, 10007);
  std::vector<double> s(x.size()), c(x.size());
  sines(x, s);
  cosines(x, c);
  for (std::size_t i = 0; i < x.size(); ++i) {
    // Near a zero the bound is absolute: 4 ulp of the unit amplitude.
    const long double xs = static_cast<long double>(x[i]);
    EXPECT_LE(std::abs(s[i] - sinl(xs)), 4.0L * kUlp) << "x = " << x[i];
    EXPECT_LE(std::abs(c[i] - cosl(xs)), 4.0L * kUlp) << "x = " << x[i];
  }
}

TEST(VectorMath, EveryBlockLengthAndTheSpecialValues) {
  for (std::size_t n = 0; n <= 9; ++n) {
    std::vector<double> x(n), y(n, -1.0);
    for (std::size_t i = 0; i < n; ++i) x[i] = 0.1 * static_cast<double>(i) - 0.3;
    exponentials(x, y);
    for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(y[i], std::exp(x[i]), 4 * kUlp * y[i]);
  }
  const std::vector<double> special{0.0, -0.0, -1000.0, 1000.0};
  std::vector<double> y(special.size());
  exponentials(special, y);
  EXPECT_EQ(y[0], 1.0);
  EXPECT_EQ(y[1], 1.0);
  EXPECT_EQ(y[2], 0.0);                                      // underflow to zero
  EXPECT_EQ(y[3], std::numeric_limits<double>::infinity());  // overflow
}

}  // namespace
}  // namespace sas
