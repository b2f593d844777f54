description: "A REMUS survey: dive to 20 m and run a lawnmower of 200 m legs 60 m apart under a Gauss-Markov current (10 Hz control, DVL-INS errors)"
vehicle: remus100
actuators: vehicle
control: {rate_hz: 10.0}
sensors:                 # a DVL-aided INS, as realistic-case2
  seed: 2026
  position:
    sigma: 0.01
    drift: {sigma: 0.5, tau: 120.0}
  depth: {sigma: 0.01}
  pitch: {sigma: 0.0005}
  yaw: {sigma: 0.0009}
  rates: {sigma: 0.0002}
  velocity: {sigma: 0.007}
path:                    # cubic spline through the waypoints: the turns at the ends of the legs are ~30 m in
  type: waypoints        # radius, what REMUS makes with about half its rudder
  points: [[0.0, 0.0, 0.0], [60.0, 0.0, 10.0], [120.0, 0.0, 20.0], [220.0, 0.0, 20.0], [320.0, 0.0, 20.0],
           [360.0, 30.0, 20.0], [320.0, 60.0, 20.0], [220.0, 60.0, 20.0], [120.0, 60.0, 20.0], [80.0, 90.0, 20.0],
           [120.0, 120.0, 20.0], [220.0, 120.0, 20.0], [320.0, 120.0, 20.0]]
  s_range: [0.0, 1000.0]
current:                 # earth frame; a tidal mean plus first-order Gauss-Markov per axis (seeded, bounded)
  u: [{start: 0.0, terms: [{kind: const, a: 0.1}, {kind: gauss-markov, a: 0.1, tau: 60.0, bound: 0.3, seed: 11}]}]
  v: [{start: 0.0, terms: [{kind: const, a: -0.1}, {kind: gauss-markov, a: 0.1, tau: 60.0, bound: 0.3, seed: 12}]}]
  w: [{start: 0.0, terms: [{kind: gauss-markov, a: 0.02, tau: 30.0, bound: 0.06, seed: 13}]}]
initial: {x: 0.0, y: 0.0, z: 0.0, theta: 0.0, psi: 0.0, u_r: 0.15, v_r: 0.0, w_r: 0.0, q: 0.0, r: 0.0}
duration: 500.0
dt: 0.01
output_interval: 0.1
metrics:
  window_start: 0.0
limits:
  cross_track: 50.0
  vertical: 50.0
  pitch_deg: 85.0
