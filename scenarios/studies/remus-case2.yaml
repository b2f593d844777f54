description: "REMUS 100 on case 2 (remus-case2) with the robustness draws but the plant's (a 6-DOF plant has no Table 1 entries): currents, disturbances, start, navigation errors"
scenario: remus-case2
methods: [alos-bs, los-ndobs, ilos-ndobs, ndo-absc, ndo-absc-projected, ndo-absc-leakage, ndo-absc-conditional, alos3d-bs, alos3d-smc, ilos-smc]
reference: ndo-absc-projected   # paired comparisons against IV as it can survive
runs: 200
seed: 2026
chunk_size: 10
draws:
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
