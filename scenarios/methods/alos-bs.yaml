description: "Method I: ALOS guidance + backstepping sliding-mode control, no disturbance observer"
label: "I ALOS+BS"
guidance:
  type: alos             # eqs 11, 12, 16
  k_alpha: 0.5
  k_beta: 0.5
  k_ct: 1.0
  k_cu: 1.0
controller:
  type: backstepping     # eqs 15, 20-35; the other gains take docs/model.md §6's shared defaults
  observer: false        # every tau_hat = 0; the sliding term stays (docs/model.md §5)
variants:
  frame: standard        # R1 of eq 8: standard | paper-eq8
  sgn: tanh              # sgn(x) ~ tanh(x/epsilon) | sign
search:                  # tunable gains for `auvbench tune` / `auvbench calibrate` (ties share one value)
  k_alpha: {keys: [guidance.k_alpha], bounds: [0.05, 5.0], scale: log}
  k_beta:  {keys: [guidance.k_beta],  bounds: [0.05, 5.0], scale: log}
  k_theta: {keys: [controller.k_theta], bounds: [0.5, 8.0], scale: log}
  k_psi:   {keys: [controller.k_psi],   bounds: [0.5, 8.0], scale: log}
  k_q:     {keys: [controller.k_q],     bounds: [0.2, 10.0], scale: log}
  k_r:     {keys: [controller.k_r],     bounds: [0.2, 10.0], scale: log}
  k_delta: {keys: [controller.k_delta_1, controller.k_delta_2, controller.k_delta_3], bounds: [0.0001, 1.0], scale: log}
