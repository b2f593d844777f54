# Written by auvbench; the provenance section says how these gains were found.
description: 'Method II: conventional LOS (constant look-ahead) + NDO-based backstepping
  sliding-mode control -- calibrated to the paper''s Tables 2-3'
name: los-ndobs-calibrated
guidance: {type: los, lookahead: 2.213028100403925}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 0.9078480471411607,
  k_psi: 2.256686321268013, k_u: 1.0, k_q: 0.7707381920447248, k_r: 1.5926818232242606,
  h_1: 0.6896653584806028, h_2: 0.6896653584806028, h_3: 0.6896653584806028, k_delta_1: 0.00010140961345422942,
  k_delta_2: 0.00010140961345422942, k_delta_3: 0.00010140961345422942, epsilon: 0.05,
  T_f: 0.05, u_d: 1.8}
variants: {frame: standard, sgn: tanh}
thrust_limits: {X: null, M: null, N: null}
search:
  lookahead:
    keys: [guidance.lookahead]
    bounds: [1.0, 5.0]
    scale: linear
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
  calibrated_from: los-ndobs
  budget: 1600
  simulations: 1600
  search_seed: 0
  loss: 0.5252621613279709
  scenarios: [case1, case2]
  gains_at_bounds: [k_delta]
  auvbench_version: 0.1.0
