#include <gtest/gtest.h>

#include "core/angles.hpp"
#include "ingest/pose_change.hpp"

namespace usv::ingest {
namespace {

TEST(PoseChangeDetector, FlagsTheFirstPoseThenOnlyChangesBeyondTheThresholds) {
  PoseChangeDetector detector;  // 3 m, 8 deg
  EXPECT_TRUE(detector.update({0.0, 0.0, 0.0}));
  EXPECT_FALSE(detector.update({1.0, 1.0, core::deg2rad(5.0)}));
  // A slow drift adds up against the last flagged pose, not the previous sample.
  EXPECT_FALSE(detector.update({2.0, 2.0, 0.0}));
  EXPECT_TRUE(detector.update({2.5, 2.0, 0.0}));  // 3.2 m from the origin
  EXPECT_FALSE(detector.update({2.5, 2.0, core::deg2rad(7.0)}));
  EXPECT_TRUE(detector.update({2.5, 2.0, core::deg2rad(-9.0)}));
}

TEST(PoseChangeDetector, HeadingsAreComparedAcrossTheWrap) {
  PoseChangeDetector detector;
  detector.update({0.0, 0.0, core::deg2rad(179.0)});
  EXPECT_FALSE(detector.update({0.0, 0.0, core::deg2rad(-177.0)}));  // 4 deg apart
}

}  // namespace
}  // namespace usv::ingest
