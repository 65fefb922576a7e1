# Improvements over the final system (table 5.2), beyond the thesis; every other gain is 5.2's.
# Measured side by side with table_5_2 on the same seeds (usv-campaign --preset).
name: improved
# Steer the Stinger tip itself (section 6.3's hand-position idea, adapted to reversing: astern
# of the origin the tip leads the motion, so its cross-track answers a yaw change at once) by
# the nonlinear ILOS of eq. 5.2 all the way to contact, instead of the origin with pure pursuit
# over the last metres.
# Crab-angle compensation (named in section 3.4.4): the measured sideslip of the velocity
# relative to the AUV is fed forward, heading = ILOS course - sideslip, so the side force no
# longer has to be found by the slow ILOS integrator (with kappa 0.05 it needs minutes).
# The RV line of section 6.3: approach and align anywhere on the AUV's axis 40-80 m ahead.
guidance: {pp_switch_m: 0, steer_tip: true, rv_line: true, crab_compensation: true,
           sideslip_time_constant_s: 4.0}
# ILOS integrates only within 1 m of the line, so an RV point to the side (figure 5.10) is
# taken out by the proportional part instead of winding up the integral.
ilos: {lookahead_m: 10, kappa: 0.05, integrate_within_m: 1.0}
# Integral action in the 3-DOF alignment (eq. 2.7 has none): a steady side force otherwise
# keeps the USV outside table 2.6's 1.2 m / 2.9 deg for many minutes (section 5.3.2).
align: {K_p_u: 300, K_d_u: 1000, K_p_v: 300, K_d_v: 1000, K_p_psi: 5000, K_d_psi: 30000,
        K_i_u: 20, K_i_v: 30, K_i_psi: 300}
# Recovery run: half table 5.2's heading D gain (the D term otherwise chases the wave-driven
# yaw rate with the whole, small, submerged yaw authority and chatters between the bounds), and
# 3-DOF allocation with zero sway force, so that sway demands cancel the sway force k4 n_d the
# yaw demand makes (eq. 2.2; up to 340 N at 80 %, as much as the waves' sway force).
recovery: {K_p_u: 2000, K_i_u: 100, K_p_psi: 6000, K_d_psi: 15000, u_ref_m_s: -1.5,
           cancel_sway: true}
# Jet wash (section 2.1.2): while reversing into the AUV, forward thrust (braking) sends the
# stream astern at the AUV; keep it inside the idle range, reversing keeps -80.
recovery_limits: {surge_pct: 80, sway_pct: 80, yaw_pct: 80, surge_forward_pct: 60}
