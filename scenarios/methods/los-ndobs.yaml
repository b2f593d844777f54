description: "Method II: conventional LOS (constant look-ahead) + NDO-based backstepping sliding-mode control"
label: "II LOS+NDOBS"
guidance:
  type: los
  lookahead: 2.5         # Delta in vehicle lengths L
controller:
  type: backstepping
  observer: true
variants:
  frame: standard
  sgn: tanh
search:                  # tunable gains for `auvbench tune` / `auvbench calibrate` (ties share one value)
  lookahead: {keys: [guidance.lookahead], bounds: [1.0, 5.0], scale: linear}
  k_theta: {keys: [controller.k_theta], bounds: [0.5, 8.0], scale: log}
  k_psi:   {keys: [controller.k_psi],   bounds: [0.5, 8.0], scale: log}
  k_q:     {keys: [controller.k_q],     bounds: [0.2, 10.0], scale: log}
  k_r:     {keys: [controller.k_r],     bounds: [0.2, 10.0], scale: log}
  k_delta: {keys: [controller.k_delta_1, controller.k_delta_2, controller.k_delta_3], bounds: [0.0001, 1.0], scale: log}
  h:       {keys: [controller.h_1, controller.h_2, controller.h_3], bounds: [0.5, 20.0], scale: log}
