# Written by auvbench; the provenance section says how these gains were found.
description: 'Method I: ALOS guidance + backstepping sliding-mode control, no disturbance
  observer -- tuned by auvbench tune on tuning-remus-case2'
name: alos-bs-tuned
label: I ALOS+BS, tuned
guidance: {type: alos, k_alpha: 0.36177170341335124, k_beta: 4.122322383640553, k_ct: 1.0,
  k_cu: 1.0, leakage: 0.0, freeze_on_saturation: false}
controller: {type: backstepping, observer: false, k_b: 1.0, k_1: 1.0, k_theta: 0.6320903181447184,
  k_psi: 0.9505316074757691, k_u: 1.0, k_q: 2.353418365169539, k_r: 0.5379769199644192,
  h_1: 5.0, h_2: 5.0, h_3: 5.0, k_delta_1: 0.0031973572598721677, k_delta_2: 0.0031973572598721677,
  k_delta_3: 0.0031973572598721677, epsilon: 0.05, T_f: 0.05, u_d: 1.8}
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
  study: tuning-remus-case2
  study_hash: 222f2fcc678907a580052fb7cada0f9719eab966be60f14faf4a2189de7d8aae
  training_draws: 4
  training_seed: 12
  search_seed: 0
  engine: scalar
  budget: 1024
  simulations: 256
  objective:
    metrics: [y_e_rmse, z_e_rmse]
    divergence_penalty: 10.0
    torque_penalty: 1.0
  objective_value: 10.0
  default_objective_value: 10.0
  gains_at_bounds: []
  auvbench_version: 0.1.0
