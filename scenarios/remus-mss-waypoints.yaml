description: "MSS's REMUS 100 mission (SIMremus100.m, 3-D ALOS mode): seven waypoints, a current turning and growing, realistic sensing and 10 Hz control"
# Source: Fossen's MSS toolbox, CRAFT/AUV/SIMremus100.m (ControlFlag 4): the waypoints, the 5 m switching circle,
# the 1 m/s start heading for the second waypoint, the current of 0.5 m/s towards 150 deg that turns to 160 deg
# after 500 s and grows to 0.65 m/s after 800 s, w_c = 0.1 m/s, 1,400 s. Departures: MSS turns and grows the
# current through first-order filters (time constants 10 s and 20 s) and adds white noise to its speed and
# direction; here they change in steps at 500 s and 800 s, noise-free. MSS applies w_c along the body z axis,
# here in the earth frame (pitch stays within a few degrees). MSS runs at 20 Hz with exact navigation; here the
# control is at 10 Hz through remus-case2's DVL-INS errors (the issue's "realistic sensing").
vehicle: remus100
actuators: vehicle
control:
  rate_hz: 10
sensors:                 # as remus-case2
  seed: 2026
  position:
    sigma: 0.01
    drift: {sigma: 0.5, tau: 120.0}
  depth: {sigma: 0.01}
  pitch: {sigma: 0.0005}
  yaw: {sigma: 0.0009}
  rates: {sigma: 0.0002}
  velocity: {sigma: 0.007}
path:
  type: segments         # ALOS3D's straight segments, the last one extended beyond its end
  points: [[0.0, 0.0, 0.0], [-20.0, 200.0, 10.0], [-100.0, 600.0, 100.0], [0.0, 950.0, 100.0],
           [200.0, 1300.0, 50.0], [200.0, 1800.0, 50.0], [400.0, 2200.0, 50.0]]
  switch_radius: 5.0     # R_switch of SIMremus100.m
  s_range: [0.0, 2336.4]  # the waypoints' total length (2336.399 m)
current:                 # earth frame: V_c (cos beta_c, sin beta_c) and w_c
  u:
    - {start: 0.0,   terms: [{kind: const, a: -0.4330127}]}   # 0.5 m/s towards 150 deg
    - {start: 500.0, terms: [{kind: const, a: -0.4698463}]}   # 0.5 m/s towards 160 deg
    - {start: 800.0, terms: [{kind: const, a: -0.6108002}]}   # 0.65 m/s towards 160 deg
  v:
    - {start: 0.0,   terms: [{kind: const, a: 0.25}]}
    - {start: 500.0, terms: [{kind: const, a: 0.1710101}]}
    - {start: 800.0, terms: [{kind: const, a: 0.2223131}]}
  w: 0.1
# MSS starts at rest in the water column but for a surge of 1 m/s over ground, heading atan2(200, -20):
# relative to the 150 deg current that is u_r = 1 - 0.5 cos(150 deg - psi), v_r = -0.5 sin(150 deg - psi), w_r = -w_c.
initial: {x: 0.0, y: 0.0, z: 0.0, theta: 0.0, psi: 1.6704650, u_r: 0.7082, v_r: -0.4060, w_r: -0.1, q: 0.0, r: 0.0}
duration: 1400.0
dt: 0.01
metrics:
  window_start: 0.0
limits:
  cross_track: 100.0
  vertical: 50.0
  pitch_deg: 85.0
