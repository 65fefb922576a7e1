#include "lockstep/initial.hpp"

#include <cmath>

#include "core/angles.hpp"
#include "core/random.hpp"
#include "planner/planner.hpp"
#include "planner/zones.hpp"

namespace usv::lockstep {

InitialConditions draw_initial_conditions(const ScenarioParams& sp, std::uint64_t seed) {
  core::RandomStream draw(seed, kStartStream);
  InitialConditions ic;
  const double auv_heading = draw.uniform(-core::kPi, core::kPi);
  ic.start_distance_m = draw.uniform(sp.start.min_distance_m, sp.start.max_distance_m);
  ic.start_bearing_rad = draw.uniform(-core::kPi, core::kPi);
  const double start_heading = draw.uniform(-core::kPi, core::kPi);
  const double force_direction_deg = draw.uniform(0.0, 360.0);
  const double current_direction_deg = draw.uniform(0.0, 360.0);
  ic.sim_params = sp.sim;
  if (sp.start.random_force_direction) {
    ic.sim_params.world_force.direction_deg = force_direction_deg;
  }
  if (sp.start.random_current_direction) {
    ic.sim_params.current.direction_deg = current_direction_deg;
  }
  ic.auv_nose = core::Pose2D{0.0, 0.0, auv_heading};
  ic.usv_eta = model::Vector3(ic.start_distance_m * std::cos(ic.start_bearing_rad),
                              ic.start_distance_m * std::sin(ic.start_bearing_rad), start_heading);
  return ic;
}

std::vector<core::Pose2D> zone_path(const RunSetup& setup, const core::Pose2D& usv,
                                    const core::Pose2D& auv_nose,
                                    std::vector<core::Pose2D>* followed) {
  const ScenarioParams& sp = setup.scenario.params;
  planner::GeometryParams geometry = sp.planner_geometry;
  geometry.rv_distance_m = setup.preset.rv_distance_m;
  // The planner's AUV pose sits auv_nose_offset_m behind the nose.
  core::Pose2D auv = auv_nose;
  auv.x_m -= geometry.auv_nose_offset_m * std::cos(auv_nose.psi_rad);
  auv.y_m -= geometry.auv_nose_offset_m * std::sin(auv_nose.psi_rad);
  if (setup.planner) {
    try {
      planner::PlannedPath planned = setup.planner->plan(usv, auv);
      if (followed != nullptr) *followed = planned.waypoints;
      return planned.key_waypoints;
    } catch (const planner::PlanError&) {
      // An impossible request (cannot happen with a valid scenario): the zones below.
    }
  }
  const planner::AuvFrame frame(auv, geometry);
  const planner::ZonePlan plan = planner::plan_zone_waypoints(usv, frame, sp.planner_zones);
  std::vector<core::Pose2D> path = plan.escape;
  path.insert(path.end(), plan.waypoints.begin(), plan.waypoints.end());
  return path;
}

}  // namespace usv::lockstep
