# Written by auvbench; the provenance section says how these gains were found.
description: 'Method II: conventional LOS (constant look-ahead) + NDO-based backstepping
  sliding-mode control -- calibrated to the paper''s Tables 2-3'
name: los-ndobs-calibrated
label: II LOS+NDOBS, calibrated
guidance: {type: los, lookahead: 2.193459432463602}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 0.7846547317009713,
  k_psi: 1.6808874933009255, k_u: 1.0, k_q: 0.8250495159520358, k_r: 1.8252231054791948,
  h_1: 0.7325142526512256, h_2: 0.7325142526512256, h_3: 0.7325142526512256, k_delta_1: 0.00010000000000045483,
  k_delta_2: 0.00010000000000045483, k_delta_3: 0.00010000000000045483, epsilon: 0.05,
  T_f: 0.05, u_d: 1.8}
variants: {frame: standard, sgn: tanh, observer_input: achieved}
thrust_limits: {X: null, M: null, N: null}
thrust_rates: {X: null, M: null, N: null}
actuator_time_constant: 0.05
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
  engine: lanes
  budget: 16000
  simulations: 16000
  search_seed: 0
  loss: 0.5237592262517501
  scenarios: [case1, case2]
  gains_at_bounds: [k_delta]
  auvbench_version: 0.1.0
