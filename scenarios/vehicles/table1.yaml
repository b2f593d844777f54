description: "The paper's AUV prototype, Table 1 (5-DOF model, roll neglected)"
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
