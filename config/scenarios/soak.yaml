# soak: the normal scenario's conditions with a mission that keeps retrying for hours, for the
# soak test (tests/soak): every recovery run aborts by its attempt timeout before contact, so
# the mission cycles RETURN -> APPROACH -> ALIGN -> LOWER_STINGER -> RECOVERY_RUN (the planner,
# the Stinger and every reader kept busy) until max_attempts or the mission timeout.
description: "soak: normal conditions, recovery runs abort by timeout, up to 100 attempts"
preset: table_5_2
sim:
  actuator_delay: {enabled: true, delay_s: 0.4}
  actuator_transient: {enabled: true}
  measurement_noise: {enabled: true}
  waves: {enabled: true}
  world_force: {enabled: true, force_N: 100}
predictor: {enabled: true, alpha_thrust: 0.7, alpha_hydro: 1.4, delay_s: 0.5}
mission: {max_attempts: 100, attempt_timeout_s: 20, mission_timeout_s: 10000}
