# The thesis' "normal operating conditions" (section 4 introduction): every chapter-3 extension
# with the thesis' numbers. Groups and keys: `usv-replay --help-params`. Omitted keys keep their
# declared defaults (table 3.1, table 3.2, eq. 3.3, section 3.1.2).
actuator_delay:
  enabled: true
  delay_s: 0.4            # section 3.1.2; a demand reaches the jets N+1 = 5 ticks after it is sent
actuator_transient:
  enabled: true           # algorithm 1: T_rpm 0.15 s, T_k 0.6 s, 14.3 per 0.1 s
measurement_noise:
  enabled: true           # eq. 3.4, table 3.1
waves:
  enabled: true           # eq. 3.5-3.7, table 3.2
world_force:
  enabled: true
  force_N: 100.0          # section 3.4.2
  direction_deg: 45.0     # pushes toward the north-east (section 5.2: "points towards the northeast")
