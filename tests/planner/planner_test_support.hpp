#pragma once
// Checks shared by the planner tests: the properties every planned path must have.
#include <cmath>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "planner/geometry.hpp"
#include "planner/path.hpp"

namespace usv::planner::testing {

/// Menger curvature of three points: 4 * area / (|ab| |bc| |ca|); 1 / R on a circle.
inline double menger_curvature(const core::Pose2D& a, const core::Pose2D& b,
                               const core::Pose2D& c) {
  const double ab = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  const double bc = std::hypot(c.x_m - b.x_m, c.y_m - b.y_m);
  const double ca = std::hypot(a.x_m - c.x_m, a.y_m - c.y_m);
  const double cross = (b.x_m - a.x_m) * (c.y_m - a.y_m) - (b.y_m - a.y_m) * (c.x_m - a.x_m);
  const double denominator = ab * bc * ca;
  return denominator > 1e-12 ? 2.0 * std::abs(cross) / denominator : 0.0;
}

/// Largest curvature along the waypoints from index `first` on.
inline double max_curvature(const std::vector<core::Pose2D>& waypoints, std::size_t first) {
  double largest = 0.0;
  for (std::size_t i = first + 1; i + 1 < waypoints.size(); ++i) {
    largest = std::max(largest, menger_curvature(waypoints[i - 1], waypoints[i], waypoints[i + 1]));
  }
  return largest;
}

/// Empty when every waypoint from `first` on, and every straight step between them, is
/// outside the (ungrown) keep-out regions; else a description of the first violation.
inline std::string keep_out_violation(const AuvFrame& frame,
                                      const std::vector<core::Pose2D>& waypoints,
                                      std::size_t first) {
  for (std::size_t i = first; i < waypoints.size(); ++i) {
    const LocalPoint local = frame.to_local(position(waypoints[i]));
    if (frame.in_keep_out(position(waypoints[i]))) {
      return "waypoint " + std::to_string(i) + " inside at along " + std::to_string(local.along_m) +
             " lateral " + std::to_string(local.lateral_m);
    }
    if (i > first && !frame.segment_clear(position(waypoints[i - 1]), position(waypoints[i]))) {
      return "step " + std::to_string(i) + " crosses a region";
    }
  }
  return "";
}

}  // namespace usv::planner::testing
