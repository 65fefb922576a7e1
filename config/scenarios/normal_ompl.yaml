# normal_ompl: the normal scenario (normal.yaml) with the initial-phase path planned by the OMPL
# planner (Dubins curves seeded by the figure 4.2 zones) and replanned when the AUV drifts or
# turns or the USV falls off the path (the search is bounded by its iteration cap, not by wall
# time: a run is reproducible from its seed, in lockstep and through the DDS stack).
description: "normal conditions, OMPL initial-phase planner with replanning"
preset: table_5_2
sim:
  actuator_delay: {enabled: true, delay_s: 0.4}
  actuator_transient: {enabled: true}
  measurement_noise: {enabled: true}
  waves: {enabled: true}  # table 3.2; the simulator's w_1 intensity (0.1 s, 422 N RMS)
  world_force: {enabled: true, force_N: 100}
predictor: {enabled: true, alpha_thrust: 0.7, alpha_hydro: 1.4, delay_s: 0.5}
mission: {max_attempts: 3}
ompl_planner: true
