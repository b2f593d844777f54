description: "Case 2 under weaker and stronger currents: every current amplitude scaled, random current phases"
scenario: case2
methods: [alos-bs, los-ndobs, ilos-ndobs, ndo-absc]
reference: ndo-absc
runs: 10                     # random draws per sweep point (the band of the sweep figure)
seed: 7
chunk_size: 10
draws:
  current:
    phase_offset: {uniform: [-3.141592653589793, 3.141592653589793]}
sweep:                       # default grid; `auvbench sweep ... --param NAME=LO:HI:N` replaces it
  current.scale: [0.5, 2.0, 7]
