#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/angles.hpp"
#include "core/random.hpp"
#include "planner/dubins.hpp"

namespace {

using usv::core::kPi;
using usv::core::Pose2D;
using usv::core::ssa;
using namespace usv::planner;

constexpr double kRadius = 13.9;

TEST(Dubins, EveryCurveEndsExactlyAtTheGoalPose) {
  usv::core::RandomStream random(3, 1);
  for (int i = 0; i < 20000; ++i) {
    const Pose2D from{random.uniform(-300, 300), random.uniform(-300, 300),
                      random.uniform(-kPi, kPi)};
    // Many pairs close together, where the CCC words and numerical trouble live.
    const double spread = (i % 2 == 0) ? 40.0 : 400.0;
    const Pose2D to{from.x_m + random.uniform(-spread, spread),
                    from.y_m + random.uniform(-spread, spread), random.uniform(-kPi, kPi)};
    const DubinsCurve curve = shortest_dubins(from, to, kRadius);
    ASSERT_TRUE(curve.valid) << i;
    const Pose2D end = dubins_pose_at(from, curve, curve.length_m());
    EXPECT_NEAR(end.x_m, to.x_m, 1e-6) << i;
    EXPECT_NEAR(end.y_m, to.y_m, 1e-6) << i;
    EXPECT_NEAR(ssa(end.psi_rad - to.psi_rad), 0.0, 1e-6) << i;
    EXPECT_GE(curve.length_m(), std::hypot(to.x_m - from.x_m, to.y_m - from.y_m) - 1e-9);
  }
}

TEST(Dubins, StraightAheadIsAStraightLine) {
  const DubinsCurve curve =
      shortest_dubins({0, 0, 0.3}, {100 * std::cos(0.3), 100 * std::sin(0.3), 0.3}, kRadius);
  EXPECT_NEAR(curve.length_m(), 100.0, 1e-9);
  EXPECT_EQ(curve.segments[1], DubinsSegment::kStraight);
}

TEST(Dubins, UTurnCostsHalfACircleAndTurnsTheShortWay) {
  // Heading north, goal two radii to the east heading south: a half circle to starboard.
  const DubinsCurve curve = shortest_dubins({0, 0, 0}, {0, 2 * kRadius, kPi}, kRadius);
  EXPECT_NEAR(curve.length_m(), kPi * kRadius, 1e-6);
  EXPECT_EQ(curve.segments[0], DubinsSegment::kStarboard);
  // Halfway round, the USV is one radius north of the start line and heading east.
  const Pose2D mid = dubins_pose_at({0, 0, 0}, curve, 0.5 * kPi * kRadius);
  EXPECT_NEAR(mid.x_m, kRadius, 1e-6);
  EXPECT_NEAR(mid.y_m, kRadius, 1e-6);
  EXPECT_NEAR(mid.psi_rad, 0.5 * kPi, 1e-6);
}

// No sampled path of bounded curvature is shorter than the Dubins curve: compare with the
// shortest of many random three-segment paths (turn, straight, turn) that reach the goal.
TEST(Dubins, NoTurnStraightTurnPathIsShorter) {
  usv::core::RandomStream random(5, 1);
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Pose2D from{0, 0, random.uniform(-kPi, kPi)};
    const Pose2D to{random.uniform(-80, 80), random.uniform(-80, 80), random.uniform(-kPi, kPi)};
    const double dubins = shortest_dubins(from, to, kRadius).length_m();
    // For each first turn (side, angle) the straight and last turn are determined: search
    // the first turn finely and keep the shortest that lands on the goal.
    double best = std::numeric_limits<double>::infinity();
    for (DubinsSegment first : {DubinsSegment::kPort, DubinsSegment::kStarboard}) {
      for (DubinsSegment last : {DubinsSegment::kPort, DubinsSegment::kStarboard}) {
        const double s_last = last == DubinsSegment::kStarboard ? 1.0 : -1.0;
        // Centre of the last turn circle, fixed by the goal pose.
        const double cx = to.x_m - s_last * kRadius * std::sin(to.psi_rad);
        const double cy = to.y_m + s_last * kRadius * std::cos(to.psi_rad);
        for (int k = 0; k < 3600; ++k) {
          const double turn = 2.0 * kPi * k / 3600.0;
          DubinsCurve arc;
          arc.radius_m = kRadius;
          arc.segments = {first, DubinsSegment::kStraight, DubinsSegment::kStraight};
          arc.lengths_m = {turn * kRadius, 0.0, 0.0};
          const Pose2D a = dubins_pose_at(from, arc, turn * kRadius);
          // A straight line from a, tangent to the last circle, entered in its sense.
          const double dx = cx - a.x_m, dy = cy - a.y_m;
          const double along = dx * std::cos(a.psi_rad) + dy * std::sin(a.psi_rad);
          const double side = -dx * std::sin(a.psi_rad) + dy * std::cos(a.psi_rad);
          if (std::abs(side - s_last * kRadius) > 0.2 || along < 0.0) continue;
          const Pose2D b{a.x_m + along * std::cos(a.psi_rad), a.y_m + along * std::sin(a.psi_rad),
                         a.psi_rad};
          const double sweep = s_last * ssa(to.psi_rad - b.psi_rad);
          const double last_turn = sweep >= 0 ? sweep : sweep + 2 * kPi;
          best = std::min(best, turn * kRadius + along + last_turn * kRadius);
        }
      }
    }
    if (std::isfinite(best)) ++compared;
    // The search is coarse (0.1 deg steps, 0.2 m tangency slack), hence the tolerance.
    EXPECT_LE(dubins, best + 1.0) << trial;
  }
  EXPECT_GT(compared, 190);  // the comparison really happened
}

}  // namespace
