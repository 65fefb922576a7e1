#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

namespace {
double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// The wave model's generator: the ziggurat on SplitMix64 seeded like a stream.
std::vector<double> ziggurat_draws(int n, std::uint64_t seed) {
  usv::core::SplitMix64 engine(usv::core::mix_seed(seed, 2));
  std::vector<double> draws(static_cast<std::size_t>(n));
  for (double& x : draws) x = usv::core::normal_ziggurat(engine);
  return draws;
}
}  // namespace

TEST(Ziggurat, TableTailStartsWhereTheLiteratureHasItFor256Layers) {
  // Marsaglia and Tsang (2000) give r = 3.6541528853610088 for 256 layers; our table derives
  // it from the equal-area condition alone.
  const usv::core::ZigguratTable& t = usv::core::ziggurat_table();
  EXPECT_NEAR(t.r, 3.6541528853610088, 1e-9);
  for (int i = 1; i < usv::core::ZigguratTable::kLayers; ++i) {
    EXPECT_GT(t.x[i], t.x[i + 1]) << "layer " << i;
    // Every layer i >= 1 has the base layer's area v = x[0] f(r).
    EXPECT_NEAR(t.x[i] * (t.f[i + 1] - t.f[i]), t.x[0] * t.f[1], 1e-12) << "layer " << i;
  }
}

TEST(Ziggurat, MomentsAreThoseOfTheStandardNormal) {
  const int n = 2000000;
  const std::vector<double> x = ziggurat_draws(n, 11);
  double m1 = 0.0, m2 = 0.0, m3 = 0.0, m4 = 0.0;
  for (double v : x) {
    m1 += v;
    m2 += v * v;
    m3 += v * v * v;
    m4 += v * v * v * v;
  }
  m1 /= n, m2 /= n, m3 /= n, m4 /= n;
  // Bounds: five standard errors of each sample moment of N(0, 1) (sqrt(k/n), k = 1, 2, 15, 96).
  const double se = 1.0 / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(m1, 0.0, 5.0 * se);
  EXPECT_NEAR(m2, 1.0, 5.0 * std::sqrt(2.0) * se);
  EXPECT_NEAR(m3, 0.0, 5.0 * std::sqrt(15.0) * se);
  EXPECT_NEAR(m4, 3.0, 5.0 * std::sqrt(96.0) * se);
}

TEST(Ziggurat, FollowsTheNormalCdfOverTheBodyAndTheTails) {
  const int n = 2000000;
  std::vector<double> x = ziggurat_draws(n, 12);
  std::sort(x.begin(), x.end());
  // Kolmogorov-Smirnov: D below the 0.1 % critical value 1.95 / sqrt(n).
  double d = 0.0;
  for (int i = 0; i < n; ++i) {
    const double cdf = normal_cdf(x[static_cast<std::size_t>(i)]);
    d = std::max({d, std::abs(cdf - static_cast<double>(i) / n),
                  std::abs(cdf - static_cast<double>(i + 1) / n)});
  }
  EXPECT_LT(d, 1.95 / std::sqrt(static_cast<double>(n)));
  // Chi-square over 1000 equal-probability bins (fine enough to see a wrong layer edge):
  // below the 0.1 % critical value of 999 degrees of freedom, about 1143.
  const int bins = 1000;
  std::vector<int> count(bins, 0);
  for (double v : x) {
    const int bin = std::min(bins - 1, static_cast<int>(normal_cdf(v) * bins));
    ++count[static_cast<std::size_t>(bin)];
  }
  const double expected = static_cast<double>(n) / bins;
  double chi2 = 0.0;
  for (int c : count) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 1143.0);
  // The tails, where the ziggurat switches to its own tail rule (|x| > r = 3.654): counts
  // within five standard deviations of the binomial expectation.
  for (double threshold : {3.0, 3.654, 4.0, 4.5}) {
    const double p = 2.0 * (1.0 - normal_cdf(threshold));
    const double beyond = static_cast<double>(
        std::count_if(x.begin(), x.end(), [&](double v) { return std::abs(v) > threshold; }));
    EXPECT_NEAR(beyond, n * p, 5.0 * std::sqrt(n * p) + 1.0) << "|x| > " << threshold;
  }
}

