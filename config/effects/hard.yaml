# A harder world than the thesis tested: its extensions plus gusts, a true current acting on
# the USV and the AUV, and the AUV's own dynamics (jet wash, turning when struck).
actuator_delay:
  enabled: true
  delay_s: 0.4
actuator_transient:
  enabled: true
measurement_noise:
  enabled: true
waves:
  enabled: true
world_force:
  enabled: true
  force_N: 150.0
  direction_deg: 45.0
  gusts: true
  gust_std_N: 40.0
  gust_direction_std_deg: 15.0
  gust_time_constant_s: 15.0
current:
  enabled: true
  speed_ms: 0.25
  direction_deg: 100.0
auv:
  drift_with_current: true
  jet_wash: true
  turn_when_struck: true
auv_fix:
  period_s: 1.0
  jitter_s: 0.3
  dropout_probability: 0.1
  position_noise_m: 0.05
  heading_noise_deg: 1.0
