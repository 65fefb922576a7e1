#pragma once
// Initial-phase waypoints by the zones of figure 4.2 (thesis section 4.2.1).
//
//   green  (in front of the AUV: along >= 0, and the straight line to the RV point clears the
//          keep-out regions): straight to the RV point (WP 3).
//   yellow (elsewhere outside the red corridor): via the side waypoint WP 2, abeam the front
//          of the keep-out disc on the closest side, then the RV point.
//   red    (the corridor behind the AUV, |lateral| < corridor_width / 2 and along < 0, at
//          any distance astern): first WP 1 behind the AUV on the closest side, then WP 2,
//          then the RV point, so the USV never crosses the AUV.
// The side waypoints lie on a lane side_lane_offset_m from the AUV's centre line. A start
// inside a keep-out region first leaves it by the shortest safe way (AuvFrame::
// nearest_outside); a yellow start whose leg to WP 2 would cut a keep-out region (a corner
// case the thesis leaves open) goes out to the lane first, as a red start does.
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "planner/geometry.hpp"
#include "planner/params.hpp"
#include "planner/path.hpp"

namespace usv::planner {

enum class Zone { kGreen, kYellow, kRed };
std::string to_string(Zone zone);

struct ZonePlan {
  Zone zone = Zone::kGreen;
  /// The escape point when the start was inside a keep-out region (else empty).
  std::vector<core::Pose2D> escape;
  /// The figure 4.2 waypoints after the start (and escape), the last one the RV pose. Each
  /// heading points to the next waypoint; the RV pose has the AUV's heading.
  std::vector<core::Pose2D> waypoints;
};

/// The zone of a USV position relative to the AUV.
Zone classify_zone(const Point2D& usv, const AuvFrame& frame, const ZoneParams& params);

/// The figure 4.2 waypoints from the USV's pose.
ZonePlan plan_zone_waypoints(const core::Pose2D& usv, const AuvFrame& frame,
                             const ZoneParams& params);

/// The same as a straight-line path: start, escape point (if any), waypoints.
PlannedPath zone_polyline(const core::Pose2D& usv, const ZonePlan& plan);

}  // namespace usv::planner
