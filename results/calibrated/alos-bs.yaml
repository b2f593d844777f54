# Written by auvbench; the provenance section says how these gains were found.
description: 'Method I: ALOS guidance + backstepping sliding-mode control, no disturbance
  observer -- calibrated to the paper''s Tables 2-3'
name: alos-bs-calibrated
guidance: {type: alos, k_alpha: 0.05022404468124479, k_beta: 0.7888557295234441, k_ct: 1.0,
  k_cu: 1.0}
controller: {type: backstepping, observer: false, k_b: 1.0, k_1: 1.0, k_theta: 1.4371530150171739,
  k_psi: 0.9955531547463887, k_u: 1.0, k_q: 0.36740869781797175, k_r: 2.349026631772434,
  h_1: 5.0, h_2: 5.0, h_3: 5.0, k_delta_1: 0.009755721332324005, k_delta_2: 0.009755721332324005,
  k_delta_3: 0.009755721332324005, epsilon: 0.05, T_f: 0.05, u_d: 1.8}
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
provenance:
  made_by: auvbench calibrate --to paper
  calibrated_from: alos-bs
  budget: 1600
  simulations: 1600
  search_seed: 0
  loss: 0.04885777392812094
  scenarios: [case1, case2]
  gains_at_bounds: [k_alpha]
  auvbench_version: 0.1.0
