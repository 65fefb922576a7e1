#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/angles.hpp"
#include "model/vessel_model.hpp"
#include "planner/geometry.hpp"
#include "planner/params.hpp"
#include "planner/planner.hpp"
#include "planner/replan.hpp"
#include "planner/turn_radius.hpp"
#include "planner_test_support.hpp"

namespace {

using usv::core::deg2rad;
using usv::core::Pose2D;
using namespace usv::planner;
using namespace usv::planner::testing;

// The wall-clock cap is lifted so that the iteration cap binds: the tests are then
// reproducible and independent of how loaded the machine is (the budget is the benchmark's).
PlannerParams test_params() {
  PlannerParams params = load_planner_params("");
  params.search.time_budget_s = 10.0;
  return params;
}

struct PlannerSetup {
  PlannerParams params = test_params();
  TurnRadius radius = derive_turn_radius(
      usv::model::HydroModel(usv::model::raised_stinger_table_2_3()), params.turn);
  Planner planner{params, radius.planning_radius_m};
};

const PlannerSetup& setup() {
  static const PlannerSetup instance;
  return instance;
}

const Pose2D kAuv{-35.0, 80.0, deg2rad(-120.0)};

Pose2D start_at(const AuvFrame& frame, double bearing_deg, double range_m, double heading_deg) {
  const double b = deg2rad(bearing_deg);
  const Point2D p = frame.to_world({range_m * std::cos(b), range_m * std::sin(b)});
  return {p.x_m, p.y_m, deg2rad(heading_deg)};
}

void expect_reaches_rv(const AuvFrame& frame, const PlannedPath& path, const std::string& where) {
  ASSERT_FALSE(path.waypoints.empty()) << where;
  const Pose2D rv = frame.rv_pose();
  const Pose2D& end = path.waypoints.back();
  EXPECT_LE(std::hypot(end.x_m - rv.x_m, end.y_m - rv.y_m), 1.0) << where;
  EXPECT_LE(std::abs(usv::core::ssa(end.psi_rad - rv.psi_rad)), deg2rad(5.0)) << where;
}

// The property grid: 72 start bearings x 3 distances x 4 start headings.
TEST(Planner, EveryPathOfTheGridIsClearReachesTheRvPoseAndRespectsRMin) {
  const PlannerSetup& s = setup();
  const AuvFrame frame(kAuv, s.params.geometry);
  const double kappa_max = 1.0 / s.radius.min_radius_m;
  int searched = 0;
  for (int bearing = 0; bearing < 360; bearing += 5) {
    for (double range : {100.0, 200.0, 400.0}) {
      for (double heading : {0.0, 90.0, 180.0, 270.0}) {
        const Pose2D usv = start_at(frame, bearing, range, heading);
        const PlannedPath path = s.planner.plan(usv, kAuv);
        const std::string where = "bearing " + std::to_string(bearing) + " range " +
                                  std::to_string(range) + " heading " + std::to_string(heading) +
                                  " source " + path.source;
        EXPECT_TRUE(path.clear) << where;
        EXPECT_EQ(keep_out_violation(frame, path.waypoints, 0), "") << where;
        expect_reaches_rv(frame, path, where);
        EXPECT_NEAR(path.waypoints.front().x_m, usv.x_m, 1e-9) << where;
        EXPECT_LE(max_curvature(path.waypoints, 0), kappa_max * (1.0 + 1e-6)) << where;
        EXPECT_GE(path.length_m,
                  std::hypot(usv.x_m - frame.rv_pose().x_m, usv.y_m - frame.rv_pose().y_m) - 1e-6)
            << where;
        searched += path.iterations > 0 ? 1 : 0;
      }
    }
  }
  // The AUV blocks the direct Dubins path from many starts: the search must have run.
  EXPECT_GT(searched, 50);
}

TEST(Planner, SameSeedGivesTheSamePathAndOtherSeedsStillValid) {
  const PlannerSetup& s = setup();
  const AuvFrame frame(kAuv, s.params.geometry);
  for (int bearing = 0; bearing < 360; bearing += 30) {
    const Pose2D usv = start_at(frame, bearing, 150.0, 45.0 + bearing);
    const PlannedPath first = s.planner.plan(usv, kAuv, 7);
    const PlannedPath again = s.planner.plan(usv, kAuv, 7);
    ASSERT_EQ(first.waypoints.size(), again.waypoints.size()) << bearing;
    for (std::size_t i = 0; i < first.waypoints.size(); ++i) {
      EXPECT_EQ(first.waypoints[i].x_m, again.waypoints[i].x_m) << bearing << " " << i;
      EXPECT_EQ(first.waypoints[i].y_m, again.waypoints[i].y_m) << bearing << " " << i;
    }
    EXPECT_EQ(first.length_m, again.length_m);
    const PlannedPath other = s.planner.plan(usv, kAuv, 8);
    EXPECT_TRUE(other.clear);
    expect_reaches_rv(frame, other, "seed 8, bearing " + std::to_string(bearing));
  }
}

TEST(Planner, SearchIsNeverLongerThanTheZonePath) {
  const PlannerSetup& s = setup();
  const AuvFrame frame(kAuv, s.params.geometry);
  for (int bearing = 0; bearing < 360; bearing += 15) {
    const Pose2D usv = start_at(frame, bearing, 200.0, 10.0);
    const PlannedPath zones = s.planner.plan_zones(usv, kAuv);
    const PlannedPath planned = s.planner.plan(usv, kAuv);
    if (zones.clear) {
      EXPECT_LE(planned.length_m, zones.length_m + 1e-6) << bearing;
    }
  }
}

TEST(Planner, StartInsideTheDiscLeavesItByTheShortestWayThenPlans) {
  const PlannerSetup& s = setup();
  const AuvFrame frame(kAuv, s.params.geometry);
  const double margin = s.params.geometry.clearance_margin_m;
  // Just after a failed attempt: on the AUV's centre line, a few metres ahead of its nose,
  // with the AUV's heading.
  for (const LocalPoint& local :
       {LocalPoint{6.0, 0.5}, LocalPoint{-3.0, 12.0}, LocalPoint{-40.0, -4.0}}) {
    const Point2D p = frame.to_world(local);
    const Pose2D usv{p.x_m, p.y_m, kAuv.psi_rad + deg2rad(20.0)};
    const PlannedPath path = s.planner.plan(usv, kAuv);
    EXPECT_EQ(path.source, "escape");
    ASSERT_GT(path.escape_waypoints, 0u);
    // The escape ends at the nearest safe point, reached in a straight line.
    const Pose2D& out = path.waypoints[path.escape_waypoints];
    const Point2D nearest = frame.nearest_outside(p, margin);
    EXPECT_NEAR(out.x_m, nearest.x_m, 1e-6);
    EXPECT_NEAR(out.y_m, nearest.y_m, 1e-6);
    for (std::size_t i = 1; i < path.escape_waypoints; ++i) {
      EXPECT_LT(distance(position(path.waypoints[i]), nearest),
                distance(position(path.waypoints[i - 1]), nearest));
    }
    EXPECT_TRUE(path.clear);
    EXPECT_EQ(keep_out_violation(frame, path.waypoints, path.escape_waypoints), "");
    expect_reaches_rv(frame, path, "escape from " + std::to_string(local.along_m));
  }
}

TEST(Planner, NonFinitePoseIsAClearError) {
  const PlannerSetup& s = setup();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    s.planner.plan({nan, 0.0, 0.0}, kAuv);
    FAIL() << "expected PlanError";
  } catch (const PlanError& error) {
    EXPECT_NE(std::string(error.what()).find("USV pose is not finite"), std::string::npos);
  }
  EXPECT_THROW(s.planner.plan({0.0, 0.0, 0.0}, {0.0, std::numeric_limits<double>::infinity(), 0.0}),
               PlanError);
}

