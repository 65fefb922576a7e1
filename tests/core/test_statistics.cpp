#include <gtest/gtest.h>

#include <vector>

#include "core/statistics.hpp"

using usv::core::quantile;
using usv::core::quantile_of_sorted;

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  const std::vector<double> sorted{1.0, 2.0, 3.0, 4.0, 5.0};
  EXPECT_DOUBLE_EQ(quantile_of_sorted(sorted, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_of_sorted(sorted, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile_of_sorted(sorted, 1.0), 5.0);
  // Position 0.9 * 4 = 3.6: 60 % of the way from the 4th value to the 5th.
  EXPECT_DOUBLE_EQ(quantile_of_sorted(sorted, 0.9), 4.6);
}

TEST(Quantile, OfUnsortedValuesEqualsThatOfTheSortedCopy) {
  const std::vector<double> values{9.0, -1.0, 4.0, 0.5, 7.0, 2.0};
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  for (double q : {0.0, 0.25, 0.5, 0.99, 1.0})
    EXPECT_DOUBLE_EQ(quantile(values, q), quantile_of_sorted(sorted, q)) << "q = " << q;
}

TEST(Quantile, OfOneValueIsThatValueAndOfNoneIsZero) {
  EXPECT_DOUBLE_EQ(quantile_of_sorted({2.5}, 0.99), 2.5);
  EXPECT_DOUBLE_EQ(quantile_of_sorted({}, 0.5), 0.0);
}

TEST(Quantile, ClampsTheFractionToZeroAndOne) {
  const std::vector<double> sorted{1.0, 2.0};
  EXPECT_DOUBLE_EQ(quantile_of_sorted(sorted, -0.5), 1.0);
  EXPECT_DOUBLE_EQ(quantile_of_sorted(sorted, 1.5), 2.0);
}
