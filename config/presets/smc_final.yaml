# The final system (table 5.2) with control system 2's sliding-mode heading controller
# (eq. 4.5-4.9, table 4.2) in the recovery run: the two heading laws side by side on the same
# strategy, guidance (ILOS) and bounds.
name: smc_final
recovery_heading_law: smc
smc: {K_p: 2, K_i: 0, K_d: 8, K_sigma: 3, phi: 0.5}
