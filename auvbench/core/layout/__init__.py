"""Where every value of the engine lives: the augmented state and the signal vector, as documented tables.

The engine integrates one flat float64 vector X (:data:`STATE_TABLE`: name, unit, meaning; the index is the
position) and, with every evaluation of the closed loop, writes the signals (:data:`SIGNAL_TABLE`) into a
second vector. The indices are named by the tables' names in two namespaces, :mod:`auvbench.core.layout.ix`
(``X[ix.theta]``) and :mod:`auvbench.core.layout.sx` (``sig[sx.y_e]``), derived from the names (so they check
themselves) and free to the compiled code. trajectory.csv stores the time, then the states, then the
signals, with these names.
"""

from __future__ import annotations

STATE_TABLE = (
    ("x", "m", "earth position, north"),
    ("y", "m", "earth position, east"),
    ("z", "m", "earth position, down"),
    ("theta", "rad", "pitch"),
    ("psi", "rad", "yaw"),
    ("u_r", "m/s", "surge velocity relative to the water"),
    ("v_r", "m/s", "sway velocity relative to the water"),
    ("w_r", "m/s", "heave velocity relative to the water"),
    ("q", "rad/s", "pitch rate"),
    ("r", "rad/s", "yaw rate"),
    ("s", "-", "path parameter of the virtual target, s' = u_F/|p'(s)| (docs/model.md §2)"),
    ("alpha_hat", "rad", "ALOS angle-of-attack estimate, eq. (16)"),
    ("beta_hat", "rad", "ALOS crab-angle estimate, eq. (16)"),
    ("y_i", "m", "ILOS integral state, horizontal (docs/model.md §3)"),
    ("z_i", "m", "ILOS integral state, vertical"),
    ("xi_theta", "rad", "command filter of theta_d (docs/model.md §4)"),
    ("xi_psi", "rad", "command filter of psi_d"),
    ("xi_q", "rad/s", "command filter of q_d"),
    ("xi_r", "rad/s", "command filter of r_d"),
    ("z_1", "m/s^2", "NDO internal state, surge, eq. (22)"),
    ("z_2", "rad/s^2", "NDO internal state, pitch, eq. (27)"),
    ("z_3", "rad/s^2", "NDO internal state, yaw, eq. (32)"),
    ("delta_hat_1", "m/s^2", "adaptive bound of the surge observation error, eq. (24)"),
    ("delta_hat_2", "rad/s^2", "adaptive bound, pitch, eq. (29)"),
    ("delta_hat_3", "rad/s^2", "adaptive bound, yaw, eq. (34)"),
    ("X_act", "N", "input applied by a rate-limited actuator (only with thrust_rates; else unused)"),
    ("M_act", "N m", "likewise, pitch moment"),
    ("N_act", "N m", "likewise, yaw moment"),
    # the vehicle's own actuators (scenario `actuators: vehicle`; only those runs carry these states)
    ("n_prop", "rpm", "propeller revolutions"),
    ("delta_s", "rad", "stern-plane deflection"),
    ("delta_r", "rad", "rudder deflection"),
    # 6-DOF plants (REMUS 100) also roll
    ("phi", "rad", "roll"),
    ("p", "rad/s", "roll rate"),
    # the LOS observer (MSS LOSobserver.m) and the fin autopilots (issue 28; only the runs that use them)
    ("los_theta", "rad", "LOS observer: pitch reference theta_d"),
    ("los_q", "rad/s", "LOS observer: its rate state of the pitch reference (MSS's LOSrate)"),
    ("los_psi", "rad", "LOS observer: yaw reference psi_d"),
    ("los_r", "rad/s", "LOS observer: its rate state of the yaw reference"),
    ("int_theta", "rad s", "pitch autopilot: integral of ssa(theta - theta_d)"),
    ("int_psi", "rad s", "heading autopilot (integral SMC): integral of ssa(psi - psi_d)"),
)
STATES = tuple(name for name, _, _ in STATE_TABLE)
#: The states of a run with ideal actuators (the rest are stored only by the runs that use them).
N_STATES = STATES.index("N_act") + 1
#: ... with the vehicle's actuators; and a 6-DOF plant's, with roll.
N_FIN_STATES = STATES.index("delta_r") + 1
N_ALL_STATES = STATES.index("p") + 1
#: ... and with the LOS observer's and the autopilots' states (a method that uses them).
N_CONTENDER_STATES = len(STATES)
#: The plant's own states (the rest belong to guidance, filters, observer and actuators).
PLANT_STATES = STATES[: STATES.index("r") + 1]

