#pragma once
// Parameters of the initial-phase planner (issue "planner"; thesis section 4.2.1, figure 4.2,
// and section 5.2 for the 60 m RV distance). Every parameter is declared once in params.cpp
// with unit, range and description; config/planner.yaml sets them for the services.
#include <string>

#include "config/schema.hpp"

namespace usv::planner {

/// Where the AUV is and which regions around it the USV must keep out of.
struct GeometryParams {
  double rv_distance_m;       // RV point ahead of the AUV nose (section 5.2: 60 m)
  double auv_nose_offset_m;   // the nose (hook) ahead of the AUV pose along its heading
  double keep_out_radius_m;   // disc around the AUV pose the USV never enters in transit
  double corridor_width_m;    // full width of the red corridor behind the AUV (figure 4.2)
  double corridor_length_m;   // its length behind the AUV pose
  double clearance_margin_m;  // extra distance kept from both regions when planning
  std::string rv_heading;     // "auv": the goal is the RV pose; "arrival": the RV point,
                              // reached along the zone path's last leg (then aligned in place)
};

/// Figure 4.2 waypoints: the side lane along which the USV passes the AUV.
struct ZoneParams {
  double side_lane_offset_m;  // lateral offset of WP 1 and WP 2 from the AUV's centre line
};

/// The inputs of the minimum turning radius (derived from the raised-Stinger model).
struct TurnParams {
  double transit_surge_demand_pct;  // surge demand held in transit
  double max_yaw_demand_pct;        // yaw demand bound of the transit phase
  double radius_margin;             // planning radius = margin * derived R_min
};

/// The sampling-based planner (OMPL) and how its output is sampled.
struct SearchParams {
  double time_budget_s;            // wall-clock cap of one plan
  int max_iterations;              // deterministic cap: the plan is reproducible when this binds
  int seed;                        // random seed of the planner's sampler
  double goal_bias;                // fraction of samples drawn at the RV pose
  double waypoint_spacing_m;       // arc length between output waypoints
  double check_resolution_m;       // spacing of collision checks along a motion
  double rewire_factor;            // RRT* k-nearest rewiring factor
  int neighbour_candidate_factor;  // Dubins evaluations per wanted neighbour (0: exact)
};

/// When to plan again (see replan.hpp).
struct ReplanParams {
  double auv_moved_m;     // replan when the AUV has moved this far since the plan
  double auv_turned_deg;  // or turned this much
  double off_path_m;      // or the USV is this far from the path
  double min_interval_s;  // never more often than this
};

struct PlannerParams {
  GeometryParams geometry;
  ZoneParams zones;
  TurnParams turn;
  SearchParams search;
  ReplanParams replan;
};

void declare(config::Schema& schema, GeometryParams& params);
void declare(config::Schema& schema, ZoneParams& params);
void declare(config::Schema& schema, TurnParams& params);
void declare(config::Schema& schema, SearchParams& params);
void declare(config::Schema& schema, ReplanParams& params);
void declare(config::Schema& schema, PlannerParams& params);

/// Cross-parameter checks (the side lane clears the regions, the RV point lies outside the
/// disc); throws config::ConfigError naming `source`, the keys and the values.
void check_consistent(const PlannerParams& params, const std::string& source);

/// Loads config/planner.yaml (or defaults for an empty path); throws config::ConfigError.
PlannerParams load_planner_params(const std::string& path);

}  // namespace usv::planner
