# Written by auvbench; the provenance section says how these gains were found.
description: 'Method IV (proposed): ALOS guidance + NDO-based backstepping sliding-mode
  control (NDO-ABSC) -- calibrated to the paper''s Tables 2-3'
name: ndo-absc-calibrated
label: IV NDO-ABSC, calibrated
guidance: {type: alos, k_alpha: 0.3888918546818888, k_beta: 0.6064209882594218, k_ct: 1.0,
  k_cu: 1.0, leakage: 0.0, freeze_on_saturation: false}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 0.5000000000011882,
  k_psi: 7.999999999956363, k_u: 1.0, k_q: 0.20000000000172574, k_r: 9.99999999994115,
  h_1: 0.5000000000022675, h_2: 0.5000000000022675, h_3: 0.5000000000022675, k_delta_1: 0.10082880051275546,
  k_delta_2: 0.10082880051275546, k_delta_3: 0.10082880051275546, epsilon: 0.05, T_f: 0.05,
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
  made_by: auvbench calibrate --to paper
  calibrated_from: ndo-absc
  engine: lanes
  budget: 16000
  simulations: 16000
  search_seed: 0
  loss: 0.27671035364199476
  scenarios: [case1, case2]
  gains_at_bounds: [k_theta, k_psi, k_q, k_r, h]
  auvbench_version: 0.1.0
