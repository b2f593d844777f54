# Written by auvbench; the provenance section says how these gains were found.
description: 'Method IV (proposed): ALOS guidance + NDO-based backstepping sliding-mode
  control (NDO-ABSC) -- tuned by auvbench tune on tuning-case2'
name: ndo-absc-tuned
guidance: {type: alos, k_alpha: 0.2849238021198689, k_beta: 0.06267587771620255, k_ct: 1.0,
  k_cu: 1.0}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 4.584181465630024,
  k_psi: 0.5121841465032178, k_u: 1.0, k_q: 1.365483335856225, k_r: 0.3171288674250447,
  h_1: 2.597564795218018, h_2: 2.597564795218018, h_3: 2.597564795218018, k_delta_1: 0.007064376746113142,
  k_delta_2: 0.007064376746113142, k_delta_3: 0.007064376746113142, epsilon: 0.05,
  T_f: 0.05, u_d: 1.8}
variants: {frame: standard, sgn: tanh}
thrust_limits: {X: null, M: null, N: null}
search:
  k_alpha:
    keys: [guidance.k_alpha]
    bounds: [0.05, 5.0]
    scale: log
  k_beta:
    keys: [guidance.k_beta]
    bounds: [0.05, 5.0]
    scale: log
  k_theta:
    keys: [controller.k_theta]
    bounds: [0.5, 8.0]
    scale: log
  k_psi:
    keys: [controller.k_psi]
    bounds: [0.5, 8.0]
    scale: log
  k_q:
    keys: [controller.k_q]
    bounds: [0.2, 10.0]
    scale: log
  k_r:
    keys: [controller.k_r]
    bounds: [0.2, 10.0]
    scale: log
  k_delta:
    keys: [controller.k_delta_1, controller.k_delta_2, controller.k_delta_3]
    bounds: [0.0001, 1.0]
    scale: log
  h:
    keys: [controller.h_1, controller.h_2, controller.h_3]
    bounds: [0.5, 20.0]
    scale: log
provenance:
  made_by: auvbench tune
  tuned_from: ndo-absc
  study: tuning-case2
  study_hash: 2b2219532badcf0c51025a255ece2cec5582156530fd991b126662771a7422e9
  training_draws: 4
  training_seed: 11
  search_seed: 0
  budget: 1024
  simulations: 1024
  objective:
    metrics: [y_e_rmse, z_e_rmse]
    divergence_penalty: 10.0
    torque_penalty: 1.0
  objective_value: 0.8210769376666507
  default_objective_value: 8.94066062356685
  gains_at_bounds: [k_psi]
  auvbench_version: 0.1.0
