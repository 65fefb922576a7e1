# Further development (section 5.2, table 5.1): ILOS (Delta 10 m, kappa 0.05), RV point 60 m,
# u_ref -1.5 m/s, surge and yaw bounds [-80, 80] in the recovery run, sway still [-30, 30].
name: table_5_1
transit: {K_p_u: 100, K_d_u: 500, K_p_epsi: 10000, K_p_psi: 10000, K_d_psi: 60000}
approach: {K_p_u: 60, K_i_u: 10, K_d_u: 2000, K_p_psi: 8000, K_i_psi: 5000, K_d_psi: 50000}
align: {K_p_u: 80, K_d_u: 5000, K_p_v: 50, K_d_v: 30, K_p_psi: 5000, K_d_psi: 30000}
recovery: {K_p_u: 2000, K_i_u: 100, K_p_psi: 12000, K_d_psi: 60000, u_ref_m_s: -1.5}
transit_limits: {surge_pct: 100, sway_pct: 100, yaw_pct: 100}
near_limits: {surge_pct: 60, sway_pct: 30, yaw_pct: 60}
recovery_limits: {surge_pct: 80, sway_pct: 30, yaw_pct: 80}
