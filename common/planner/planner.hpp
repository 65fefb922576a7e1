#pragma once
// The initial-phase planner (issue "planner"; thesis section 4.2.1, figure 4.2).
//
// From the USV's pose to the RV pose around the AUV, a path the raised-Stinger USV can sail
// in transit: Dubins curves (forward only) with the planning radius derived from the model
// (turn_radius.hpp), outside the keep-out disc and the red corridor behind the AUV.
//
//  1. A start inside a keep-out region (grown by the clearance margin) first leaves it by
//     the shortest safe way: a straight leg to the nearest point outside (the USV is slow
//     there and turns on the spot), the "escape" leg. So does a start just outside from
//     which no clear path exists (heading at the disc with no room to turn): its escape leg
//     goes to where a full turn fits (the regions grown by two turn radii).
//  2. Figure 4.2's zone waypoints, joined by Dubins curves, are the seed: they are the
//     search's first samples (so its tree holds the zone path at once), and their length is
//     the incumbent that bounds the informed sampling.
//  3. OMPL's RRT* searches SE(2) with our Dubins distance and interpolation (dubins.hpp;
//     OMPL 1.5.2's DubinsStateSpace asserts on ordinary inputs) and exact, seeded nearest
//     neighbours (bounded_nearest_neighbors.hpp), under a budget: an iteration cap
//     (deterministic for a seed) and a wall-clock cap. It stops at once when it reaches the
//     obstacle-free Dubins distance, a lower bound (the path is then optimal).
//  4. The result is shortcut (cost-aware: only valid, shorter shortcuts) and sampled along
//     the Dubins curves every waypoint_spacing_m for LOS guidance, with its corners as
//     key_waypoints for pure pursuit. If the search finds nothing valid and shorter, the zone
//     path is the result (the fallback).
//
// plan() is const and builds its OMPL objects per call, so one Planner may serve several
// threads (AsyncPlanner runs it off the control loop). It reads the wall clock only for its
// budget and the reported planning time; everything else is a function of its inputs.
#include <stdexcept>
#include <string>

#include "core/pose.hpp"
#include "planner/params.hpp"
#include "planner/path.hpp"

namespace usv::planner {

/// A request the planner cannot serve (non-finite pose, RV pose inside a keep-out region).
class PlanError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class Planner {
 public:
  /// `turn_radius_m` is the Dubins radius: TurnRadius::planning_radius_m.
  Planner(const PlannerParams& params, double turn_radius_m);

  const PlannerParams& params() const { return params_; }
  double turn_radius_m() const { return turn_radius_m_; }

  /// Plans from the USV's pose to the RV pose of the AUV. Throws PlanError.
  PlannedPath plan(const core::Pose2D& usv, const core::Pose2D& auv) const;
  /// The same with another seed (the search's random stream).
  PlannedPath plan(const core::Pose2D& usv, const core::Pose2D& auv, int seed) const;
  /// Figure 4.2's waypoints joined by Dubins curves and sampled like plan()'s output, without
  /// the search (the fallback, and the "zones alone" baseline).
  PlannedPath plan_zones(const core::Pose2D& usv, const core::Pose2D& auv) const;

 private:
  /// plan_impl, and when that finds no clear path, an escape to where a full turn fits first.
  PlannedPath plan_with_room(const core::Pose2D& usv, const core::Pose2D& auv, int seed,
                             bool search) const;
  PlannedPath plan_impl(const core::Pose2D& usv, const core::Pose2D& auv, int seed,
                        bool search) const;

  PlannerParams params_;
  double turn_radius_m_;
};

}  // namespace usv::planner
