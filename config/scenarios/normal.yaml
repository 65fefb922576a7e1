# normal: the thesis's normal operating conditions (section 4 intro): delay 0.4 s, transient
# response, measurement noise, waves and the 100 N wind-and-current force (direction drawn per
# run); the controller's predictor is the slightly imperfect one, alpha = [0.7, 1.4] (3.1.5).
#
# Wave intensity (an assumption, see normal_strong_waves.yaml): table 3.2's K_w = 1000 is read
# as the gain on unit-variance white-noise samples drawn at the simulator's 0.01 s step, which
# is K_w sqrt(0.01) = 100 on the simulator's unit-intensity continuous noise. The continuous
# reading (gain 1000) gives wave forces of ~1300 N and ~1300 N m RMS, thirteen times the 100 N
# wind and three times the submerged USV's whole yaw authority, which contradicts the thesis's
# remark that the wave model affects surge and sway "too little" (section 3.4.5).
description: "thesis normal operating conditions: delay, transient, noise, waves, 100 N"
preset: table_5_2
sim:
  actuator_delay: {enabled: true, delay_s: 0.4}
  actuator_transient: {enabled: true}
  measurement_noise: {enabled: true}
  waves: {enabled: true, gain: [100, 100, 100]}
  world_force: {enabled: true, force_N: 100}
predictor: {enabled: true, alpha_thrust: 0.7, alpha_hydro: 1.4, delay_s: 0.5}
mission: {max_attempts: 3}
