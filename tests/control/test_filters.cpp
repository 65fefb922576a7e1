#include <gtest/gtest.h>

#include <cmath>

#include "control/gateway.hpp"
#include "control/low_pass.hpp"
#include "control/nav_filter.hpp"

using namespace usv;
using control::Vector3;

TEST(LowPass, FirstOrderStepResponse) {
  control::LowPassFilter f(1.0);
  f.filter(0.0, 0.1);
  double y = 0.0;
  for (int i = 0; i < 10; ++i) y = f.filter(1.0, 0.1);
  EXPECT_NEAR(y, 1.0 - std::exp(-1.0), 1e-12);  // one time constant
}

TEST(LowPass, WeighsEachSampleByItsOwnIntervalWhenThePeriodChanges) {
  // The weight is kept between samples of the same interval; a late or early sample must
  // still get the exact weight of its own interval.
  control::LowPassFilter f(2.0);
  f.filter(0.0, 0.1);
  double expected = 0.0;
  const double intervals[] = {0.1, 0.1, 0.35, 0.1, 0.02, 0.02, 1.0, 0.1};
  for (double dt : intervals) {
    expected += (1.0 - std::exp(-dt / 2.0)) * (1.0 - expected);
    EXPECT_EQ(f.filter(1.0, dt), expected) << "dt " << dt;
  }
  f.reset();
  EXPECT_EQ(f.filter(5.0, 0.35), 5.0);  // the first sample after a reset passes through
  EXPECT_EQ(f.filter(6.0, 0.35), 5.0 + (1.0 - std::exp(-0.35 / 2.0)) * 1.0);
}

TEST(NavFilter, FiltersSwayAndYawRateButNotSurge) {
  control::NavIngestFilter filter;
  filter.step(0, core::Pose2D{}, Vector3::Zero());
  const auto s = filter.step(100'000'000, core::Pose2D{1, 2, 0.3}, Vector3(1.0, 1.0, 1.0));
  EXPECT_DOUBLE_EQ(s.nu.x(), 1.0);
  EXPECT_LT(s.nu.y(), 0.5);
  EXPECT_LT(s.nu.z(), 0.5);
  EXPECT_DOUBLE_EQ(s.eta.x_m, 1.0);
}

TEST(WaveNotch, RemovesTheWaveFrequencyAndPassesSlowMotion) {
  control::NotchFilter notch(1.4, 0.0, 0.7, 0.1);
  double peak_wave = 0.0, last_slow = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.1 * k;
    const double y = notch.filter(std::sin(1.4 * t));
    if (k > 1000) peak_wave = std::max(peak_wave, std::abs(y));
  }
  control::NotchFilter slow(1.4, 0.0, 0.7, 0.1);
  for (int k = 0; k < 2000; ++k) last_slow = slow.filter(1.0);
  EXPECT_LT(peak_wave, 0.02);
  EXPECT_NEAR(last_slow, 1.0, 1e-9);
}

TEST(Gateway, SaturatesRejectsNonFiniteAndZeroesStaleDemands) {
  control::JetGateway gateway;
  EXPECT_TRUE(gateway.output(0).stale);
  gateway.receive(Vector3(95.0, -50.0, 10.0), control::DemandLimits{80.0, 30.0, 80.0}, 0);
  const auto fresh = gateway.output(100'000'000);
  EXPECT_FALSE(fresh.stale);
  EXPECT_TRUE(fresh.rearmed);
  EXPECT_DOUBLE_EQ(fresh.demand_pct.x(), 80.0);
  EXPECT_DOUBLE_EQ(fresh.demand_pct.y(), -30.0);
  gateway.receive(Vector3(NAN, 0.0, 0.0), control::DemandLimits{}, 200'000'000);
  EXPECT_EQ(gateway.rejected_count(), 1);
  EXPECT_DOUBLE_EQ(gateway.output(200'000'000).demand_pct.x(), 80.0);
  const auto stale = gateway.output(400'000'000);  // 0.4 s after the last good demand
  EXPECT_TRUE(stale.stale);
  EXPECT_DOUBLE_EQ(stale.demand_pct.norm(), 0.0);
}
