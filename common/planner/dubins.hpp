#pragma once
// Shortest Dubins curves (forward-only paths of bounded curvature; Dubins 1957): between two
// poses, the shortest path of curvature at most 1 / radius is one of the six words LSL, RSR,
// LSR, RSL, RLR, LRL of circular arcs (L, R) and straight lines (S).
//
// Our own implementation, because the Debian build of OMPL 1.5.2 keeps its asserts and its
// DubinsStateSpace aborts the process on ordinary inputs (an LSR/RSL consistency assert with
// a 2e-6 tolerance fails for roughly one pose pair in 10^5). Each candidate word is verified
// by integrating it to its end pose, so a numerically bad candidate is dropped instead.
//
// Poses use the planner's convention: x north, y east, psi clockwise from north. The
// direction of travel is (cos psi, sin psi) in (x, y), so the arc formulas are the usual
// ones with "left" meaning psi decreasing (to port) and "right" psi increasing (starboard).
#include <array>

#include "core/pose.hpp"

namespace usv::planner {

enum class DubinsSegment { kPort, kStraight, kStarboard };

struct DubinsCurve {
  std::array<DubinsSegment, 3> segments{};
  std::array<double, 3> lengths_m{};  // arc length of each segment
  double radius_m = 1.0;
  bool valid = false;
  double length_m() const { return lengths_m[0] + lengths_m[1] + lengths_m[2]; }
};

/// The shortest Dubins curve from `from` to `to` with turning radius `radius_m`.
DubinsCurve shortest_dubins(const core::Pose2D& from, const core::Pose2D& to, double radius_m);

/// The pose `arc_m` along `curve` from `from` (clamped to [0, length]).
core::Pose2D dubins_pose_at(const core::Pose2D& from, const DubinsCurve& curve, double arc_m);

}  // namespace usv::planner
