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
  double length_m = 0.0;
  /// "zones": figure 4.2 waypoints; "ompl": the OMPL search; "escape": the start was inside a
  /// keep-out region and the path first leaves it by the shortest safe way.
  std::string source;
  /// When source is "escape": how the rest of the path was planned ("zones" or "ompl").
  std::string continued_by;
  /// Number of leading waypoints that belong to the escape leg (0 without one).
  std::size_t escape_waypoints = 0;
  /// Wall-clock time the plan took [s] (measured by the planner; 0 for the zones alone).
  double planning_time_s = 0.0;
};

/// Sum of the straight distances between consecutive waypoints.
double polyline_length_m(const std::vector<core::Pose2D>& waypoints);

}  // namespace usv::planner
