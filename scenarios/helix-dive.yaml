description: "Helix dive (the paper's motivation: spiral descents around offshore structures), constant current, eq 38 disturbances"
vehicle: table1
path:
  type: helix              # R = 25 m about (0, 0), 1.5 m of depth per radian, s = arc length
  x0: 0.0
  y0: 0.0
  z0: 0.0
  radius: 25.0
  pitch: 1.5
  phase: -1.5707963267948966   # start at (0, -25), heading east
  s_range: [0.0, 200.0]
current: {u: 0.15, v: 0.15, w: 0.1}
disturbance:
  u: [{start: 0.0, terms: [{kind: sin, a: 0.3, omega: 0.3}]}]
  q: [{start: 0.0, terms: [{kind: sin, a: 0.2, omega: 0.5}]}]
  r: [{start: 0.0, terms: [{kind: cos, a: 0.2, omega: 0.3}]}]
initial: {x: 2.0, y: -20.0, z: 0.0, theta: 0.0, psi: 0.2, u_r: 0.15, v_r: 0.0, w_r: 0.0, q: 0.0, r: 0.0}
duration: 300.0
dt: 0.01
output_interval: 0.1
metrics: {window_start: 0.0}
limits: {cross_track: 50.0, vertical: 50.0, pitch_deg: 85.0}
