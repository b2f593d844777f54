description: "MSS's REMUS 100 mission (remus-mss-waypoints) with paired draws: the current's speed, the start, the navigation errors; the 2024 ALOS and MSS's autopilots beside the paper's laws"
scenario: remus-mss-waypoints
methods: [alos3d-smc, ilos-smc, alos3d-bs, alos-bs, los-ndobs, ilos-ndobs, ndo-absc, ndo-absc-projected, ndo-absc-conditional]
reference: alos3d-smc    # paired comparisons against the state of the art as MSS flies it
runs: 50
seed: 2026
chunk_size: 10
draws:
  current:
    amplitude_scale: {uniform: [0.7, 1.3]}   # 0.35-0.65 m/s at the start, 0.46-0.85 m/s after 800 s
  initial:
    x: {normal: [0.0, 2.0]}
    y: {normal: [0.0, 2.0]}
    psi: {uniform: [-0.2, 0.2]}
