# Written by auvbench; the provenance section says how these gains were found.
description: 'Method III: integral LOS (Borhaug-Caharija form) + NDO-based backstepping
  sliding-mode control -- tuned by auvbench tune on tuning-realistic-case2'
name: ilos-ndobs-tuned
label: III ILOS+NDOBS, tuned
guidance: {type: ilos, lookahead: 1.0782072076847133, sigma_y: 0.3234159041588231,
  sigma_z: 0.3234159041588231}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 0.6343601359999642,
  k_psi: 0.6903214963610511, k_u: 1.0, k_q: 3.8733452914533806, k_r: 5.773913513720665,
  h_1: 8.069714182841508, h_2: 8.069714182841508, h_3: 8.069714182841508, k_delta_1: 0.618551889673472,
  k_delta_2: 0.618551889673472, k_delta_3: 0.618551889673472, epsilon: 0.05, T_f: 0.05,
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
  study: tuning-realistic-case2
  study_hash: a6604790c5a265e5e856172fb2e8aea337edc1d1dec23cf47a7c3e01f65fe846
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
  objective_value: 0.9651992978416688
  default_objective_value: 1.2631228382419277
  gains_at_bounds: []
  auvbench_version: 0.1.0
