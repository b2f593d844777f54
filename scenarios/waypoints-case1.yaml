description: "A survey through waypoints (cubic spline, natural ends), case 1's constant current and eq 38 disturbances"
vehicle: table1
path:
  type: waypoints
  points: [[0.0, 0.0, 0.0], [60.0, 20.0, 5.0], [120.0, -10.0, 10.0], [180.0, 30.0, 12.0], [240.0, 0.0, 20.0],
           [300.0, 10.0, 25.0], [360.0, -20.0, 25.0], [420.0, 0.0, 30.0], [480.0, 0.0, 30.0], [540.0, 20.0, 35.0],
           [600.0, 0.0, 40.0]]
  s_range: [0.0, 600.0]      # c_max of eq 12 is sampled over the whole spline
current: {u: 0.15, v: 0.15, w: 0.1}
disturbance:
  u: [{start: 0.0, terms: [{kind: sin, a: 0.3, omega: 0.3}]}]
  q: [{start: 0.0, terms: [{kind: sin, a: 0.2, omega: 0.5}]}]
  r: [{start: 0.0, terms: [{kind: cos, a: 0.2, omega: 0.3}]}]
initial: {x: 2.0, y: 5.0, z: 0.0, theta: 0.0, psi: 0.2, u_r: 0.15, v_r: 0.0, w_r: 0.0, q: 0.0, r: 0.0}
duration: 300.0
dt: 0.01
output_interval: 0.1
metrics: {window_start: 0.0}
limits: {cross_track: 50.0, vertical: 50.0, pitch_deg: 85.0}
