description: "Method IV with a sigma-modification (leakage) of its ALOS estimates: an anti-windup remedy of eq. (16)"
label: "IV leakage"
# The paper's law (eq. 16) integrates alpha_hat and beta_hat without bound; while the fins saturate the errors
# persist and the estimates wind up. sigma-modification (Ioannou & Kokotovic 1983; Ioannou & Sun 1996, Sec.
# 8.4.1) adds -sigma x estimate to each rate, so an estimate settles where the error's drive and the leakage
# balance. sigma = 0.1 1/s: a 10 s memory, long beside the look-ahead's seconds and short beside the 100 s
# between the schedule switches; its price is a bias in the estimate, sigma x alpha_hat / k_alpha of z_e
# (0.03 m for alpha_hat = 0.14 rad at k_alpha = 0.5). Chosen before any run, not tuned.
guidance:
  type: alos
  k_alpha: 0.5
  k_beta: 0.5
  k_ct: 1.0
  k_cu: 1.0
  leakage: 0.1           # 1/s, sigma of alpha_hat' and beta_hat'
controller:
  type: backstepping
  observer: true
variants:
  frame: standard
  sgn: tanh
search:                  # tunable gains for `auvbench tune` / `auvbench calibrate` (ties share one value)
  k_alpha: {keys: [guidance.k_alpha], bounds: [0.05, 5.0], scale: log}
  k_beta:  {keys: [guidance.k_beta],  bounds: [0.05, 5.0], scale: log}
  k_theta: {keys: [controller.k_theta], bounds: [0.5, 8.0], scale: log}
  k_psi:   {keys: [controller.k_psi],   bounds: [0.5, 8.0], scale: log}
  k_q:     {keys: [controller.k_q],     bounds: [0.2, 10.0], scale: log}
  k_r:     {keys: [controller.k_r],     bounds: [0.2, 10.0], scale: log}
  k_delta: {keys: [controller.k_delta_1, controller.k_delta_2, controller.k_delta_3], bounds: [0.0001, 1.0], scale: log}
  h:       {keys: [controller.h_1, controller.h_2, controller.h_3], bounds: [0.5, 20.0], scale: log}
