description: "Training draws for equal-budget tuning under realism: realistic case 2 with the robustness study's uncertainty, few draws"
scenario: realistic-case2
methods: [alos-bs, los-ndobs, ilos-ndobs, ndo-absc]
reference: ndo-absc
runs: 4                      # training draws per objective evaluation (auvbench tune --train overrides)
seed: 12                     # training seed; held-out draws use another (default: seed + 1000)
chunk_size: 10
draws:                       # the same distributions as realism-case2 (and robustness-case2)
  current:
    amplitude_scale: {uniform: [0.5, 1.5]}
    omega_scale: {uniform: [0.8, 1.2]}
    phase_offset: {uniform: [-3.141592653589793, 3.141592653589793]}
  disturbance:
    amplitude_scale: {uniform: [0.5, 1.5]}
  plant:
    scale: {uniform: [0.8, 1.2]}
  initial:
    x: {normal: [0.0, 1.0]}
    y: {normal: [0.0, 1.0]}
    psi: {uniform: [-0.2, 0.2]}
objective:                   # the objective of tuning-case2, unchanged: the same tuner, budget and objective
  metrics: [y_e_rmse, z_e_rmse]
  divergence_penalty: 10.0
  torque_penalty: 1.0
