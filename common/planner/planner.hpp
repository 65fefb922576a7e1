#pragma once
// The initial-phase planner (issue "planner"; thesis section 4.2.1, figure 4.2).
//
// From the USV's pose to the RV pose around the AUV, a path the raised-Stinger USV can sail
// in transit: Dubins curves (forward only) with the planning radius derived from the model
// (turn_radius.hpp), outside the keep-out disc and the red corridor behind the AUV.
//
//  1. A start inside a keep-out region first leaves it by the shortest safe way (a straight
//     leg to the nearest point outside; the USV is slow there and turns on the spot), the
//     "escape" leg.
//  2. Figure 4.2's zone waypoints, joined by Dubins curves, are the seed: they are the first
//     samples of the search, and the incumbent the search must beat.
//  3. OMPL's RRT* (asymptotically optimal) searches the Dubins space under a budget: an
//     iteration cap (deterministic for a seed) and a wall-clock cap. It stops at once when it
//     reaches the obstacle-free Dubins distance, a lower bound (then the path is optimal).
//  4. The result is shortcut (cost-aware: a shortcut is taken only when it is valid and
//     shorter) and sampled along the Dubins curves every waypoint_spacing_m, so LOS guidance
//     can follow it. If the search finds nothing in budget, the zone path is the fallback.
//
// plan() is const and builds its OMPL objects per call, so one Planner may serve several
// threads; it reads the wall clock only for its budget and the reported planning time.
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
  PlannedPath plan_impl(const core::Pose2D& usv, const core::Pose2D& auv, int seed,
                        bool search) const;

  PlannerParams params_;
  double turn_radius_m_;
};

}  // namespace usv::planner
