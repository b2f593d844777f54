description: "MSS's REMUS 100 configuration: the 2024 ALOS, the LOS observer, integral-SMC heading and PID pitch on the fins"
label: "ALOS3D+SMC (MSS)"
# Source: Fossen's MSS toolbox (github.com/cybergalactic/MSS), CRAFT/AUV/SIMremus100.m in its 3-D ALOS mode
# (ControlFlag 4): GNC/ALOS3D.m (Fossen & Aguiar, Automatica 163, 2024, 111556) with Delta = 20 m,
# gamma = 0.001, M_theta = 20 deg and MSS's projection (the estimate stops at the bound); GNC/LOSobserver.m
# with K_f = 0.5 and MSS's rate; GNC/integralSMCheading.m with lambda = 1, K_d = 0, K_sigma = 0.05,
# phi_b = 0.1, Nomoto K = 5/20, T = 1 s, r_d within 5 deg/s; the pitch PID of MSS's 2025 revision (gains from
# REMUS's M_55 and 0.8 rad/s); the propeller at MSS's n_d = 1300 rpm (MSS ramps it there from 1000 rpm at 2
# rpm/s; here the propeller's own lag takes it there). It needs a scenario with `actuators: vehicle`.
guidance:
  type: alos3d
  delta_h: 20.0
  delta_v: 20.0
  gamma_h: 0.001
  gamma_v: 0.001
  bound_deg: 20.0
  projection: freeze     # MSS's; the paper's smooth projection is `smooth`
los_observer:
  K_f: 0.5
  rate: mss              # MSS's omega_hat (T_f x the rate in a steady turn); `derivative` gives d(psi_d)/dt
controller:
  type: autopilot        # MSS's gains for REMUS 100 by default
