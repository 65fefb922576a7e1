#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/time.hpp"

using usv::core::kPi;
using usv::core::ssa;

TEST(SmallestSignedAngle, MapsIntoMinusPiToPi) {
  EXPECT_NEAR(ssa(0.0), 0.0, 1e-15);
  EXPECT_NEAR(ssa(3.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
  EXPECT_NEAR(ssa(-3.0 * kPi / 2.0), kPi / 2.0, 1e-12);
  EXPECT_NEAR(ssa(kPi), -kPi, 1e-12);  // [-pi, pi): +pi maps to -pi
  EXPECT_NEAR(ssa(7.0 * 2.0 * kPi + 0.25), 0.25, 1e-9);
}

TEST(SmallestSignedAngle, LeavesAWrappedAngleExactlyAsItIs) {
  // No round trip through +pi and back: a tiny heading keeps its bits.
  for (double angle : {1e-20, -1e-20, 0.3, -kPi, std::nextafter(kPi, 0.0)}) {
    EXPECT_EQ(ssa(angle), angle);
  }
  EXPECT_TRUE(std::isnan(ssa(std::nan(""))));
}

TEST(SmallestSignedAngle, TakesTheShortTurnAcrossNorth) {
  // From 350 deg to 10 deg is +20 deg, not -340 deg.
  EXPECT_NEAR(ssa(usv::core::deg2rad(10.0) - usv::core::deg2rad(350.0)), usv::core::deg2rad(20.0),
              1e-12);
}

TEST(ClampedDt, LimitsRepeatedAndStaleStamps) {
  using usv::core::clamped_dt_s;
  EXPECT_DOUBLE_EQ(clamped_dt_s(0, 100'000'000), 0.1);
  EXPECT_DOUBLE_EQ(clamped_dt_s(5, 5), 0.01);
  EXPECT_DOUBLE_EQ(clamped_dt_s(0, 10'000'000'000), 0.5);
}

TEST(SinCosAdd, AgreesWithTheLibraryToAFewUlpForStepTurnsAndBeyond) {
  // The RK4 stages and the predictor turn the heading by a small delta from a known angle;
  // the angle-sum result must be as good as evaluating sin/cos of the sum.
  double worst_small = 0.0, worst_large = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double angle =
        -kPi + 2.0 * kPi * (i * 0.618033988749895 - std::floor(i * 0.618033988749895));
    const double small = 0.05 * std::sin(0.37 * i);  // |delta| <= 0.05: the series
    const double large = 3.0 * std::cos(0.11 * i);   // beyond: the library
    for (double delta : {small, large}) {
      const usv::core::SinCos got = usv::core::sincos_add(usv::core::sincos(angle), delta);
      const double error = std::max(std::abs(got.sin - std::sin(angle + delta)),
                                    std::abs(got.cos - std::cos(angle + delta)));
      double& worst = delta == small ? worst_small : worst_large;
      worst = std::max(worst, error);
    }
  }
  EXPECT_LT(worst_small, 1e-15);  // a few ulp of 1 (2.2e-16)
  EXPECT_LT(worst_large, 1e-15);
  EXPECT_EQ(usv::core::sincos_add(usv::core::sincos(0.3), 0.0).sin, std::sin(0.3));
}

TEST(SinCosMemo, GivesTheValuesOfSincosForEachAngleAskedFor) {
  usv::core::SinCosMemo memo;
  for (double angle : {0.3, 0.3, -2.0, 3.1, 3.1, 0.3}) {
    const usv::core::SinCos expected = usv::core::sincos(angle);
    const usv::core::SinCos got = memo.of(angle);
    EXPECT_EQ(got.sin, expected.sin) << angle;
    EXPECT_EQ(got.cos, expected.cos) << angle;
  }
}
