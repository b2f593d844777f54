# Written by auvbench; the provenance section says how these gains were found.
description: 'Method II: conventional LOS (constant look-ahead) + NDO-based backstepping
  sliding-mode control -- tuned by auvbench tune on tuning-case2'
name: los-ndobs-tuned
guidance: {type: los, lookahead: 1.6258123018061204}
controller: {type: backstepping, observer: true, k_b: 1.0, k_1: 1.0, k_theta: 2.2396923512075477,
  k_psi: 0.5008850893475167, k_u: 1.0, k_q: 6.411181929317978, k_r: 0.20251410658766938,
  h_1: 5.584396336522639, h_2: 5.584396336522639, h_3: 5.584396336522639, k_delta_1: 0.00909409765162184,
  k_delta_2: 0.00909409765162184, k_delta_3: 0.00909409765162184, epsilon: 0.05, T_f: 0.05,
  u_d: 1.8}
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
  made_by: auvbench tune
  tuned_from: los-ndobs
  study: tuning-case2
  study_hash: 2b2219532badcf0c51025a255ece2cec5582156530fd991b126662771a7422e9
  training_draws: 4
  training_seed: 11
  search_seed: 0
  budget: 1024
  simulations: 1024
  objective:
    metrics: [y_e_rmse, z_e_rmse]
    divergence_penalty: 10.0
    torque_penalty: 1.0
  objective_value: 0.7047010605721846
  default_objective_value: 6.399241512077187
  gains_at_bounds: [k_psi, k_r]
  auvbench_version: 0.1.0
