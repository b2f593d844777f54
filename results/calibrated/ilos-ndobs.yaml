# Written by auvbench; the provenance section says how these gains were found.
description: 'Method III: integral LOS (Borhaug-Caharija form) + NDO-based backstepping
  sliding-mode control -- calibrated to the paper''s Tables 2-3'
name: ilos-ndobs-calibrated
label: III ILOS+NDOBS, calibrated
guidance: {type: ilos, lookahead: 1.5942896471085495, sigma_y: 0.08340475796027533,
  sigma_z: 0.08340475796027533}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 0.5000217796061119,
  k_psi: 1.1545111472436096, k_u: 1.0, k_q: 0.20003621066745134, k_r: 6.488794812384938,
  h_1: 0.5000187575683318, h_2: 0.5000187575683318, h_3: 0.5000187575683318, k_delta_1: 0.04246801847165543,
  k_delta_2: 0.04246801847165543, k_delta_3: 0.04246801847165543, epsilon: 0.05, T_f: 0.05,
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
  made_by: auvbench calibrate --to paper
  calibrated_from: ilos-ndobs
  engine: lanes
  budget: 16000
  simulations: 16000
  search_seed: 0
  loss: 0.018363842345909494
  scenarios: [case1, case2]
  gains_at_bounds: [k_theta, k_q, h]
  auvbench_version: 0.1.0
