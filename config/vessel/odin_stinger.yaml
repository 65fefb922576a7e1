# Odin-class USV (Frigg) with the Stinger mounted: both manoeuvring models of the thesis and
# the Stinger geometry. Every key is declared in common/model/vessel_model.cpp with its unit,
# range and description (`usv-replay --help-params` lists them).

raised:      # thesis table 2.3, eq. 2.3 (x_g = 0, one k7)
  m: 7787
  I_z: 22367.8
  x_g: 0.0
  X_u: -198.7
  X_uu: -111.0
  Y_v: -1500.0
  Y_vv: -2100.0
  N_r: -1113.0
  N_rr: -12936.5
  k0: 12.273
  k1: 0.023
  k2: 4.059
  k3: 0.032
  k4: -6.601
  k5: 2.881
  k6: 0.092
  k7_pos: 1.075
  k7_neg: 1.075
  k8: 0.916
  k9: 1.536

submerged:   # thesis table 2.2, eq. 2.2
  m: 7787
  I_z: 51688.3
  x_g: 0.294
  X_u: -220.0
  X_uu: -207.9
  Y_v: -2004.3
  Y_vv: -2186.9
  N_r: -4403.9
  N_rr: -9.3
  k0: 5.275
  k1: 0.092
  k2: 1.104
  k3: 0.013
  k4: -4.246
  k5: 4.692
  k6: -0.002
  k7_pos: -0.043
  k7_neg: -0.229
  k8: 1.462
  k9: 1.134

stinger:
  tip_offset_x_m: -7.0        # assumption: the thesis gives no geometry
  tip_offset_y_m: 0.0
  lowering_duration_s: 8.0
  raising_duration_s: 8.0
