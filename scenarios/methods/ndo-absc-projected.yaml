description: "Method IV with its ALOS estimates projected onto [-0.3, 0.3] rad: the safeguard a real vehicle needs"
label: "IV projected"
# The paper's law (eq. 16) integrates alpha_hat and beta_hat without bound. On a vehicle whose fins cannot
# turn it at start-up (no lift at u_r = 0.15 m/s), the errors persist, the estimates wind up (past 5 rad in
# realistic-case2) and the pitch command runs away. A projection, the usual safeguard of an adaptive law,
# holds each estimate inside a set the true angle lies in: 0.3 rad bounds the angle of attack and sideslip
# of IV's ideal case-1 and case-2 runs after the start-up (t > 20 s: |alpha| < 0.14, |beta| < 0.30 rad).
guidance:
  type: alos
  k_alpha: 0.5
  k_beta: 0.5
  k_ct: 1.0
  k_cu: 1.0
  projection: 0.3        # rad, bound of |alpha_hat| and |beta_hat|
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
