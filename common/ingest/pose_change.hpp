#pragma once
// The auv_tracker's pose-change flag (section 6.3: "the AUV pose has changed"): set when the
// tracked AUV pose moved or turned beyond a threshold since the pose last flagged, so that the
// planner replans and guidance can tell a push from a drift.
#include "config/schema.hpp"
#include "core/pose.hpp"

namespace usv::ingest {

struct PoseChangeParams {
  double shift_m = 3.0;      // moved this far since the last flagged pose
  double heading_deg = 8.0;  // or turned this much
};
void declare(config::Schema& schema, PoseChangeParams& params);

class PoseChangeDetector {
 public:
  explicit PoseChangeDetector(const PoseChangeParams& params = {}) : params_(params) {}
  /// True on the first pose and whenever the pose left the threshold box of the last flagged
  /// pose (which then becomes the reference).
  bool update(const core::Pose2D& pose);
  void reset() { has_reference_ = false; }

 private:
  PoseChangeParams params_;
  bool has_reference_ = false;
  core::Pose2D reference_;
};

}  // namespace usv::ingest