# The flat names of earlier versions (IX, ..., S_YE, ...), kept for the user laws written against them
# (docs/tutorial.md, "Compare your own law"); auvbench itself reads ix and sx.
IX = STATES.index("x")
IY = STATES.index("y")
IZ = STATES.index("z")
ITH = STATES.index("theta")
IPS = STATES.index("psi")
IU = STATES.index("u_r")
IV = STATES.index("v_r")
IW = STATES.index("w_r")
IQ = STATES.index("q")
IR = STATES.index("r")
IS = STATES.index("s")
IAH = STATES.index("alpha_hat")
IBH = STATES.index("beta_hat")
IYI = STATES.index("y_i")
IZI = STATES.index("z_i")
IXTH = STATES.index("xi_theta")
IXPS = STATES.index("xi_psi")
IXQ = STATES.index("xi_q")
IXR = STATES.index("xi_r")
IZ1 = STATES.index("z_1")
IZ2 = STATES.index("z_2")
IZ3 = STATES.index("z_3")
ID1 = STATES.index("delta_hat_1")
ID2 = STATES.index("delta_hat_2")
ID3 = STATES.index("delta_hat_3")
IXA = STATES.index("X_act")
IMA = STATES.index("M_act")
INA = STATES.index("N_act")
IN_PROP = STATES.index("n_prop")
IDS = STATES.index("delta_s")
IDR = STATES.index("delta_r")
IPHI = STATES.index("phi")
IP = STATES.index("p")

SIGNAL_TABLE = (
    ("x_e", "m", "along-track error, eq. (8)"),
    ("y_e", "m", "cross-track error, eq. (8)"),
    ("z_e", "m", "vertical error, eq. (8)"),
    ("theta_f", "rad", "path-frame pitch, eq. (5)"),
    ("psi_f", "rad", "path-frame yaw, eq. (5)"),
    ("theta_d", "rad", "desired pitch (guidance)"),
    ("psi_d", "rad", "desired yaw (guidance)"),
    ("theta_e", "rad", "estimated pitch error angle (docs/model.md §3)"),
    ("psi_e", "rad", "estimated yaw error angle (docs/model.md §3)"),
    ("delta_theta", "m", "look-ahead distance in use, pitch"),
    ("delta_psi", "m", "look-ahead distance in use, yaw"),
    ("U_r", "m/s", "speed through the water"),
    ("u_F", "m/s", "virtual-target speed, eq. (15)"),
    ("q_d", "rad/s", "virtual pitch rate, eq. (15)"),
    ("r_d", "rad/s", "virtual yaw rate, eq. (15)"),
    ("theta_d_dot", "rad/s", "filtered derivative of theta_d (docs/model.md §4)"),
    ("psi_d_dot", "rad/s", "filtered derivative of psi_d"),
    ("q_d_dot", "rad/s^2", "filtered derivative of q_d"),
    ("r_d_dot", "rad/s^2", "filtered derivative of r_d"),
    ("tau_hat_u", "m/s^2", "NDO estimate, surge, eq. (22)"),
    ("tau_hat_q", "rad/s^2", "NDO estimate, pitch, eq. (27)"),
    ("tau_hat_r", "rad/s^2", "NDO estimate, yaw, eq. (32)"),
    ("tau_u", "m/s^2", "true disturbance, surge (scenario)"),
    ("tau_v", "m/s^2", "true disturbance, sway"),
    ("tau_w", "m/s^2", "true disturbance, heave"),
    ("tau_q", "rad/s^2", "true disturbance, pitch"),
    ("tau_r", "rad/s^2", "true disturbance, yaw"),
    ("X_tau", "N", "surge force applied to the plant"),
    ("M_tau", "N m", "pitch moment applied to the plant"),
    ("N_tau", "N m", "yaw moment applied to the plant"),
    ("current_u", "m/s", "earth-frame current, north"),
    ("current_v", "m/s", "earth-frame current, east"),
    ("current_w", "m/s", "earth-frame current, down"),
    ("alpha", "rad", "true angle of attack, eq. (7)"),
    ("beta", "rad", "true crab angle, eq. (7)"),
    ("X_cmd", "N", "the controller's surge command after saturation, before any rate limit"),
    ("M_cmd", "N m", "likewise, pitch moment"),
    ("N_cmd", "N m", "likewise, yaw moment"),
    # runs with the vehicle's actuators, sampled control or sensors also store these
    ("Y_tau", "N", "sway force applied to the plant (the rudder's side force)"),
    ("Z_tau", "N", "heave force applied to the plant (the stern planes' side force)"),
    ("n_cmd", "rpm", "propeller command of the allocation"),
    ("delta_s_cmd", "rad", "stern-plane command of the allocation"),
    ("delta_r_cmd", "rad", "rudder command of the allocation"),
    ("delta_s_dot", "rad/s", "stern-plane rate"),
    ("delta_r_dot", "rad/s", "rudder rate"),
    ("sat_prop", "-", "1 where the allocation's rpm hit its limit"),
    ("sat_stern", "-", "1 where the stern-plane command hit its limit"),
    ("sat_rudder", "-", "1 where the rudder command hit its limit"),
    ("meas_x", "m", "measured x (navigation solution)"),
    ("meas_y", "m", "measured y"),
    ("meas_z", "m", "measured z"),
    ("meas_theta", "rad", "measured pitch"),
    ("meas_psi", "rad", "measured yaw"),
    ("meas_u_r", "m/s", "measured surge velocity relative to the water"),
    ("meas_v_r", "m/s", "measured sway velocity"),
    ("meas_w_r", "m/s", "measured heave velocity"),
    ("meas_q", "rad/s", "measured pitch rate"),
    ("meas_r", "rad/s", "measured yaw rate"),
    # 6-DOF plants (REMUS 100) also store these
    ("u", "m/s", "surge velocity over ground (body frame)"),
    ("v", "m/s", "sway velocity over ground"),
    ("w", "m/s", "heave velocity over ground"),
    ("K_tau", "N m", "roll moment of the propeller torque"),
)
SIGNALS = tuple(name for name, _, _ in SIGNAL_TABLE)
#: The signals every run stores (the rest only where actuators, sampling or sensors make them mean something).
N_BASE_SIGNALS = SIGNALS.index("N_cmd") + 1
N_SIGNALS = len(SIGNALS)

