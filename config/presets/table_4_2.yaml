# Control system 2 (section 4.3, table 4.2): as control system 1 (table 4.1): initial phase with the gains of section 3
# (tables 2.4/2.5 with the heading gains re-tuned to 5000/20000 in section 3.2.4), the sliding-mode heading of eq. 4.5-4.9 (table 4.2)
# and PI surge (u_ref -1 m/s) in the recovery run, plain LOS with Delta 5 m, RV point 30 m,
# bounds [-60, 60] surge and yaw, [-30, 30] sway near the AUV (section 2.5.5).
name: table_4_2
transit: {K_p_u: 100, K_d_u: 0, K_p_epsi: 15000, K_p_psi: 5000, K_d_psi: 20000}
approach: {K_p_u: 60, K_i_u: 0, K_d_u: 800, K_p_psi: 5000, K_i_psi: 0, K_d_psi: 20000}
align: {K_p_u: 80, K_d_u: 3000, K_p_v: 50, K_d_v: 30, K_p_psi: 5000, K_d_psi: 20000}
recovery: {K_p_u: 2000, K_i_u: 100, K_p_psi: 5000, K_d_psi: 20000, u_ref_m_s: -1.0}
recovery_heading_law: smc
smc: {K_p: 2, K_i: 0, K_d: 8, K_sigma: 3, phi: 0.5}
transit_limits: {surge_pct: 100, sway_pct: 100, yaw_pct: 100}
near_limits: {surge_pct: 60, sway_pct: 30, yaw_pct: 60}
recovery_limits: {surge_pct: 60, sway_pct: 30, yaw_pct: 60}
rv_distance_m: 30
ilos: {lookahead_m: 5, kappa: 0}
