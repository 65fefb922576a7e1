#pragma once
// The planner's output: a waypoint path that guidance follows with LOS (issue "planner").
#include <string>
#include <vector>

#include "core/pose.hpp"

namespace usv::planner {

struct PlannedPath {
  /// From the USV's pose to the RV pose. Each waypoint's heading is the path's direction of
  /// travel there (the last one is the RV pose, heading equal to the AUV's).
  std::vector<core::Pose2D> waypoints;
  /// The same path as corners for pure-pursuit guidance (whose throttle grows with the
  /// distance to the waypoint, eq. 2.4): the escape point, the end of each straight stretch,
  /// a pose every 45 deg of each turn, and every waypoint within 30 m of the keep-out
  /// regions (so that corner-cutting cannot take the USV towards the AUV); the last one is
  /// the RV pose. The start is not in it.
  std::vector<core::Pose2D> key_waypoints;
  double length_m = 0.0;
  /// "zones": figure 4.2 waypoints; "ompl": the OMPL search; "escape": the start was inside a
  /// keep-out region and the path first leaves it by the shortest safe way.
  std::string source;
  /// When source is "escape": how the rest of the path was planned ("zones" or "ompl").
  std::string continued_by;
  /// Number of leading waypoints that belong to the escape leg (0 without one).
  std::size_t escape_waypoints = 0;
  /// Wall-clock time the plan took [s] (measured by the planner).
  double planning_time_s = 0.0;
  /// Every waypoint after the escape leg, and every straight step between them, lies outside
  /// the keep-out regions (checked on the output). False only when neither the search nor the
  /// zones found a clear path (e.g. a start heading into the disc with no room to turn).
  bool clear = true;
  /// Search iterations used (0 when the search did not run).
  int iterations = 0;
};

/// Sum of the straight distances between consecutive waypoints.
double polyline_length_m(const std::vector<core::Pose2D>& waypoints);

}  // namespace usv::planner
