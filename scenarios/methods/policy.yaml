description: "A learned policy: a 19-16-3 tanh network from the observations to the propeller and fin commands (or X, M, N), behind method III's integral LOS; untrained here (its seeded start), trained by `auvbench train`"
label: "learned policy"
guidance:
  type: ilos             # the guidance angles among its observations: III's, the most robust of the four
  lookahead: 2.5
  sigma_y: 0.3
  sigma_z: 0.3
controller:
  type: policy
  hidden: [16]
  activation: tanh
  init_seed: 0           # no weights file: the seeded start (auvbench.model.control.policy.initial_weights)
