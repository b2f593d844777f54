# Written by auvbench; the provenance section says how these gains were found.
description: 'Method IV (proposed): ALOS guidance + NDO-based backstepping sliding-mode
  control (NDO-ABSC) -- calibrated to the paper''s Tables 2-3'
name: ndo-absc-calibrated
guidance: {type: alos, k_alpha: 0.16523651058628197, k_beta: 0.6084742307558854, k_ct: 1.0,
  k_cu: 1.0}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 0.6746515161901743,
  k_psi: 7.920210391256258, k_u: 1.0, k_q: 0.22729174457826742, k_r: 8.461919778622724,
  h_1: 0.5111274586927466, h_2: 0.5111274586927466, h_3: 0.5111274586927466, k_delta_1: 0.32899350831757085,
  k_delta_2: 0.32899350831757085, k_delta_3: 0.32899350831757085, epsilon: 0.05, T_f: 0.05,
  u_d: 1.8}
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
  h:
    keys: [controller.h_1, controller.h_2, controller.h_3]
    bounds: [0.5, 20.0]
    scale: log
provenance:
  made_by: auvbench calibrate --to paper
  calibrated_from: ndo-absc
  budget: 1600
  simulations: 1600
  search_seed: 0
  loss: 0.3676132899678624
  scenarios: [case1, case2]
  gains_at_bounds: [k_psi, h]
  auvbench_version: 0.1.0
