description: "The fin-vehicle suite: the standard suite's realistic and REMUS families and MSS's REMUS mission, where fin-level autopilots can fly too; 50 paired draws per family"
# The standard suite's ideal families cannot take a law that commands the fins (its scoreboard aggregates only
# over the families every method ran), so the fin autopilots (alos3d-smc, ilos-smc) are ranked here, beside the
# paper's four, IV with a bounded ALOS and the 2024 ALOS with the paper's controller, on the vehicles with fins.
# The autopilots keep MSS's REMUS 100 gains on realistic-case2's Table 1 vehicle too (not retuned for it).
seed: 2026
baselines: [alos-bs, los-ndobs, ilos-ndobs, ndo-absc]   # always run; the normalised scores are measured against them
chunk_size: 10
families:                    # the same family names and draws as the standard suite: the same conditions
  - name: realistic-case2
    group: realism
    scenario: realistic-case2
    runs: 50
    draws: &robust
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
  - name: remus-case2
    group: remus
    scenario: remus-case2
    runs: 50
    draws: *robust
  - name: remus-mss-waypoints
    group: remus
    scenario: remus-mss-waypoints
    runs: 50
    draws:                   # as the study remus-mss-waypoints: the current's speed and the start
      current:
        amplitude_scale: {uniform: [0.7, 1.3]}
      initial:
        x: {normal: [0.0, 2.0]}
        y: {normal: [0.0, 2.0]}
        psi: {uniform: [-0.2, 0.2]}
