# normal: the thesis's normal operating conditions (section 4 intro): delay 0.4 s, transient
# response, measurement noise, waves and the 100 N wind-and-current force (direction drawn per
# run); the controller's predictor is the slightly imperfect one, alpha = [0.7, 1.4] (3.1.5).
description: "thesis normal operating conditions: delay, transient, noise, waves, 100 N"
preset: table_5_2
sim:
  actuator_delay: {enabled: true, delay_s: 0.4}
  actuator_transient: {enabled: true}
  measurement_noise: {enabled: true}
  waves: {enabled: true}  # table 3.2; the simulator's w_1 intensity (0.1 s, 422 N RMS)
  world_force: {enabled: true, force_N: 100}
predictor: {enabled: true, alpha_thrust: 0.7, alpha_hydro: 1.4, delay_s: 0.5}
mission: {max_attempts: 3}