TEST(Ziggurat, DrawsBeyondTheBaseLayerFollowTheNormalTail) {
  // The tail rule is rare (~1 draw in 4000): collect |x| > r from 2e7 draws and compare their
  // distribution with the normal's conditional tail, P(X <= x | X > r), by Kolmogorov-Smirnov.
  const double r = usv::core::ziggurat_table().r;
  usv::core::SplitMix64 engine(usv::core::mix_seed(14, 2));
  std::vector<double> tail;
  for (int i = 0; i < 20000000; ++i) {
    const double x = std::abs(usv::core::normal_ziggurat(engine));
    if (x > r) tail.push_back(x);
  }
  std::sort(tail.begin(), tail.end());
  const double m = static_cast<double>(tail.size());
  EXPECT_NEAR(m, 2e7 * 2.0 * (1.0 - normal_cdf(r)), 5.0 * std::sqrt(m));
  double d = 0.0;
  for (std::size_t i = 0; i < tail.size(); ++i) {
    const double cdf = 1.0 - (1.0 - normal_cdf(tail[i])) / (1.0 - normal_cdf(r));
    d = std::max({d, std::abs(cdf - i / m), std::abs(cdf - (i + 1) / m)});
  }
  EXPECT_LT(d, 1.95 / std::sqrt(m));
}

TEST(Ziggurat, SuccessiveDrawsAreUncorrelatedAndSignsBalanced) {
  const int n = 1000000;
  const std::vector<double> x = ziggurat_draws(n, 13);
  double lag1 = 0.0, lag1_sq = 0.0;
  int positive = 0;
  for (int i = 0; i + 1 < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    lag1 += x[k] * x[k + 1];
    lag1_sq += (x[k] * x[k] - 1.0) * (x[k + 1] * x[k + 1] - 1.0);  // dependence of magnitudes
    if (x[k] > 0.0) ++positive;
  }
  const double se = 1.0 / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(lag1 / n, 0.0, 5.0 * se);
  EXPECT_NEAR(lag1_sq / n, 0.0, 5.0 * 2.0 * se);  // each factor has variance 2
  EXPECT_NEAR(static_cast<double>(positive) / n, 0.5, 5.0 * 0.5 * se);
}

TEST(Ziggurat, IsDeterministicForASeedAndACopyContinuesIdentically) {
  usv::core::SplitMix64 a(usv::core::mix_seed(42, 3)), b(usv::core::mix_seed(42, 3));
  for (int i = 0; i < 1000; ++i)
    EXPECT_EQ(usv::core::normal_ziggurat(a), usv::core::normal_ziggurat(b));
  usv::core::SplitMix64 copy = a;
  for (int i = 0; i < 1000; ++i)
    EXPECT_EQ(usv::core::normal_ziggurat(a), usv::core::normal_ziggurat(copy));
}

TEST(SplitMix64, DrawsAreUniformOverTheirBits) {
  // Each of the 64 bits is set half the time (five standard errors over 200,000 draws).
  usv::core::SplitMix64 engine(usv::core::mix_seed(5, 1));
  const int n = 200000;
  int set[64] = {};
  for (int i = 0; i < n; ++i) {
    const std::uint64_t bits = engine();
    for (int b = 0; b < 64; ++b) set[b] += static_cast<int>((bits >> b) & 1U);
  }
  for (int b = 0; b < 64; ++b) {
    EXPECT_NEAR(static_cast<double>(set[b]) / n, 0.5, 5.0 * 0.5 / std::sqrt(n)) << "bit " << b;
  }
}
