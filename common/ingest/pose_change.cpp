#include "ingest/pose_change.hpp"

#include <cmath>

#include "core/angles.hpp"

namespace usv::ingest {

void declare(config::Schema& s, PoseChangeParams& p) {
  s.number("shift_m", p.shift_m, 3.0, {0.01, 1000.0}, "m",
           "the AUV pose counts as changed when it moved this far (section 6.3)");
  s.number("heading_deg", p.heading_deg, 8.0, {0.1, 180.0}, "deg",
           "... or when its heading turned this much");
}

bool PoseChangeDetector::update(const core::Pose2D& pose) {
  const bool changed =
      !has_reference_ ||
      std::hypot(pose.x_m - reference_.x_m, pose.y_m - reference_.y_m) > params_.shift_m ||
      std::abs(core::ssa(pose.psi_rad - reference_.psi_rad)) > core::deg2rad(params_.heading_deg);
  if (changed) {
    reference_ = pose;
    has_reference_ = true;
  }
  return changed;
}

}  // namespace usv::ingest
