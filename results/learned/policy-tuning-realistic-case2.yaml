# Written by auvbench; the provenance section says how these gains were found.
description: 'A learned policy: a 19-16-3 tanh network from the observations to the
  propeller and fin commands (or X, M, N), behind method III''s integral LOS; untrained
  here (its seeded start), trained by `auvbench train` -- trained by auvbench train
  on tuning-realistic-case2'
name: policy-tuning-realistic-case2
label: learned policy (realistic-case2)
guidance: {type: ilos, lookahead: 2.5, sigma_y: 0.3, sigma_z: 0.3}
controller:
  type: policy
  weights: policy-tuning-realistic-case2.npz
  init_seed: 0
  hidden: [16]
  activation: tanh
  T_f: 0.05
  k_b: 1.0
  k_1: 1.0
variants: {frame: standard, sgn: tanh, observer_input: achieved}
thrust_limits: {X: null, M: null, N: null}
thrust_rates: {X: null, M: null, N: null}
actuator_time_constant: 0.05
search: {}
provenance:
  made_by: auvbench train
  trained_from: policy
  study: tuning-realistic-case2
  study_hash: a6604790c5a265e5e856172fb2e8aea337edc1d1dec23cf47a7c3e01f65fe846
  training_draws: 4
  training_seed: 12
  search: {kind: openai-es, population: 16, sigma: 0.05, learning_rate: 0.02, seed: 0}
  budget: 30600
  simulations: 30600
  generations: 450
  objective:
    metrics: [y_e_rmse, z_e_rmse]
    divergence_penalty: 10.0
    torque_penalty: 1.0
  progress_weight: 10.0
  objective_value: 0.9250203118558438
  initial_objective_value: 19.24565927834547
  weights_sha256: c8dcf8ba52b586cbe994bd130a09ad36daa3e3f0ec73e8a91b7228095f3ade10
  auvbench_version: 0.1.0
