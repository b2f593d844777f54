description: "Open loop: a fixed thrust schedule, to check the plant on its own (no guidance, no feedback)"
label: "open loop"
guidance:
  type: none
controller:
  type: open-loop
  thrust:                # N, N m; same schedule format as currents
    X: 30.0
    M: [{start: 0.0, terms: [{kind: sin, a: 0.5, omega: 0.2}]}]
    N: [{start: 0.0, terms: [{kind: cos, a: 1.0, omega: 0.1}]}]
