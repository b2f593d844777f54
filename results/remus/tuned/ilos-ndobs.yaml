# Written by auvbench; the provenance section says how these gains were found.
description: 'Method III: integral LOS (Borhaug-Caharija form) + NDO-based backstepping
  sliding-mode control -- tuned by auvbench tune on tuning-remus-case2'
name: ilos-ndobs-tuned
label: III ILOS+NDOBS, tuned
guidance: {type: ilos, lookahead: 2.064074940963023, sigma_y: 0.05902712077057078,
  sigma_z: 0.05902712077057078}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 3.023503783058979,
  k_psi: 1.0782605416149245, k_u: 1.0, k_q: 1.391903248807144, k_r: 3.496566731839275,
  h_1: 10.879852765402209, h_2: 10.879852765402209, h_3: 10.879852765402209, k_delta_1: 0.16705881778072101,
  k_delta_2: 0.16705881778072101, k_delta_3: 0.16705881778072101, epsilon: 0.05, T_f: 0.05,
  u_d: 1.8}
variants: {frame: standard, sgn: tanh, observer_input: achieved}
thrust_limits: {X: null, M: null, N: null}
thrust_rates: {X: null, M: null, N: null}
actuator_time_constant: 0.05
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
  study: tuning-remus-case2
  study_hash: 222f2fcc678907a580052fb7cada0f9719eab966be60f14faf4a2189de7d8aae
  training_draws: 4
  training_seed: 12
  search_seed: 0
  engine: scalar
  budget: 1024
  simulations: 1024
  objective:
    metrics: [y_e_rmse, z_e_rmse]
    divergence_penalty: 10.0
    torque_penalty: 1.0
  objective_value: 2.584525680993157
  default_objective_value: 2.8811383063997464
  gains_at_bounds: []
  auvbench_version: 0.1.0
