#include "planner/replan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.hpp"

namespace usv::planner {

std::string to_string(ReplanReason reason) {
  switch (reason) {
    case ReplanReason::kNone:
      return "none";
    case ReplanReason::kNoPath:
      return "no path yet";
    case ReplanReason::kAuvMoved:
      return "AUV moved";
    case ReplanReason::kAuvTurned:
      return "AUV turned";
    case ReplanReason::kOffPath:
      return "USV off the path";
  }
  return "unknown";
}

double distance_to_path_m(const core::Pose2D& point, const std::vector<core::Pose2D>& waypoints) {
  if (waypoints.empty()) return std::numeric_limits<double>::infinity();
  double best = std::hypot(point.x_m - waypoints[0].x_m, point.y_m - waypoints[0].y_m);
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const double ax = waypoints[i - 1].x_m, ay = waypoints[i - 1].y_m;
    const double dx = waypoints[i].x_m - ax, dy = waypoints[i].y_m - ay;
    const double length_sq = dx * dx + dy * dy;
    double t = 0.0;
    if (length_sq > 0.0) {
      t = std::clamp(((point.x_m - ax) * dx + (point.y_m - ay) * dy) / length_sq, 0.0, 1.0);
    }
    best = std::min(best, std::hypot(point.x_m - (ax + t * dx), point.y_m - (ay + t * dy)));
  }
  return best;
}

ReplanDecision ReplanPolicy::decide(core::TimeNs now_ns, const core::Pose2D& usv,
                                    const core::Pose2D& auv,
                                    const std::vector<core::Pose2D>& waypoints) const {
  // Rate limit: a plan takes up to the search budget, and a new one every tick would only
  // churn the path guidance follows.
  if (has_request_ && now_ns - last_request_ns_ < core::from_seconds(params_.min_interval_s)) {
    return {};
  }
  if (waypoints.empty()) return {true, ReplanReason::kNoPath};
  if (has_request_) {
    const double moved = std::hypot(auv.x_m - auv_at_request_.x_m, auv.y_m - auv_at_request_.y_m);
    if (moved > params_.auv_moved_m) return {true, ReplanReason::kAuvMoved};
    const double turned = std::abs(core::ssa(auv.psi_rad - auv_at_request_.psi_rad));
    if (turned > core::deg2rad(params_.auv_turned_deg)) return {true, ReplanReason::kAuvTurned};
  }
  if (distance_to_path_m(usv, waypoints) > params_.off_path_m) {
    return {true, ReplanReason::kOffPath};
  }
  return {};
}

void ReplanPolicy::requested(core::TimeNs now_ns, const core::Pose2D& auv) {
  has_request_ = true;
  last_request_ns_ = now_ns;
  auv_at_request_ = auv;
}

}  // namespace usv::planner
