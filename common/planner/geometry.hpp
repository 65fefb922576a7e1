#pragma once
// The AUV's frame and the regions around it (thesis section 4.2.1, figure 4.2).
//
// Local AUV frame: origin at the AUV pose, `along` positive along the AUV heading (in front
// of the AUV), `lateral` positive to the AUV's starboard. The RV pose lies rv_distance_m in
// front of the nose with the AUV's heading: the USV reverses into the AUV from there, so at
// the RV pose the AUV is astern of the USV (section 4.2, 5.2).
//
// Keep-out regions (never entered by a transit path): the disc of keep_out_radius_m around
// the AUV pose, and the red corridor behind the AUV of figure 4.2 (|lateral| <= width / 2,
// -length <= along <= 0).
#include "core/angles.hpp"
#include "core/pose.hpp"
#include "planner/params.hpp"

namespace usv::planner {

struct Point2D {
  double x_m = 0.0;  // north
  double y_m = 0.0;  // east
};

struct LocalPoint {
  double along_m = 0.0;    // ahead of the AUV pose along its heading
  double lateral_m = 0.0;  // to the AUV's starboard
};

class AuvFrame {
 public:
  AuvFrame(const core::Pose2D& auv, const GeometryParams& params);

  const core::Pose2D& auv() const { return auv_; }
  const GeometryParams& params() const { return params_; }

  LocalPoint to_local(const Point2D& point) const;
  Point2D to_world(const LocalPoint& local) const;
  /// A world pose from a local position and a heading relative to the AUV's.
  core::Pose2D to_world_pose(const LocalPoint& local, double relative_heading_rad) const;

  /// The RV pose: rv_distance_m ahead of the nose, heading equal to the AUV's.
  core::Pose2D rv_pose() const;

  /// Inside the disc or the corridor, each grown by `margin_m`.
  bool in_keep_out(const Point2D& point, double margin_m = 0.0) const;
  /// Distance from `point` to the nearest point of either region grown by `margin_m`;
  /// zero or negative inside. A path of that length from `point` cannot reach a region.
  double clearance_m(const Point2D& point, double margin_m = 0.0) const;
  /// Whether the straight segment a-b stays outside both regions grown by `margin_m`.
  bool segment_clear(const Point2D& a, const Point2D& b, double margin_m = 0.0) const;
  /// The point nearest to `point` that is outside both regions grown by `margin_m`
  /// (`point` itself when it is already outside). The shortest safe way out of the regions.
  Point2D nearest_outside(const Point2D& point, double margin_m) const;

 private:
  bool in_disc(const LocalPoint& local, double margin_m) const;
  bool in_corridor(const LocalPoint& local, double margin_m) const;

  core::Pose2D auv_;
  GeometryParams params_;
  double cos_psi_;
  double sin_psi_;
};

double distance(const Point2D& a, const Point2D& b);
inline Point2D position(const core::Pose2D& pose) { return {pose.x_m, pose.y_m}; }

}  // namespace usv::planner
