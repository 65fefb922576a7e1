#pragma once
// When to plan again (issue "planner"): the initial-phase path is planned once and kept; a
// new plan is requested when the AUV's pose has changed past a threshold since the path was
// planned (it drifts, or turns), or when the USV has fallen far off the path (a gust, a
// current). Planning itself runs elsewhere (AsyncPlanner, or the planner service): this
// class only decides, from its inputs and explicit state, so the 10 Hz loop can call it
// every tick at no cost. It never reads a clock.
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "core/time.hpp"
#include "planner/params.hpp"

namespace usv::planner {

enum class ReplanReason { kNone, kNoPath, kAuvMoved, kAuvTurned, kOffPath };
std::string to_string(ReplanReason reason);

struct ReplanDecision {
  bool replan = false;
  ReplanReason reason = ReplanReason::kNone;
};

/// Shortest distance from a point to the polyline through the waypoints [m]
/// (infinity for an empty path).
double distance_to_path_m(const core::Pose2D& point, const std::vector<core::Pose2D>& waypoints);

class ReplanPolicy {
 public:
  explicit ReplanPolicy(const ReplanParams& params) : params_(params) {}

  /// Whether to request a new plan now. `waypoints` is the path guidance is following
  /// (empty if there is none yet).
  ReplanDecision decide(core::TimeNs now_ns, const core::Pose2D& usv, const core::Pose2D& auv,
                        const std::vector<core::Pose2D>& waypoints) const;

  /// Records that a plan was requested at `now_ns` for this AUV pose.
  void requested(core::TimeNs now_ns, const core::Pose2D& auv);

  void reset() { *this = ReplanPolicy(params_); }

 private:
  ReplanParams params_;
  bool has_request_ = false;
  core::TimeNs last_request_ns_ = 0;
  core::Pose2D auv_at_request_{};
};

}  // namespace usv::planner
