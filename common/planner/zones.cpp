#include "planner/zones.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace usv::planner {

double polyline_length_m(const std::vector<core::Pose2D>& waypoints) {
  double length = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    length += std::hypot(waypoints[i].x_m - waypoints[i - 1].x_m,
                         waypoints[i].y_m - waypoints[i - 1].y_m);
  }
  return length;
}

std::string to_string(Zone zone) {
  switch (zone) {
    case Zone::kGreen:
      return "green";
    case Zone::kYellow:
      return "yellow";
    case Zone::kRed:
      return "red";
  }
  return "unknown";
}

namespace {

/// The closest side to pass the AUV on: starboard (+1) or port (-1).
double closest_side(const LocalPoint& local) { return local.lateral_m >= 0.0 ? 1.0 : -1.0; }

/// WP 2: abeam the front of the keep-out disc on the lane. Its leg to the RV point stays
/// ahead of the disc and the corridor, so it always clears both.
LocalPoint side_waypoint(const AuvFrame& frame, const ZoneParams& params, double side) {
  return {frame.params().keep_out_radius_m + frame.params().clearance_margin_m,
          side * params.side_lane_offset_m};
}

/// WP 1: out on the lane, level with the start; from further astern than the corridor's end,
/// at the corridor's end. The leg to it moves away from the AUV's centre line or stays astern
/// of the corridor, and the lane itself clears both regions.
LocalPoint behind_waypoint(const AuvFrame& frame, const ZoneParams& params, const LocalPoint& start,
                           double side) {
  const GeometryParams& g = frame.params();
  const double corridor_end =
      -std::max(g.corridor_length_m, g.keep_out_radius_m) - 2.0 * g.clearance_margin_m;
  return {std::max(start.along_m, corridor_end), side * params.side_lane_offset_m};
}

core::Pose2D pose_towards(const Point2D& from, const Point2D& to, double fallback_heading_rad) {
  const double dx = to.x_m - from.x_m;
  const double dy = to.y_m - from.y_m;
  const double heading = std::hypot(dx, dy) > 1e-9 ? std::atan2(dy, dx) : fallback_heading_rad;
  return {to.x_m, to.y_m, heading};
}

/// Sets each intermediate waypoint's heading to point at the next one.
void point_headings_forward(std::vector<core::Pose2D>& waypoints) {
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const double dx = waypoints[i + 1].x_m - waypoints[i].x_m;
    const double dy = waypoints[i + 1].y_m - waypoints[i].y_m;
    if (std::hypot(dx, dy) > 1e-9) waypoints[i].psi_rad = std::atan2(dy, dx);
  }
}

}  // namespace

Zone classify_zone(const Point2D& usv, const AuvFrame& frame, const ZoneParams& params) {
  (void)params;
  const LocalPoint local = frame.to_local(usv);
  const GeometryParams& g = frame.params();
  if (local.along_m < 0.0 && std::abs(local.lateral_m) < 0.5 * g.corridor_width_m) {
    return Zone::kRed;
  }
  if (local.along_m >= 0.0 &&
      frame.segment_clear(usv, position(frame.rv_pose()), g.clearance_margin_m)) {
    return Zone::kGreen;
  }
  return Zone::kYellow;
}

ZonePlan plan_zone_waypoints(const core::Pose2D& usv, const AuvFrame& frame,
                             const ZoneParams& params) {
  ZonePlan plan;
  const double margin = frame.params().clearance_margin_m;
  Point2D start = position(usv);
  if (frame.in_keep_out(start, margin)) {
    const Point2D out = frame.nearest_outside(start, margin);
    // Heading of the escape: away from where the USV was (straight ahead if it is already
    // on the boundary).
    plan.escape.push_back(pose_towards(start, out, usv.psi_rad));
    start = out;
  }
  const core::Pose2D rv = frame.rv_pose();
  const LocalPoint local = frame.to_local(start);
  const double side = closest_side(local);
  const Point2D wp2 = frame.to_world(side_waypoint(frame, params, side));
  plan.zone = classify_zone(start, frame, params);
  switch (plan.zone) {
    case Zone::kGreen:
      break;
    case Zone::kYellow:
      if (!frame.segment_clear(start, wp2, margin)) {
        // Corner case: the leg to WP 2 would cut a region; go out to the lane first.
        const Point2D wp1 = frame.to_world(behind_waypoint(frame, params, local, side));
        plan.waypoints.push_back({wp1.x_m, wp1.y_m, 0.0});
      }
      plan.waypoints.push_back({wp2.x_m, wp2.y_m, 0.0});
      break;
    case Zone::kRed: {
      const Point2D wp1 = frame.to_world(behind_waypoint(frame, params, local, side));
      plan.waypoints.push_back({wp1.x_m, wp1.y_m, 0.0});
      plan.waypoints.push_back({wp2.x_m, wp2.y_m, 0.0});
      break;
    }
  }
  plan.waypoints.push_back(rv);
  point_headings_forward(plan.waypoints);
  return plan;
}

PlannedPath zone_polyline(const core::Pose2D& usv, const ZonePlan& plan) {
  PlannedPath path;
  path.waypoints.push_back(usv);
  for (const core::Pose2D& p : plan.escape) path.waypoints.push_back(p);
  for (const core::Pose2D& p : plan.waypoints) path.waypoints.push_back(p);
  // The start's heading stays the USV's; the escape point points along the escape.
  path.length_m = polyline_length_m(path.waypoints);
  path.source = plan.escape.empty() ? "zones" : "escape";
  path.continued_by = plan.escape.empty() ? "" : "zones";
  path.escape_waypoints = plan.escape.empty() ? 0 : 2;
  return path;
}

}  // namespace usv::planner
