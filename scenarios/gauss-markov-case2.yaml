description: "The S-curve under a random current: mean + first-order Gauss-Markov per axis (seeded, bounded), eq 40 disturbances"
vehicle: table1
path: {type: s-curve, amplitude: 50.0, half_period: 50.0, slope: 0.1, s_range: [0.0, 100.0]}
current:                   # earth frame; each axis: mean + Gauss-Markov (std a, correlation time tau, |.| <= bound)
  u: [{start: 0.0, terms: [{kind: const, a: 0.1}, {kind: gauss-markov, a: 0.1, tau: 30.0, bound: 0.25, seed: 1}]}]
  v: [{start: 0.0, terms: [{kind: const, a: 0.1}, {kind: gauss-markov, a: 0.1, tau: 30.0, bound: 0.25, seed: 2}]}]
  w: [{start: 0.0, terms: [{kind: gauss-markov, a: 0.05, tau: 20.0, bound: 0.15, seed: 3}]}]
disturbance:               # eq 40, as case 2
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
dt: 0.01
output_interval: 0.1
metrics: {window_start: 0.0}
limits: {cross_track: 50.0, vertical: 50.0, pitch_deg: 85.0}
