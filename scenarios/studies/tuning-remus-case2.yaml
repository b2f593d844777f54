description: "Training draws for equal-budget tuning on REMUS 100: remus-case2 with the REMUS study's draws, few draws"
scenario: remus-case2
methods: [alos-bs, los-ndobs, ilos-ndobs, ndo-absc]
reference: ndo-absc
runs: 4
seed: 12
chunk_size: 10
draws:                       # the distributions of the remus-case2 study
  current:
    amplitude_scale: {uniform: [0.5, 1.5]}
    omega_scale: {uniform: [0.8, 1.2]}
    phase_offset: {uniform: [-3.141592653589793, 3.141592653589793]}
  disturbance:
    amplitude_scale: {uniform: [0.5, 1.5]}
  initial:
    x: {normal: [0.0, 1.0]}
    y: {normal: [0.0, 1.0]}
    psi: {uniform: [-0.2, 0.2]}
objective:                   # the objective of tuning-case2, unchanged (torque penalty against remus100's limits)
  metrics: [y_e_rmse, z_e_rmse]
  divergence_penalty: 10.0
  torque_penalty: 1.0
