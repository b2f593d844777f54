description: "Method IV with conditional integration of its ALOS estimates (frozen while the fins saturate): an anti-windup remedy of eq. (16)"
label: "IV conditional"
# The paper's law (eq. 16) integrates alpha_hat and beta_hat without bound; while the fins saturate the errors
# persist and the estimates wind up. Conditional integration, the classic anti-windup of an integrator (Astrom
# & Hagglund 2006, Sec. 3.5), freezes each estimate while the input acting on its error is at its limit:
# alpha_hat while the stern planes (pitch moment) saturate, beta_hat while the rudder (yaw moment) does. It
# needs no parameter; with ideal actuators it acts only where a method's thrust_limits clip the command.
guidance:
  type: alos
  k_alpha: 0.5
  k_beta: 0.5
  k_ct: 1.0
  k_cu: 1.0
  freeze_on_saturation: true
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
