description: "The paper's AUV prototype, Table 1 (5-DOF model, roll neglected)"
# What the actuators of a 34 kg, 1.71 m AUV can deliver; used to penalise peaks in tuning, not to saturate
# (a method's thrust_limits do that). The paper gives none, so these are estimates, stated here once:
# - X: two small electric thrusters of the ~40 N class (e.g. a T200 at 16 V is ~50 N forward): 80 N in all;
#   the untuned study needs 20-40 N in steady following and ~60 N at start-up.
# - M, N: moments of control fins at 1.8 m/s: lift 0.5 rho V^2 S C_L = 0.5 x 1025 x 3.24 x 0.02 m^2 x 1.0 ~ 33 N
#   per fin pair, on a ~0.7 m lever: ~23 N m; 30 N m leaves some margin. Start-up yaw torques of hundreds of
#   N m (all four methods with SPEC's defaults) are far beyond this.
actuator_limits: {X: 80.0, M: 30.0, N: 30.0}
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
