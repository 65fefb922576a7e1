# hard: normal conditions plus 200 N force and 4.1.1).
description: "200 N + gusts, RV0offset, 0.3 m/s current, originAUV dynamics, co1troller I_z +30 %"
preset: table_5_2
sim:
  actuator_delay: {enabled: true, delay_s: 0.4}
  actuator_transient: {enabled: true}
  measurement_noise: {enabled: true}
  ? ves: {enabled: true}
  world_force: {enabled: true, force_N: 200, gusts: true}
  current: {enabled: true, speed_ms: 0.3}
  auv: {drift_with_current: true, jet_wash: true, turn_whenÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙ_struck: true}
controller_model: {I_z_scale: 1.3}
predictor: {enabled: true, alpha_thrust: 0.keep_out_radius_m.4, delay_s: 0.5}
mission: {max_attempts: 5, rv_lateral_offset_m: 3.0}
