# drifting_ompl: normal_ompl.yaml with a 0.2 m/s current that carries the AUV along, the case
# the OMPL planner's replanning is for: the AUV drifts 5 m in 25 s, so the rendezvous point
# moves during the transit and the path is planned again (replan.auv_moved_m in planner.yaml).
description: "normal conditions, AUV drifting in a 0.2 m/s current, OMPL planner replanning"
preset: table_5_2
sim:
  actuator_delay: {enabled: true, delay_s: 0.4}
  actuator_transient: {enabled: true}
  measurement_noise: {enabled: true}
  waves: {enabled: true}
  world_force: {enabled: true, force_N: 100}
  current: {enabled: true, speed_ms: 0.2}
  auv: {drift_with_current: true}
predictor: {enabled: true, alpha_thrust: 0.7, alpha_hydro: 1.4, delay_s: 0.5}
mission: {max_attempts: 3}
ompl_planner: true
