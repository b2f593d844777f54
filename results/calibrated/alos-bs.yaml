# Written by auvbench; the provenance section says how these gains were found.
description: 'Method I: ALOS guidance + backstepping sliding-mode control, no disturbance
  observer -- calibrated to the paper''s Tables 2-3'
name: alos-bs-calibrated
label: I ALOS+BS, calibrated
guidance: {type: alos, k_alpha: 0.05000000000003596, k_beta: 0.7980873756624578, k_ct: 1.0,
  k_cu: 1.0, leakage: 0.0, freeze_on_saturation: false}
controller: {type: backstepping, observer: false, k_b: 1.0, k_1: 1.0, k_theta: 2.5579716492880857,
  k_psi: 1.0556600687196278, k_u: 1.0, k_q: 0.20000000000005155, k_r: 9.999999999981942,
  h_1: 5.0, h_2: 5.0, h_3: 5.0, k_delta_1: 0.00415354946893236, k_delta_2: 0.00415354946893236,
  k_delta_3: 0.00415354946893236, epsilon: 0.05, T_f: 0.05, u_d: 1.8}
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
  made_by: auvbench calibrate --to paper
  calibrated_from: alos-bs
  engine: lanes
  budget: 16000
  simulations: 16000
  search_seed: 0
  loss: 0.026563172521575223
  scenarios: [case1, case2]
  gains_at_bounds: [k_alpha, k_q, k_r]
  auvbench_version: 0.1.0