S_XE = SIGNALS.index("x_e")
S_YE = SIGNALS.index("y_e")
S_ZE = SIGNALS.index("z_e")
S_THF = SIGNALS.index("theta_f")
S_PSF = SIGNALS.index("psi_f")
S_THD = SIGNALS.index("theta_d")
S_PSD = SIGNALS.index("psi_d")
S_THE = SIGNALS.index("theta_e")
S_PSE = SIGNALS.index("psi_e")
S_DTH = SIGNALS.index("delta_theta")
S_DPS = SIGNALS.index("delta_psi")
S_UR = SIGNALS.index("U_r")
S_UF = SIGNALS.index("u_F")
S_QD = SIGNALS.index("q_d")
S_RD = SIGNALS.index("r_d")
S_THDD = SIGNALS.index("theta_d_dot")
S_PSDD = SIGNALS.index("psi_d_dot")
S_QDD = SIGNALS.index("q_d_dot")
S_RDD = SIGNALS.index("r_d_dot")
S_THU = SIGNALS.index("tau_hat_u")
S_THQ = SIGNALS.index("tau_hat_q")
S_THR = SIGNALS.index("tau_hat_r")
S_TU = SIGNALS.index("tau_u")
S_TV = SIGNALS.index("tau_v")
S_TW = SIGNALS.index("tau_w")
S_TQ = SIGNALS.index("tau_q")
S_TR = SIGNALS.index("tau_r")
S_X = SIGNALS.index("X_tau")
S_M = SIGNALS.index("M_tau")
S_N = SIGNALS.index("N_tau")
S_CU = SIGNALS.index("current_u")
S_CV = SIGNALS.index("current_v")
S_CW = SIGNALS.index("current_w")
S_AL = SIGNALS.index("alpha")
S_BE = SIGNALS.index("beta")
S_XC = SIGNALS.index("X_cmd")
S_MC = SIGNALS.index("M_cmd")
S_NC = SIGNALS.index("N_cmd")
S_Y = SIGNALS.index("Y_tau")
S_Z = SIGNALS.index("Z_tau")
S_NCMD = SIGNALS.index("n_cmd")
S_DSC = SIGNALS.index("delta_s_cmd")
S_DRC = SIGNALS.index("delta_r_cmd")
S_DSD = SIGNALS.index("delta_s_dot")
S_DRD = SIGNALS.index("delta_r_dot")
S_SATN = SIGNALS.index("sat_prop")
S_SATS = SIGNALS.index("sat_stern")
S_SATR = SIGNALS.index("sat_rudder")
S_UG = SIGNALS.index("u")
S_VG = SIGNALS.index("v")
S_WG = SIGNALS.index("w")
S_K = SIGNALS.index("K_tau")
S_MEAS = SIGNALS.index("meas_x")  # meas_x ... meas_r: the 10 measured plant states, in PLANT_STATES order
