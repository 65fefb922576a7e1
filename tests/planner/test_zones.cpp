#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "core/angles.hpp"
#include "planner/geometry.hpp"
#include "planner/params.hpp"
#include "planner/zones.hpp"

namespace {

using usv::core::deg2rad;
using usv::core::Pose2D;
using namespace usv::planner;

PlannerParams defaults() { return load_planner_params(""); }

// An AUV away from the origin with a heading that is not axis-aligned, so that frame errors
// (NED vs ENU, sign of the lateral axis) show.
const Pose2D kAuv{120.0, -40.0, deg2rad(30.0)};

TEST(AuvFrame, RvPoseIsAheadOfTheNoseWithTheAuvHeading) {
  const PlannerParams p = defaults();
  const AuvFrame frame(kAuv, p.geometry);
  const Pose2D rv = frame.rv_pose();
  EXPECT_NEAR(rv.x_m, 120.0 + 60.0 * std::cos(deg2rad(30.0)), 1e-9);
  EXPECT_NEAR(rv.y_m, -40.0 + 60.0 * std::sin(deg2rad(30.0)), 1e-9);
  EXPECT_NEAR(rv.psi_rad, deg2rad(30.0), 1e-12);
}

TEST(AuvFrame, LateralIsPositiveToTheAuvStarboard) {
  const AuvFrame frame({0.0, 0.0, 0.0}, defaults().geometry);  // AUV heading north
  const LocalPoint east = frame.to_local({0.0, 10.0});
  EXPECT_NEAR(east.along_m, 0.0, 1e-12);
  EXPECT_NEAR(east.lateral_m, 10.0, 1e-12);  // east is starboard of a north heading
  const Point2D back = frame.to_world({3.0, -4.0});
  EXPECT_NEAR(back.x_m, 3.0, 1e-12);
  EXPECT_NEAR(back.y_m, -4.0, 1e-12);
}

TEST(AuvFrame, KeepOutCoversTheDiscAndTheCorridorBehind) {
  const PlannerParams p = defaults();  // radius 25, corridor 30 x 60
  const AuvFrame frame(kAuv, p.geometry);
  EXPECT_TRUE(frame.in_keep_out(frame.to_world({0.0, 24.0})));
  EXPECT_FALSE(frame.in_keep_out(frame.to_world({0.0, 26.0})));
  EXPECT_TRUE(frame.in_keep_out(frame.to_world({-55.0, 14.0})));   // corridor
  EXPECT_FALSE(frame.in_keep_out(frame.to_world({-55.0, 16.0})));  // beside it
  EXPECT_FALSE(frame.in_keep_out(frame.to_world({-65.0, 0.0})));   // past its end
  EXPECT_FALSE(frame.in_keep_out(frame.to_world({40.0, 0.0})));    // ahead: no corridor
}

TEST(AuvFrame, SegmentThroughTheDiscOrCorridorIsNotClear) {
  const AuvFrame frame(kAuv, defaults().geometry);
  EXPECT_FALSE(frame.segment_clear(frame.to_world({0.0, -100.0}), frame.to_world({0.0, 100.0})));
  EXPECT_FALSE(
      frame.segment_clear(frame.to_world({-50.0, -100.0}), frame.to_world({-50.0, 100.0})));
  EXPECT_TRUE(frame.segment_clear(frame.to_world({30.0, -100.0}), frame.to_world({30.0, 100.0})));
  EXPECT_TRUE(frame.segment_clear(frame.to_world({-70.0, -100.0}), frame.to_world({-70.0, 100.0})));
}

TEST(AuvFrame, NearestOutsideLeavesTheDiscRadially) {
  const PlannerParams p = defaults();
  const AuvFrame frame(kAuv, p.geometry);
  const double margin = p.geometry.clearance_margin_m;
  const Point2D inside = frame.to_world({10.0, 5.0});
  const Point2D out = frame.nearest_outside(inside, margin);
  const LocalPoint local = frame.to_local(out);
  EXPECT_NEAR(std::hypot(local.along_m, local.lateral_m), 25.0 + margin, 1e-3);
  EXPECT_NEAR(std::atan2(local.lateral_m, local.along_m), std::atan2(5.0, 10.0), 1e-9);
  EXPECT_FALSE(frame.in_keep_out(out, margin));
}

TEST(AuvFrame, NearestOutsideLeavesTheCorridorSideways) {
  const PlannerParams p = defaults();
  const AuvFrame frame(kAuv, p.geometry);
  const double margin = p.geometry.clearance_margin_m;
  const LocalPoint out =
      frame.to_local(frame.nearest_outside(frame.to_world({-45.0, -3.0}), margin));
  EXPECT_NEAR(out.along_m, -45.0, 1e-6);
  EXPECT_NEAR(out.lateral_m, -(15.0 + margin), 1e-3);  // port: the closer side
}

TEST(Zones, StartInFrontGoesStraightToTheRvPoint) {
  const PlannerParams p = defaults();
  const AuvFrame frame(kAuv, p.geometry);
  const Pose2D usv = frame.to_world_pose({300.0, 50.0}, deg2rad(180.0));
  const ZonePlan plan = plan_zone_waypoints(usv, frame, p.zones);
  EXPECT_EQ(plan.zone, Zone::kGreen);
  ASSERT_EQ(plan.waypoints.size(), 1u);
  EXPECT_NEAR(plan.waypoints[0].x_m, frame.rv_pose().x_m, 1e-9);
  EXPECT_NEAR(plan.waypoints[0].psi_rad, kAuv.psi_rad, 1e-12);
  EXPECT_TRUE(plan.escape.empty());
}

TEST(Zones, StartAbeamGoesViaTheSideWaypointOnTheClosestSide) {
  const PlannerParams p = defaults();
  const AuvFrame frame(kAuv, p.geometry);
  for (double side : {-1.0, 1.0}) {
    const Pose2D usv = frame.to_world_pose({-20.0, side * 200.0}, 0.0);
    const ZonePlan plan = plan_zone_waypoints(usv, frame, p.zones);
    EXPECT_EQ(plan.zone, Zone::kYellow);
    ASSERT_EQ(plan.waypoints.size(), 2u);
    const LocalPoint wp2 = frame.to_local(position(plan.waypoints[0]));
    EXPECT_NEAR(wp2.lateral_m, side * p.zones.side_lane_offset_m, 1e-9);
    EXPECT_GE(wp2.along_m, p.geometry.keep_out_radius_m);
  }
}

TEST(Zones, StartInTheCorridorBehindGoesViaTheWaypointBehindFirst) {
  const PlannerParams p = defaults();
  const AuvFrame frame(kAuv, p.geometry);
  for (double side : {-1.0, 1.0}) {
    const Pose2D usv = frame.to_world_pose({-250.0, side * 5.0}, 0.0);
    const ZonePlan plan = plan_zone_waypoints(usv, frame, p.zones);
    EXPECT_EQ(plan.zone, Zone::kRed);
    ASSERT_EQ(plan.waypoints.size(), 3u);
    const LocalPoint wp1 = frame.to_local(position(plan.waypoints[0]));
    const LocalPoint wp2 = frame.to_local(position(plan.waypoints[1]));
    EXPECT_LT(wp1.along_m, -p.geometry.corridor_length_m);  // behind the AUV and corridor
    EXPECT_NEAR(wp1.lateral_m, side * p.zones.side_lane_offset_m, 1e-9);
    EXPECT_NEAR(wp2.lateral_m, side * p.zones.side_lane_offset_m, 1e-9);
  }
}

TEST(Zones, EveryLegClearsTheKeepOutRegionsFromAnyBearing) {
  const PlannerParams p = defaults();
  const AuvFrame frame(kAuv, p.geometry);
  const double margin = p.geometry.clearance_margin_m;
  for (int bearing_deg = 0; bearing_deg < 360; bearing_deg += 5) {
    for (double range : {30.0, 45.0, 80.0, 150.0, 400.0}) {
      const double b = deg2rad(bearing_deg);
      const Pose2D usv =
          frame.to_world_pose({range * std::cos(b), range * std::sin(b)}, deg2rad(77.0));
      const ZonePlan plan = plan_zone_waypoints(usv, frame, p.zones);
      const PlannedPath path = zone_polyline(usv, plan);
      // The escape leg (if any) starts inside; every later leg must clear the regions.
      const std::size_t first = plan.escape.empty() ? 0 : 1;
      for (std::size_t i = first; i + 1 < path.waypoints.size(); ++i) {
        EXPECT_TRUE(frame.segment_clear(position(path.waypoints[i]),
                                        position(path.waypoints[i + 1]), margin * 0.999))
            << "bearing " << bearing_deg << " range " << range << " leg " << i << " zone "
            << to_string(plan.zone);
      }
      EXPECT_NEAR(path.waypoints.back().x_m, frame.rv_pose().x_m, 1e-9);
    }
  }
}

TEST(Zones, StartInsideTheDiscEscapesFirst) {
  const PlannerParams p = defaults();
  const AuvFrame frame(kAuv, p.geometry);
  const Pose2D usv = frame.to_world_pose({8.0, 0.0}, 0.0);  // just after a failed attempt
  const ZonePlan plan = plan_zone_waypoints(usv, frame, p.zones);
  ASSERT_EQ(plan.escape.size(), 1u);
  const LocalPoint out = frame.to_local(position(plan.escape[0]));
  EXPECT_NEAR(out.along_m, p.geometry.keep_out_radius_m + p.geometry.clearance_margin_m, 1e-3);
  EXPECT_NEAR(out.lateral_m, 0.0, 1e-9);
  EXPECT_EQ(zone_polyline(usv, plan).source, "escape");
}

TEST(PlannerParams, InconsistentSideLaneIsAConfigError) {
  PlannerParams p = defaults();
  p.zones.side_lane_offset_m = 20.0;
  try {
    check_consistent(p, "planner.yaml");
    FAIL() << "expected a ConfigError";
  } catch (const usv::config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("zones.side_lane_offset_m = 20"), std::string::npos);
  }
}

}  // namespace

TEST(PlannerParams, ShippedConfigLoadsAndMatchesTheDeclaredDefaults) {
  const PlannerParams file = load_planner_params(USV_SOURCE_DIR "/config/planner.yaml");
  const PlannerParams declared = load_planner_params("");
  EXPECT_DOUBLE_EQ(file.geometry.rv_distance_m, 60.0);
  EXPECT_DOUBLE_EQ(file.geometry.keep_out_radius_m, declared.geometry.keep_out_radius_m);
  EXPECT_EQ(file.search.max_iterations, declared.search.max_iterations);
}

namespace {

TEST(PlannerParams, OutOfRangeValueStopsWithFileKeyAndValue) {
  const std::string path = ::testing::TempDir() + "planner_bad.yaml";
  {
    std::ofstream file(path);
    file << "geometry:\n  keep_out_radius_m: -5\n";
  }
  try {
    load_planner_params(path);
    FAIL() << "expected a ConfigError";
  } catch (const usv::config::ConfigError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("planner_bad.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find("keep_out_radius_m"), std::string::npos) << message;
    EXPECT_NE(message.find("-5"), std::string::npos) << message;
  }
}

}  // namespace
