# The project-thesis system of section 2.5 (tables 2.4 and 2.5, original heading gains) in the
# initial phase and alignment. Its recovery stage used eq. 2.6 toward WP 6; here the recovery
# run uses eq. 4.4 with table 4.1's gains instead (the state machine has no eq. 2.6 recovery).
# Bounds [-60, 60] surge and yaw, [-30, 30] sway near the AUV (2.5.5), RV 30 m, LOS Delta 5 m.
name: table_2_4_2_5
transit: {K_p_u: 100, K_d_u: 0, K_p_epsi: 15000, K_p_psi: 10000, K_d_psi: 50000}
approach: {K_p_u: 60, K_i_u: 0, K_d_u: 800, K_p_psi: 12000, K_i_psi: 0, K_d_psi: 50000}
align: {K_p_u: 80, K_d_u: 3000, K_p_v: 50, K_d_v: 30, K_p_psi: 10000, K_d_psi: 50000}
recovery: {K_p_u: 2000, K_i_u: 100, K_p_psi: 5000, K_d_psi: 20000, u_ref_m_s: -1.0}
transit_limits: {surge_pct: 100, sway_pct: 100, yaw_pct: 100}
near_limits: {surge_pct: 60, sway_pct: 30, yaw_pct: 60}
recovery_limits: {surge_pct: 60, sway_pct: 30, yaw_pct: 60}
rv_distance_m: 30
ilos: {lookahead_m: 5, kappa: 0}
