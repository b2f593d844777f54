# Written by auvbench; the provenance section says how these gains were found.
description: 'Method IV (proposed): ALOS guidance + NDO-based backstepping sliding-mode
  control (NDO-ABSC) -- tuned by auvbench tune on tuning-case2'
name: ndo-absc-tuned
label: IV NDO-ABSC, tuned
guidance: {type: alos, k_alpha: 0.27594694664301084, k_beta: 0.05310662661905874,
  k_ct: 1.0, k_cu: 1.0, leakage: 0.0, freeze_on_saturation: false}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 5.536262320586928,
  k_psi: 0.5167907057753492, k_u: 1.0, k_q: 0.3966640499178479, k_r: 0.2162080698317276,
  h_1: 2.647451330866031, h_2: 2.647451330866031, h_3: 2.647451330866031, k_delta_1: 0.01930617818599986,
  k_delta_2: 0.01930617818599986, k_delta_3: 0.01930617818599986, epsilon: 0.05, T_f: 0.05,
  u_d: 1.8}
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
  h:
    keys: [controller.h_1, controller.h_2, controller.h_3]
    bounds: [0.5, 20.0]
    scale: log
provenance:
  made_by: auvbench tune
  tuned_from: ndo-absc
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
  objective_value: 1.7685368297631914
  default_objective_value: 18.64639627602695
  gains_at_bounds: []
  auvbench_version: 0.1.0
