description: "The standard suite: the paper's two cases, two other paths, stronger and Gauss-Markov currents, plant uncertainty, the realistic vehicle and REMUS 100; 50 paired draws per family"
seed: 2026
baselines: [alos-bs, los-ndobs, ilos-ndobs, ndo-absc]   # always run; the normalised scores are measured against them
chunk_size: 10               # runs per chunk: the unit that is written, skipped on resume, and sent to workers
families:                    # each family draws from its own seed (sha256 of "<seed>/<name>"): independent strata
  - name: paper-case1
    group: paper
    scenario: case1
    runs: 50
    draws: &robust           # the robustness draws of the paper's studies, the plant left nominal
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
  - name: paper-case2
    group: paper
    scenario: case2
    runs: 50
    draws: *robust
  - name: helix
    group: paths
    scenario: helix-dive
    runs: 50
    draws: *robust
  - name: waypoints
    group: paths
    scenario: waypoints-case1
    runs: 50
    draws: *robust
  - name: strong-currents-case2
    group: currents
    description: "Case 2 with every current 1.5-2.5 times as strong as published"
    scenario: case2
    runs: 50
    draws:
      current:
        amplitude_scale: {uniform: [1.5, 2.5]}
        omega_scale: {uniform: [0.8, 1.2]}
        phase_offset: {uniform: [-3.141592653589793, 3.141592653589793]}
      disturbance:
        amplitude_scale: {uniform: [0.5, 1.5]}
      initial:
        x: {normal: [0.0, 1.0]}
        y: {normal: [0.0, 1.0]}
        psi: {uniform: [-0.2, 0.2]}
  - name: gauss-markov-currents
    group: currents
    scenario: gauss-markov-case2
    runs: 50
    draws: *robust
  - name: plant-uncertainty-case2
    group: plant
    description: "Case 2 with every Table 1 coefficient, the mass and the inertia of the plant +-20 % (controllers nominal)"
    scenario: case2
    runs: 50
    draws:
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
  - name: realistic-case2
    group: realism
    scenario: realistic-case2
    runs: 50
    draws: *robust
  - name: remus-case2
    group: remus
    scenario: remus-case2
    runs: 50
    draws: *robust
