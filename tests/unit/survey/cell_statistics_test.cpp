// The cell statistics against values worked by hand (and NumPy's default percentile, Hyndman and
// Fan's definition 7, for the same samples): exact to rounding (1e-12).
#include "sas/survey/cell_statistics.h"

#include <gtest/gtest.h>

namespace sas::survey {
namespace {

TEST(CellStatistics, PercentileIsLinearBetweenOrderStatistics) {
  // numpy.percentile([4, 1, 3, 2], 95) = 3.85: h = 3 * 0.95 = 2.85 between x_2 = 3 and x_3 = 4.
  EXPECT_NEAR(percentile({4.0, 1.0, 3.0, 2.0}, 0.95), 3.85, 1e-12);
  // Three realisations (the bundled campaign): h = 1.9 between 10 and 30: 28.
  EXPECT_NEAR(percentile({30.0, 5.0, 10.0}, 0.95), 28.0, 1e-12);
  EXPECT_NEAR(percentile({7.0}, 0.95), 7.0, 1e-12);
  EXPECT_NEAR(percentile({1.0, 2.0}, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(percentile({1.0, 2.0}, 1.0), 2.0, 1e-12);
}

TEST(CellStatistics, WorstMeanExceedanceAndEarliestFirstExceedance) {
  const std::vector<double> maxima{12.0, 27.5, 25.0};
  const std::vector<std::optional<double>> first{std::nullopt, 310.0, 450.0};
  const std::vector<double> thresholds{15.0, 25.0, 35.0};
  const CellStatistics s = cell_statistics(maxima, first, thresholds);
  EXPECT_DOUBLE_EQ(s.max_deg, 27.5);
  EXPECT_NEAR(s.mean_deg, 64.5 / 3.0, 1e-12);
  EXPECT_NEAR(s.p95_deg, 25.0 + 0.9 * 2.5, 1e-12);  // h = 1.9 between 25 and 27.5
  ASSERT_EQ(s.exceedance_probability.size(), 3U);
  EXPECT_NEAR(s.exceedance_probability[0], 2.0 / 3.0, 1e-12);  // 27.5 and 25 exceed 15
  EXPECT_NEAR(s.exceedance_probability[1], 1.0 / 3.0, 1e-12);  // 25 does not exceed 25
  EXPECT_NEAR(s.exceedance_probability[2], 0.0, 1e-12);
  ASSERT_TRUE(s.first_exceedance_s.has_value());
  EXPECT_DOUBLE_EQ(*s.first_exceedance_s, 310.0);
  EXPECT_FALSE(cell_statistics(std::vector<double>{3.0},
                               std::vector<std::optional<double>>{std::nullopt}, thresholds)
                   .first_exceedance_s.has_value());
}

}  // namespace
}  // namespace sas::survey
