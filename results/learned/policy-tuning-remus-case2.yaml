# Written by auvbench; the provenance section says how these gains were found.
description: 'A learned policy: a 19-16-3 tanh network from the observations to the
  propeller and fin commands (or X, M, N), behind method III''s integral LOS; untrained
  here (its seeded start), trained by `auvbench train` -- trained by auvbench train
  on tuning-remus-case2'
name: policy-tuning-remus-case2
label: learned policy (remus-case2)
guidance: {type: ilos, lookahead: 2.5, sigma_y: 0.3, sigma_z: 0.3}
controller:
  type: policy
  weights: policy-tuning-remus-case2.npz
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
  study: tuning-remus-case2
  study_hash: 222f2fcc678907a580052fb7cada0f9719eab966be60f14faf4a2189de7d8aae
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
  objective_value: 2.4212669515665253
  initial_objective_value: 19.17547008114673
  weights_sha256: e167b2a233c4361ecd804fb0630b82edfe40d0fd824b644788320458b17c2be7
  auvbench_version: 0.1.0
