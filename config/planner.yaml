# Initial-phase planner (thesis section 4.2.1, figure 4.2; RV distance of section 5.2).
# Every key is declared in common/planner/params.cpp with its unit, range and description
# (`usv-plan --help-params` lists them).

geometry:
  rv_distance_m: 60.0        # section 5.2: RV point 60 m in front of the AUV
  auv_nose_offset_m: 0.0     # the AUV pose is its nose (hook)
  keep_out_radius_m: 25.0    # assumption: the thesis keeps "a large enough distance"
  corridor_width_m: 30.0     # red corridor of figure 4.2 (its size is not given)
  corridor_length_m: 60.0
  clearance_margin_m: 2.0
  rv_heading: auv           # goal = the RV pose (AUV heading); "arrival": point at the RV point

zones:
  side_lane_offset_m: 40.0   # WP 1 / WP 2 lateral offset from the AUV's centre line

turn:
  transit_surge_demand_pct: 80.0   # final system bounds [-80, 80] (section 5.3)
  max_yaw_demand_pct: 80.0
  radius_margin: 1.5

search:
  time_budget_s: 0.04
  max_iterations: 300
  seed: 1
  goal_bias: 0.05
  waypoint_spacing_m: 2.0
  check_resolution_m: 1.0
  rewire_factor: 0.05
  neighbour_candidate_factor: 3

replan:
  auv_moved_m: 5.0
  auv_turned_deg: 5.0
  off_path_m: 15.0
  min_interval_s: 2.0
