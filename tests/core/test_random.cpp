#include <gtest/gtest.h>

#include <cmath>

#include "core/random.hpp"

using usv::core::RandomStream;

TEST(RandomStream, IsDeterministicForASeedAndStream) {
  RandomStream a(42, 3);
  RandomStream b(42, 3);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.normal(), b.normal());
}

TEST(RandomStream, DiffersBetweenSeedsAndStreams) {
  RandomStream a(42, 3);
  RandomStream b(43, 3);
  RandomStream c(42, 4);
  EXPECT_NE(a.uniform(), b.uniform());
  EXPECT_NE(RandomStream(42, 3).uniform(), c.uniform());
}

TEST(RandomStream, NormalHasUnitVarianceAndZeroMean) {
  RandomStream stream(7, 0);
  const int n = 200000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = stream.normal();
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  const double variance = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(variance, 1.0, 0.01);
}
