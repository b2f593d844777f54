description: "Case 2 on a real vehicle: REMUS-class propeller and fins, 10 Hz sampled control, DVL-INS navigation errors"
vehicle: table1
actuators: vehicle       # the vehicle file's propeller, stern planes and rudder (allocation, servos, rpm lag)
control:
  rate_hz: 10            # guidance, observer and control at 10 Hz (exact ZOH for filters and observer)
sensors:                 # a DVL-aided INS of the REMUS class, errors at each control sample
  seed: 2026             # with the run index (0 for a single run), seeds every error below
  position:              # x, y (m): an INS output is smooth (centimetre jitter); its error is a slow drift
    sigma: 0.01
    drift: {sigma: 0.5, tau: 120.0}   # ~0.1 % of the 540 m travelled, correlated over minutes
  depth: {sigma: 0.01}   # z (m): a pressure sensor of 0.01 % of a 100 m full scale
  pitch: {sigma: 0.0005} # rad (0.03 deg): INS attitude
  yaw: {sigma: 0.0009}   # rad (0.05 deg): INS heading
  rates: {sigma: 0.0002} # q, r (rad/s, 0.01 deg/s): fibre-optic gyros
  velocity: {sigma: 0.007} # u_r, v_r, w_r (m/s): DVL water track, ~0.3 % of 1.8 m/s plus 2 mm/s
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
