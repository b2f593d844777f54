description: "Case 1 of the paper on REMUS 100 (6-DOF, its published fins and propeller, 10 Hz control, DVL-INS errors), on the S-curve scaled by 6 that REMUS can turn"
vehicle: remus100       # 6-DOF, roll left to its passive stability (the controllers ignore it)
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
  type: s-curve          # x = s, y = 300 sin(pi s / 300), z = 0.1 s  (eq 37 scaled by 6 in x and y)
  amplitude: 300.0       # REMUS turns at 18 m radius at full rudder, at any rpm (`auvbench run remus-open-loop
  half_period: 300.0     # -m remus-turn`); eq 37's tightest bend is 5.1 m, scaled by 6 it is 30.6 m, about
  slope: 0.1             # 8 deg of rudder (5 deg gives 40 m)
  s_range: [0.0, 600.0]  # one period: where c_max of eq 12 is sampled
current:                 # earth frame, m/s
  u: 0.15
  v: 0.15
  w: 0.1
disturbance:             # eq 38, accelerations (m/s^2, rad/s^2); q and r times 0.2: REMUS's published fins
  # give 3.2 N m (stern planes) and 2.3 N m (rudder) at 1.8 m/s, and eq 40's 0.6 rad/s^2 in pitch is 4.5 N m on
  # its 7.5 kg m^2: more than the fins can ever oppose. Scaled by 0.2 the moment disturbances take about the
  # share of the fins' authority that the paper's take of the Table 1 vehicle's realistic fins.
  u: [{start: 0.0, terms: [{kind: sin, a: 0.3, omega: 0.3}]}]
  q: [{start: 0.0, terms: [{kind: sin, a: 0.04, omega: 0.5}]}]
  r: [{start: 0.0, terms: [{kind: cos, a: 0.04, omega: 0.3}]}]
initial: {x: 2.0, y: 5.0, z: 0.0, theta: 0.0, psi: 0.2, u_r: 0.15, v_r: 0.0, w_r: 0.0, q: 0.0, r: 0.0}
duration: 300.0          # s (the paper gives none; its figures span 300 s)
dt: 0.01                 # s, fixed RK4 step
output_interval: 0.1     # s, stored trajectory rows (metrics use every step)
metrics:
  window_start: 0.0      # docs/model.md §8: the start-up transient is included
limits:                  # a run that passes any of these has failed (docs/model.md §8)
  cross_track: 50.0      # m
  vertical: 50.0         # m
  pitch_deg: 85.0        # deg
