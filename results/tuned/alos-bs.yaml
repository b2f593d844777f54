# Written by auvbench; the provenance section says how these gains were found.
description: 'Method I: ALOS guidance + backstepping sliding-mode control, no disturbance
  observer -- tuned by auvbench tune on tuning-case2'
name: alos-bs-tuned
label: I ALOS+BS, tuned
guidance: {type: alos, k_alpha: 0.15290013911188602, k_beta: 0.05031835863742311,
  k_ct: 1.0, k_cu: 1.0, leakage: 0.0, freeze_on_saturation: false}
controller: {type: backstepping, observer: false, k_b: 1.0, k_1: 1.0, k_theta: 5.0163230785430635,
  k_psi: 3.425530070268006, k_u: 1.0, k_q: 2.1582083793230025, k_r: 0.22161600026717848,
  h_1: 5.0, h_2: 5.0, h_3: 5.0, k_delta_1: 0.017052429251047878, k_delta_2: 0.017052429251047878,
  k_delta_3: 0.017052429251047878, epsilon: 0.05, T_f: 0.05, u_d: 1.8}
variants: {frame: standard, sgn: tanh, observer_input: achieved}
thrust_limits: {X: null, M: null, N: null}
thrust_rates: {X: null, M: null, N: null}
actuator_time_constant: 0.05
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
provenance:
  made_by: auvbench tune
  tuned_from: alos-bs
  study: tuning-case2
  study_hash: fdb709387e9a15553303a363663b81078b2322a988072a79c69886705fd773c2
  training_draws: 4
  training_seed: 11
  search_seed: 0
  engine: lanes
  budget: 1024
  simulations: 1024
  objective:
    metrics: [y_e_rmse, z_e_rmse]
    divergence_penalty: 10.0
    torque_penalty: 1.0
  objective_value: 2.0136525959665432
  default_objective_value: 17.481426634280925
  gains_at_bounds: [k_beta]
  auvbench_version: 0.1.0
