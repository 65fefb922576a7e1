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

TEST(RandomStream, NormalTailsAreThoseOfTheGaussian) {
  // P(|x| > 1) = 0.3173, P(|x| > 2) = 0.0455, P(|x| > 3) = 0.0027: the shape, not only the
  // first two moments (a wrong polar-method transform keeps mean and variance near).
  RandomStream stream(11, 2);
  const int n = 400000;
  int beyond[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const double x = std::abs(stream.normal());
    for (int k = 0; k < 3; ++k) beyond[k] += x > k + 1.0 ? 1 : 0;
  }
  EXPECT_NEAR(beyond[0] / static_cast<double>(n), 0.3173, 0.003);
  EXPECT_NEAR(beyond[1] / static_cast<double>(n), 0.0455, 0.0012);
  EXPECT_NEAR(beyond[2] / static_cast<double>(n), 0.0027, 0.0003);
}

TEST(RandomStream, UniformFillsTheUnitIntervalEvenly) {
  RandomStream stream(5, 9);
  const int n = 200000;
  int bins[10] = {};
  for (int i = 0; i < n; ++i) {
    const double u = stream.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ++bins[static_cast<int>(u * 10.0)];
  }
  for (int count : bins) EXPECT_NEAR(count, n / 10, 600);  // ~4.5 sigma of a binomial bin
}
