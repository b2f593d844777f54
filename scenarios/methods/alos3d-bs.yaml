description: "The 2024 ALOS (Fossen & Aguiar) with the paper's NDO backstepping: guidance compared with the controller fixed"
label: "ALOS3D+NDOBS"
# Source: T. I. Fossen, A. P. Aguiar, "A uniform semiglobal exponential stable adaptive line-of-sight (ALOS)
# guidance law for 3-D path following", Automatica 163 (2024) 111556; the law of MSS GNC/ALOS3D.m
# (github.com/cybergalactic/MSS). Beside IV (NDO-ABSC) only the guidance differs: constant look-aheads instead
# of eq. (12)'s curvature-adaptive ones, the smooth projection onto |estimate| <= 20 deg, no cos(theta_e) in
# the yaw adaptation. The gains are IV's translated, so that the comparison is of the laws, not of a tuning:
# Delta = 2.5 L of the Table 1 vehicle (II's and III's look-ahead; eq. 12 gives IV 1.5-2.5 L), and
# gamma = 0.5, which for small errors is IV's k_alpha = k_beta = 0.5 (both rates tend to gamma e). MSS's
# REMUS demo uses Delta = 20 m and gamma = 0.001 on its 1.4 km waypoint mission (method alos3d-smc).
guidance:
  type: alos3d
  delta_h: 4.275         # m, horizontal look-ahead (2.5 x 1.71 m)
  delta_v: 4.275         # m, vertical look-ahead
  gamma_h: 0.5           # 1/(m s)
  gamma_v: 0.5
  bound_deg: 20.0        # M_theta of the projection
  projection: smooth     # the paper's; `freeze` is MSS's (the estimate stops at the bound)
  width_deg: 2.0         # the band [M, M + width] across which the smooth projection fades the rate
  # With gamma = 0.5 a 1 m error moves an estimate at 0.5 rad/s: MSS's band of 0.001 rad would make the
  # projection stiff (rate falling to 0 within 0.002 s, less than one RK4 step of 0.01 s, which then steps
  # past the band); across 2 deg it fades over ~0.07 s, resolved by the step and by a 10 Hz update.
controller:
  type: backstepping
  observer: true
variants:
  frame: standard
  sgn: tanh
search:                  # tunable gains for `auvbench tune` / `auvbench calibrate` (ties share one value)
  gamma:   {keys: [guidance.gamma_h, guidance.gamma_v], bounds: [0.05, 5.0], scale: log}
  delta:   {keys: [guidance.delta_h, guidance.delta_v], bounds: [1.7, 8.6], scale: linear}
  k_theta: {keys: [controller.k_theta], bounds: [0.5, 8.0], scale: log}
  k_psi:   {keys: [controller.k_psi],   bounds: [0.5, 8.0], scale: log}
  k_q:     {keys: [controller.k_q],     bounds: [0.2, 10.0], scale: log}
  k_r:     {keys: [controller.k_r],     bounds: [0.2, 10.0], scale: log}
  k_delta: {keys: [controller.k_delta_1, controller.k_delta_2, controller.k_delta_3], bounds: [0.0001, 1.0], scale: log}
  h:       {keys: [controller.h_1, controller.h_2, controller.h_3], bounds: [0.5, 20.0], scale: log}
