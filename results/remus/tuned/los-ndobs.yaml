# Written by auvbench; the provenance section says how these gains were found.
description: 'Method II: conventional LOS (constant look-ahead) + NDO-based backstepping
  sliding-mode control -- tuned by auvbench tune on tuning-remus-case2'
name: los-ndobs-tuned
label: II LOS+NDOBS, tuned
guidance: {type: los, lookahead: 2.0006534520397787}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 3.737832084322331,
  k_psi: 0.657964185936468, k_u: 1.0, k_q: 5.3671534878442255, k_r: 2.0407593048077657,
  h_1: 13.246398177469342, h_2: 13.246398177469342, h_3: 13.246398177469342, k_delta_1: 0.12239184321883599,
  k_delta_2: 0.12239184321883599, k_delta_3: 0.12239184321883599, epsilon: 0.05, T_f: 0.05,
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
  tuned_from: los-ndobs
  study: tuning-remus-case2
  study_hash: 222f2fcc678907a580052fb7cada0f9719eab966be60f14faf4a2189de7d8aae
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
  objective_value: 2.5482268042641856
  default_objective_value: 2.742844306463776
  gains_at_bounds: []
  auvbench_version: 0.1.0
