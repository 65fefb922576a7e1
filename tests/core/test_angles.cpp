#include <gtest/gtest.h>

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
