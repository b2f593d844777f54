description: "REMUS 100 in open loop, no current: the plant on its own (the errors are to a straight line ahead)"
vehicle: remus100
actuators: vehicle       # REMUS has only its propeller and fins
path:
  type: line             # the errors are reported to the x axis; no guidance acts
  heading: 0.0
  s_range: [0.0, 100.0]
initial: {x: 0.0, y: 0.0, z: 0.0, theta: 0.0, psi: 0.0, u_r: 0.0, v_r: 0.0, w_r: 0.0, q: 0.0, r: 0.0}
duration: 150.0
dt: 0.01
output_interval: 0.1
limits:
  cross_track: 1000.0    # an open-loop turn leaves any line: only a non-finite state or the pitch limit fail
  vertical: 1000.0
  pitch_deg: 85.0
