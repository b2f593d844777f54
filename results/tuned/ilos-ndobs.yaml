# Written by auvbench; the provenance section says how these gains were found.
description: 'Method III: integral LOS (Borhaug-Caharija form) + NDO-based backstepping
  sliding-mode control -- tuned by auvbench tune on tuning-case2'
name: ilos-ndobs-tuned
label: III ILOS+NDOBS, tuned
guidance: {type: ilos, lookahead: 3.8473582572692293, sigma_y: 0.0578400413711083,
  sigma_z: 0.0578400413711083}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 0.9514768729322963,
  k_psi: 0.5183712174102731, k_u: 1.0, k_q: 0.3110979418289764, k_r: 0.20457069153970162,
  h_1: 18.311762179977503, h_2: 18.311762179977503, h_3: 18.311762179977503, k_delta_1: 0.07913879914438919,
  k_delta_2: 0.07913879914438919, k_delta_3: 0.07913879914438919, epsilon: 0.05, T_f: 0.05,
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
  objective_value: 1.4440189366613139
  default_objective_value: 13.325219893411944
  gains_at_bounds: [k_r]
  auvbench_version: 0.1.0