TEST(Planner, RvInsideTheKeepOutIsAClearError) {
  PlannerSetup s;
  s.params.geometry.rv_distance_m = 10.0;  // inside the 25 m disc
  const Planner planner(s.params, s.radius.planning_radius_m);
  try {
    planner.plan({300.0, 0.0, 0.0}, kAuv);
    FAIL() << "expected PlanError";
  } catch (const PlanError& error) {
    EXPECT_NE(std::string(error.what()).find("inside the keep-out"), std::string::npos);
  }
}

}  // namespace

namespace {

TEST(Planner, ArrivalHeadingModeEndsAtTheRvPointAlongTheLastZoneLeg) {
  PlannerSetup s;
  s.params.geometry.rv_heading = "arrival";
  const Planner planner(s.params, s.radius.planning_radius_m);
  const AuvFrame frame(kAuv, s.params.geometry);
  // In front of the AUV (green): the last leg is the straight line from the start.
  const Pose2D usv = start_at(frame, 10.0, 300.0, 0.0);
  const PlannedPath path = planner.plan(usv, kAuv);
  const Pose2D rv = frame.rv_pose();
  const Pose2D& end = path.waypoints.back();
  EXPECT_NEAR(end.x_m, rv.x_m, 1e-9);
  EXPECT_NEAR(end.y_m, rv.y_m, 1e-9);
  EXPECT_NEAR(usv::core::ssa(end.psi_rad - std::atan2(rv.y_m - usv.y_m, rv.x_m - usv.x_m)), 0.0,
              1e-9);
  EXPECT_TRUE(path.clear);
  EXPECT_EQ(keep_out_violation(frame, path.waypoints, 0), "");
  // Behind the AUV: still clear, and it still ends at the RV point.
  const PlannedPath behind = planner.plan(start_at(frame, 180.0, 200.0, 90.0), kAuv);
  EXPECT_TRUE(behind.clear);
  EXPECT_EQ(keep_out_violation(frame, behind.waypoints, 0), "");
  EXPECT_NEAR(behind.waypoints.back().x_m, rv.x_m, 1e-9);
}

TEST(Planner, KeyWaypointsAreTheCornersOfTheSamePath) {
  const PlannerSetup& s = setup();
  const AuvFrame frame(kAuv, s.params.geometry);
  const PlannedPath path = s.planner.plan(start_at(frame, 180.0, 200.0, 90.0), kAuv);
  ASSERT_GE(path.key_waypoints.size(), 2u);
  EXPECT_LT(path.key_waypoints.size(), path.waypoints.size());
  // Near the keep-out regions they are as dense as the path (no corner to cut there).
  int near_pairs = 0;
  for (std::size_t i = 1; i < path.key_waypoints.size(); ++i) {
    const Point2D a = position(path.key_waypoints[i - 1]);
    const Point2D b = position(path.key_waypoints[i]);
    if (frame.clearance_m(a) < 25.0 && frame.clearance_m(b) < 25.0) {
      ++near_pairs;
      EXPECT_LE(distance(a, b), s.params.search.waypoint_spacing_m + 1e-6) << i;
    }
  }
  EXPECT_GT(near_pairs, 10);  // the path from behind passes the AUV
  // Every key waypoint lies on the dense path, and the last is the RV pose.
  for (const Pose2D& key : path.key_waypoints) {
    EXPECT_LT(distance_to_path_m(key, path.waypoints), 0.5);
  }
  EXPECT_NEAR(path.key_waypoints.back().x_m, frame.rv_pose().x_m, 1e-9);
  EXPECT_NEAR(path.key_waypoints.back().psi_rad, frame.rv_pose().psi_rad, 1e-9);
}

}  // namespace

