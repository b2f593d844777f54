# Written by auvbench; the provenance section says how these gains were found.
description: 'Method III: integral LOS (Borhaug-Caharija form) + NDO-based backstepping
  sliding-mode control -- tuned by auvbench tune on tuning-case2'
name: ilos-ndobs-tuned
guidance: {type: ilos, lookahead: 2.1806662469867133, sigma_y: 0.1262695573982736,
  sigma_z: 0.1262695573982736}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 5.0097986970119,
  k_psi: 0.8981101577257026, k_u: 1.0, k_q: 1.7927424124825044, k_r: 0.20500898613094576,
  h_1: 3.8578427398069906, h_2: 3.8578427398069906, h_3: 3.8578427398069906, k_delta_1: 0.01550324292419828,
  k_delta_2: 0.01550324292419828, k_delta_3: 0.01550324292419828, epsilon: 0.05, T_f: 0.05,
  u_d: 1.8}
variants: {frame: standard, sgn: tanh}
thrust_limits: {X: null, M: null, N: null}
search:
  lookahead:
    keys: [guidance.lookahead]
    bounds: [1.0, 5.0]
    scale: linear
  sigma:
    keys: [guidance.sigma_y, guidance.sigma_z]
    bounds: [0.05, 2.0]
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
  tuned_from: ilos-ndobs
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
  objective_value: 0.7736659184142277
  default_objective_value: 6.434233630345359
  gains_at_bounds: [k_r]
  auvbench_version: 0.1.0
