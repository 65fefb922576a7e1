# normal_strong_waves: normal.yaml with w_1 of eq. 3.5 read as unit-intensity continuous white
# noise (1 s instead of the simulator's 0.1 s): wave forces of ~1300 N and ~1300 N m RMS,
# thirteen times the 100 N wind and three times the submerged USV's whole yaw authority.
# A stress case for the wave reading, not one of the issue's scenarios.
description: "normal with 10x the wave intensity (w_1 unit-intensity continuous noise)"
preset: table_5_2
sim:
  actuator_delay: {enabled: true, delay_s: 0.4}
  actuator_transient: {enabled: true}
  measurement_noise: {enabled: true}
  waves: {enabled: true, white_noise_intensity: 1.0}
  world_force: {enabled: true, force_N: 100}
predictor: {enabled: true, alpha_thrust: 0.7, alpha_hydro: 1.4, delay_s: 0.5}
mission: {max_attempts: 3}
