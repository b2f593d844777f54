description: "A learned linear policy: the 19 observations straight to the 3 tanh outputs (no hidden layer), behind method III's integral LOS; untrained here (its seeded start), trained by `auvbench train`"
label: "linear policy"
guidance:
  type: ilos             # the guidance angles among its observations: III's, the most robust of the four
  lookahead: 2.5
  sigma_y: 0.3
  sigma_z: 0.3
controller:
  type: policy
  hidden: []             # 48 weights: what evolution strategies searches fastest (see results/learned/)
  activation: tanh
  init_seed: 0
