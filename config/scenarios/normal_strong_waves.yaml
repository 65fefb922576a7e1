# normal_strong_waves: normal.yaml with table 3.2's K_w on the simulator's unit-intensity
# continuous white noise (wave forces ~1300 N / 1300 N m RMS). See normal.yaml for why the
# normal scenario reads K_w per 0.01 s sample instead.
description: "normal, with the simulator's continuous-noise reading of the wave gain (10x normal)"
preset: table_5_2
sim:
  actuator_delay: {enabled: true, delay_s: 0.4}
  actuator_transient: {enabled: true}
  measurement_noise: {enabled: true}
  waves: {enabled: true, gain: [1000, 1000, 1000]}
  world_force: {enabled: true, force_N: 100}
predictor: {enabled: true, alpha_thrust: 0.7, alpha_hydro: 1.4, delay_s: 0.5}
mission: {max_attempts: 3}
