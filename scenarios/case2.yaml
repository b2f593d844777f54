description: "Case 2 of the paper: S-curve (eq 37), piecewise time-varying currents (eq 39) and disturbances (eq 40)"
vehicle: table1
path:
  type: s-curve          # x = s, y = 50 sin(pi s / 50), z = 0.1 s  (eq 37)
  amplitude: 50.0
  half_period: 50.0
  slope: 0.1
  s_range: [0.0, 100.0]
current:                 # eq 39 (u_cx, v_cy, w_cz), applied in the earth frame like case 1 (docs/model.md §7)
  u:
    - {start: 0.0,   terms: [{kind: sin, a: 0.2,  omega: 0.3}]}
    - {start: 100.0, terms: [{kind: cos, a: 0.3,  omega: 0.5}]}
    - {start: 200.0, terms: [{kind: cos, a: 0.15, omega: 0.1}]}
  v:
    - {start: 0.0,   terms: [{kind: cos, a: 0.1,  omega: 0.1}]}
    - {start: 100.0, terms: [{kind: sin, a: 0.2,  omega: 0.3}]}
    - {start: 200.0, terms: [{kind: cos, a: 0.15, omega: 0.15}]}
  w:
    - {start: 0.0,   terms: [{kind: sin, a: 0.15, omega: 0.15}]}
    - {start: 100.0, terms: [{kind: cos, a: 0.1,  omega: 0.3}]}
    - {start: 200.0, terms: [{kind: sin, a: 0.15, omega: 0.1}]}
disturbance:             # eq 40, accelerations (m/s^2, rad/s^2)
  u:
    - {start: 0.0,   terms: [{kind: sin, a: 0.7,  omega: 0.2}]}
    - {start: 100.0, terms: [{kind: cos, a: 0.3,  omega: 0.5}]}
    - {start: 200.0, terms: [{kind: cos, a: 0.5,  omega: 0.3}]}
  q:
    - {start: 0.0,   terms: [{kind: sin, a: 0.2,  omega: 0.3}]}
    - {start: 100.0, terms: [{kind: cos, a: 0.6,  omega: 0.5}]}
    - {start: 200.0, terms: [{kind: sin, a: 0.4,  omega: 0.1}]}
  r:
    - {start: 0.0,   terms: [{kind: sin, a: 0.25, omega: 0.2}]}
    - {start: 100.0, terms: [{kind: sin, a: 0.35, omega: 0.3}]}
    - {start: 200.0, terms: [{kind: cos, a: 0.5,  omega: 0.5}]}
initial: {x: 2.0, y: 5.0, z: 0.0, theta: 0.0, psi: 0.2, u_r: 0.15, v_r: 0.0, w_r: 0.0, q: 0.0, r: 0.0}
duration: 300.0
dt: 0.01                 # divides the switch times 100 s and 200 s: no step straddles a switch
output_interval: 0.1
metrics:
  window_start: 0.0
limits:
  cross_track: 50.0
  vertical: 50.0
  pitch_deg: 85.0
