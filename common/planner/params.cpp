#include "planner/params.hpp"

#include <algorithm>
#include <sstream>

namespace usv::planner {

void declare(config::Schema& s, GeometryParams& p) {
  s.number("rv_distance_m", p.rv_distance_m, 60.0, {5.0, 500.0}, "m",
           "RV point ahead of the AUV nose along the AUV heading (thesis section 5.2)");
  s.number("auv_nose_offset_m", p.auv_nose_offset_m, 0.0, {-10.0, 10.0}, "m",
           "AUV nose (hook) ahead of the AUV pose along its heading; 0: the pose is the nose");
  s.number("keep_out_radius_m", p.keep_out_radius_m, 25.0, {1.0, 200.0}, "m",
           "radius of the disc around the AUV pose that transit paths never enter");
  s.number("corridor_width_m", p.corridor_width_m, 30.0, {0.0, 400.0}, "m",
           "full width of the red corridor behind the AUV (figure 4.2), kept out of");
  s.number("corridor_length_m", p.corridor_length_m, 60.0, {0.0, 1000.0}, "m",
           "length of the red corridor behind the AUV pose");
  s.number("clearance_margin_m", p.clearance_margin_m, 2.0, {0.0, 50.0}, "m",
           "extra distance the planner keeps from the disc and the corridor");
  s.text("rv_heading", p.rv_heading, "auv", {"auv", "arrival"},
         "goal heading at the RV point: 'auv' = the AUV's (the RV pose, arrive aligned); "
         "'arrival' = the direction of the zone path's last leg (arrive pointing at the RV "
         "point and align there on the spot, as with the zones)");
}

void declare(config::Schema& s, ZoneParams& p) {
  s.number("side_lane_offset_m", p.side_lane_offset_m, 40.0, {1.0, 500.0}, "m",
           "lateral offset of the side waypoints (figure 4.2 WP 1, WP 2) from the AUV's "
           "centre line; must exceed the keep-out radius and half the corridor width");
}

void declare(config::Schema& s, TurnParams& p) {
  s.number("transit_surge_demand_pct", p.transit_surge_demand_pct, 80.0, {1.0, 100.0}, "%",
           "surge demand in transit (the saturated eq. 2.4 throttle; bound [-80, 80] of the "
           "final system, section 5.3)");
  s.number("max_yaw_demand_pct", p.max_yaw_demand_pct, 80.0, {1.0, 100.0}, "%",
           "largest yaw demand of the transit phase (section 5.3: [-80, 80])");
  s.number("radius_margin", p.radius_margin, 1.5, {1.0, 10.0}, "-",
           "planning turn radius = margin x R_min of the raised-Stinger steady turn, so that "
           "guidance has yaw authority left to correct errors");
}

void declare(config::Schema& s, SearchParams& p) {
  s.number("time_budget_s", p.time_budget_s, 0.04, {0.001, 10.0}, "s",
           "wall-clock cap of one plan (the OMPL search stops at the earlier of this and "
           "max_iterations)");
  s.integer("max_iterations", p.max_iterations, 300, {1.0, 1e7}, "-",
            "iteration cap of the search; when it binds before the time budget the plan is "
            "reproducible from the seed");
  s.integer("seed", p.seed, 1, {0.0, 2147483647.0}, "-", "seed of the planner's sampler");
  s.number("goal_bias", p.goal_bias, 0.05, {0.0, 1.0}, "-",
           "fraction of samples drawn at the RV pose");
  s.number("waypoint_spacing_m", p.waypoint_spacing_m, 2.0, {0.1, 50.0}, "m",
           "arc length between output waypoints along the Dubins curves");
  s.number("check_resolution_m", p.check_resolution_m, 1.0, {0.05, 20.0}, "m",
           "spacing of the keep-out checks along a motion during the search (the checks "
           "advance by the clearance to the regions, at least this much)");
  s.number("rewire_factor", p.rewire_factor, 0.05, {0.001, 2.0}, "-",
           "RRT* rewiring: k = rewire_factor x 2^(d+1) e (1 + 1/d) log n neighbours (OMPL's "
           "constant, ~58 for SE(2)); 1.1 is OMPL's default and far too slow for Dubins");
  s.integer("neighbour_candidate_factor", p.neighbour_candidate_factor, 3, {0.0, 1000.0}, "-",
            "nearest-neighbour effort: Dubins distances evaluated per wanted neighbour, on the "
            "elements with the lowest lower bounds; 0 evaluates all (exact, slower)");
}

void declare(config::Schema& s, ReplanParams& p) {
  s.number("auv_moved_m", p.auv_moved_m, 5.0, {0.0, 1000.0}, "m",
           "replan when the AUV has moved this far since the current plan");
  s.number("auv_turned_deg", p.auv_turned_deg, 5.0, {0.0, 180.0}, "deg",
           "replan when the AUV heading has changed this much since the current plan");
  s.number("off_path_m", p.off_path_m, 15.0, {0.0, 1000.0}, "m",
           "replan when the USV is this far from the current path");
  s.number("min_interval_s", p.min_interval_s, 2.0, {0.0, 600.0}, "s",
           "never request plans more often than this");
}

void declare(config::Schema& s, PlannerParams& p) {
  s.group("geometry", p.geometry, "RV pose and keep-out regions around the AUV");
  s.group("zones", p.zones, "figure 4.2 zone waypoints");
  s.group("turn", p.turn, "inputs of the minimum turning radius (raised-Stinger model)");
  s.group("search", p.search, "OMPL search and output sampling");
  s.group("replan", p.replan, "when to plan again");
}

void check_consistent(const PlannerParams& p, const std::string& source) {
  const GeometryParams& g = p.geometry;
  const double needed =
      std::max(g.keep_out_radius_m, 0.5 * g.corridor_width_m) + g.clearance_margin_m;
  if (p.zones.side_lane_offset_m <= needed) {
    std::ostringstream message;
    message << source << ": zones.side_lane_offset_m = " << p.zones.side_lane_offset_m
            << " must exceed max(geometry.keep_out_radius_m, geometry.corridor_width_m / 2) + "
               "geometry.clearance_margin_m = "
            << needed << " (the side lane must clear the keep-out regions)";
    throw config::ConfigError(message.str());
  }
  if (g.rv_distance_m + g.auv_nose_offset_m <= g.keep_out_radius_m + g.clearance_margin_m) {
    std::ostringstream message;
    message << source << ": geometry.rv_distance_m = " << g.rv_distance_m
            << " puts the RV point inside the keep-out disc (radius " << g.keep_out_radius_m
            << " m + margin " << g.clearance_margin_m << " m)";
    throw config::ConfigError(message.str());
  }
}

PlannerParams load_planner_params(const std::string& path) {
  PlannerParams params = config::load_params<PlannerParams>(path);
  check_consistent(params, path.empty() ? std::string("defaults") : path);
  return params;
}

}  // namespace usv::planner