namespace {

// Close to the AUV (after a failed attempt, or a drift): every start, whatever its heading,
// gets a clear path, if need be after an escape leg to where the USV can turn.
TEST(Planner, EveryStartCloseToTheAuvGetsAClearPathToTheRvPose) {
  const PlannerSetup& s = setup();
  const AuvFrame frame(kAuv, s.params.geometry);
  for (int bearing = 0; bearing < 360; bearing += 15) {
    for (double range : {10.0, 28.0, 35.0, 50.0}) {
      for (double heading : {0.0, 90.0, 180.0, 270.0}) {
        const Pose2D usv = start_at(frame, bearing, range, heading);
        const PlannedPath path = s.planner.plan(usv, kAuv);
        const std::string where = "bearing " + std::to_string(bearing) + " range " +
                                  std::to_string(range) + " heading " + std::to_string(heading);
        EXPECT_TRUE(path.clear) << where;
        EXPECT_EQ(keep_out_violation(frame, path.waypoints, path.escape_waypoints), "") << where;
        expect_reaches_rv(frame, path, where);
        EXPECT_LE(max_curvature(path.waypoints, path.escape_waypoints),
                  (1.0 + 1e-6) / s.radius.min_radius_m)
            << where;
      }
    }
  }
}

TEST(Planner, StartHeadingIntoTheDiscFromJustOutsideEscapesToWhereItCanTurn) {
  const PlannerSetup& s = setup();
  const AuvFrame frame(kAuv, s.params.geometry);
  const Point2D p = frame.to_world({0.0, 28.0});  // just outside the grown disc, abeam
  const Pose2D usv{p.x_m, p.y_m, kAuv.psi_rad - usv::core::kPi / 2.0};  // heading at the AUV
  const PlannedPath path = s.planner.plan(usv, kAuv);
  EXPECT_EQ(path.source, "escape");
  EXPECT_TRUE(path.clear);
  ASSERT_GT(path.escape_waypoints, 0u);
  const LocalPoint out = frame.to_local(position(path.waypoints[path.escape_waypoints]));
  // Straight out, sideways, to two turn radii beyond the grown disc.
  EXPECT_NEAR(std::hypot(out.along_m, out.lateral_m),
              s.params.geometry.keep_out_radius_m + s.params.geometry.clearance_margin_m +
                  2.0 * s.radius.planning_radius_m,
              1e-3);
  EXPECT_NEAR(out.along_m, 0.0, 1e-6);
}

}  // namespace
