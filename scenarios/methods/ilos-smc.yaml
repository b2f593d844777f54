description: "Integral LOS (Borhaug, Pavlov, Pettersen 2008) through MSS's LOS observer into its REMUS 100 fin autopilots"
label: "ILOS+SMC (MSS)"
# Source: E. Borhaug, A. Pavlov, K. Y. Pettersen, "Integral LOS control for path following of underactuated
# marine surface vessels in the presence of constant ocean currents", IEEE CDC 2008; MSS GNC/ILOSpsi.m (the
# same law as method III's ILOS: psi_d = pi_h - atan((y_e + kappa y_int)/Delta), y_int' = Delta y_e /
# (Delta^2 + (y_e + kappa y_int)^2), here in both planes). The look-ahead is alos3d-smc's 20 m (12.5 L of
# REMUS's 1.6 m) and the integral gain III's 0.3 (MSS's Otter demo uses 0.001, which leaves the integral
# almost idle); the LOS observer and the autopilots are alos3d-smc's, so that beside it only the guidance
# law differs.
guidance:
  type: ilos
  lookahead: 12.5        # vehicle lengths: 20 m on REMUS 100
  sigma_y: 0.3
  sigma_z: 0.3
los_observer:
  K_f: 0.5
  rate: mss
controller:
  type: autopilot
