description: "Realistic case 2 from perfect navigation to three times the DVL-INS errors: every sensor sigma scaled, random current phases and sensor draws"
scenario: realistic-case2
methods: [alos-bs, los-ndobs, ilos-ndobs, ndo-absc, ndo-absc-projected]
reference: ndo-absc-projected
runs: 10                     # random draws per sweep point (the band of the sweep figure)
seed: 9
chunk_size: 10
draws:
  current:
    phase_offset: {uniform: [-3.141592653589793, 3.141592653589793]}
sweep:                       # sensors.scale multiplies every sigma of the scenario's sensors section:
  sensors.scale: [0.0, 3.0, 7]      # 0 is perfect navigation, 1 the DVL-INS of realistic-case2
