description: "The paper's AUV prototype, Table 1 (5-DOF model, roll neglected)"
# What the actuators below deliver at the design speed u_d = 1.8 m/s, used to penalise peaks in tuning (not
# to saturate: a method's thrust_limits do that, and `actuators: vehicle` scenarios use the actuators
# themselves). The paper gives none; the previous estimate (80 N, 30 N m) assumed 0.02 m^2 fins with a lift
# coefficient of 1 on a 0.7 m lever and overstated the moments twice. With the actuators below
# (tests/unit/test_actuators.py recomputes these from them):
# - X: 59 N: the propeller's net thrust at 1,525 rpm and 1.8 m/s (the hull's drag there is 27 N, 1,179 rpm);
# - M, N: 15 N m: a fin pair at 15 deg and 1.8 m/s, 0.5 x 1026 x 0.0133 m^2 x 3.1/rad x 1.8^2 x 0.262 rad on
#   the 0.855 m lever (a third of that at 1 m/s, nothing at the initial 0.15 m/s). With Fossen's lift slopes
#   (0.5 rudder, 0.7 stern planes) it would be 2.5 and 3.5 N m: actuators.scale sweeps that range.
# The S-curve's tightest turn (curvature 0.197 1/m) asks for r = 0.355 rad/s at 1.8 m/s: against yaw damping
# alone (48.8 + 94 r) r = 29 N m, twice the fins' 15 N m; with the sideslip of a steady turn (the Munk
# moment helps) 14.4 N m, and 9.4 N m (8.9 deg of rudder) once the rudder's own sway force is counted
# (auvbench/feasibility.py; the report's realism section). So the bend is feasible, with little margin.
actuator_limits: {X: 59.0, M: 15.0, N: 15.0}
# The vehicle's own actuators, for scenarios with `actuators: vehicle`: REMUS 100's, whose size this hull
# shares (Fossen 2021, Sec. 8.4; the remus100 model of the Python Vehicle Simulator; Allen et al. 2000).
actuators:
  propeller:               # Wageningen B-series fit, 3 blades, BAR 0.718, thrust and torque linear in J
    diameter: 0.14         # m (5.5 in)
    kt_0: 0.4566
    kt_max: 0.1798         # at J = j_max
    kq_0: 0.0700
    kq_max: 0.0312
    j_max: 0.6632          # J at 2.5 m/s and 1,525 rpm
    wake_fraction: 0.056   # V_a = 0.944 u
    thrust_deduction: 0.1
    max_rpm: 1525.0
    time_constant: 1.0     # s
  stern_planes:            # two fins of 0.00665 m^2 at the tail
    area: 0.0133           # m^2, the pair
    lift_slope: 3.1        # 1/rad: Prestero's 2001 REMUS data (Fossen's simulator uses 0.7)
    x: -0.855              # m: the tail, L/2 behind the origin
    max_deg: 15.0
    rate_deg_s: 40.0       # an electric fin actuator of this class
    time_constant: 0.1     # s, servo
  rudder:
    area: 0.0133
    lift_slope: 3.1        # Prestero (Fossen's simulator: 0.5)
    x: -0.855
    max_deg: 15.0
    rate_deg_s: 40.0
    time_constant: 0.1
m: 33.68        # kg
L: 1.71         # m
z_g: 0.02       # m, centre of gravity below the centre of buoyancy
G: 347.9        # N, weight, balanced by buoyancy
X_u: -8.105     # kg/s
Y_v: -62.025    # kg/s
Z_w: -61.701    # kg/s
M_q: -42.637    # kg m^2/(rad s)
N_r: -48.776    # kg m^2/(rad s)
X_udot: -0.93   # kg
Y_vdot: -35.5   # kg
Z_wdot: -35.5   # kg
M_qdot: -4.88   # kg m^2/rad
N_rdot: -4.88   # kg m^2/rad
X_uu: -3.9      # kg/m
Y_vv: -131.0    # kg/m
Z_ww: -131.0    # kg/m
M_qq: -188.0    # kg m^2/rad^2
N_rr: -94.0     # kg m^2/rad^2
I_yy: 3.54      # kg m^2
I_zz: 3.54      # kg m^2
