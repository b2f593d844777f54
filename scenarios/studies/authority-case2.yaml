description: "Realistic case 2 from Fossen's weak fins to Prestero's and beyond: every fin area scaled, random current phases and sensor errors"
scenario: realistic-case2
methods: [alos-bs, los-ndobs, ilos-ndobs, ndo-absc, ndo-absc-projected]
reference: ndo-absc-projected
runs: 10                     # random draws per sweep point (the band of the sweep figure)
seed: 8
chunk_size: 10
draws:
  current:
    phase_offset: {uniform: [-3.141592653589793, 3.141592653589793]}
sweep:                       # actuators.scale multiplies both fin areas: 0.16 x gives the moments of Fossen's
  actuators.scale: [0.16, 3.0, 8]   # lift slopes (2.5-3.5 N m at 1.8 m/s), 1 is Prestero's (15 N m)
