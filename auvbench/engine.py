"""Fixed-step classical RK4 over one augmented state: plant, virtual target, estimator and filter states.

The closed loop is one function, :func:`closed_loop`, pure in ``(t, X, problem, method)``: it writes the
state derivative and the signals (errors, desired angles, estimates, inputs) into preallocated arrays and
allocates nothing. :func:`simulate` runs the fixed-step loop; metrics accumulate at every step, and the
trajectory is stored every ``output_interval``.

Augmented state X (index | symbol | unit | meaning):

==  ==========  =======  =====================================================================
 0  x           m        earth position, north
 1  y           m        earth position, east
 2  z           m        earth position, down
 3  theta       rad      pitch
 4  psi         rad      yaw
 5  u_r         m/s      surge velocity relative to the water
 6  v_r         m/s      sway velocity relative to the water
 7  w_r         m/s      heave velocity relative to the water
 8  q           rad/s    pitch rate
 9  r           rad/s    yaw rate
10  s           -        path parameter of the virtual target, s' = u_F/|p'(s)| (SPEC §2)
11  alpha_hat   rad      ALOS angle-of-attack estimate, eq. (16)
12  beta_hat    rad      ALOS crab-angle estimate, eq. (16)
13  y_i         m        ILOS integral state, horizontal (SPEC §3)
14  z_i         m        ILOS integral state, vertical
15  xi_theta    rad      command filter of theta_d (SPEC §4)
16  xi_psi      rad      command filter of psi_d
17  xi_q        rad/s    command filter of q_d
18  xi_r        rad/s    command filter of r_d
19  z_1         m/s^2    NDO internal state, surge, eq. (22)
20  z_2         rad/s^2  NDO internal state, pitch, eq. (27)
21  z_3         rad/s^2  NDO internal state, yaw, eq. (32)
22  delta_hat_1 m/s^2    adaptive bound of the surge observation error, eq. (24)
23  delta_hat_2 rad/s^2  adaptive bound, pitch, eq. (29)
24  delta_hat_3 rad/s^2  adaptive bound, yaw, eq. (34)
25  X_act       N        input applied by a rate-limited actuator (only with thrust_rates; else unused)
26  M_act       N m      likewise, pitch moment
27  N_act       N m      likewise, yaw moment
==  ==========  =======  =====================================================================
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from auvbench import control, guidance
from auvbench import environment as env
from auvbench.angles import wrap
from auvbench.control.actuators import rate_limited_rate, saturate
from auvbench.control.dynamic import (
    adaptive_bound_rate,
    backstepping_input,
    ndo_estimate,
    ndo_rate,
    smooth_sign,
)
from auvbench.control.kinematic import filter_rate, relative_speed, virtual_rates, virtual_target_speed
from auvbench.guidance.alos import (
    alos_adaptation,
    alos_desired_angles,
    alos_error_angles,
    lookahead_distance,
    projection,
)
from auvbench.guidance.ilos import ilos_desired_angles, ilos_integral_rates
from auvbench.guidance.los import los_desired_angles, plain_error_angles
from auvbench.jit import kernel, loop_kernel
from auvbench.methods import MethodParams
from auvbench.paths import frame_angles, frame_axes, frame_rates, path_point, position_error
from auvbench.vehicle import Vehicle, current_in_body, flow_angles, kinematics, kinetics, model_terms

STATES = (
    "x", "y", "z", "theta", "psi", "u_r", "v_r", "w_r", "q", "r",
    "s", "alpha_hat", "beta_hat", "y_i", "z_i",
    "xi_theta", "xi_psi", "xi_q", "xi_r",
    "z_1", "z_2", "z_3", "delta_hat_1", "delta_hat_2", "delta_hat_3", "X_act", "M_act", "N_act",
)  # fmt: skip
N_STATES = len(STATES)
(IX, IY, IZ, ITH, IPS, IU, IV, IW, IQ, IR, IS, IAH, IBH, IYI, IZI,
 IXTH, IXPS, IXQ, IXR, IZ1, IZ2, IZ3, ID1, ID2, ID3, IXA, IMA, INA) = range(N_STATES)  # fmt: skip

#: Signals computed with every evaluation of the closed loop (columns of trajectory.csv after the states).
SIGNALS = (
    "x_e", "y_e", "z_e",  # m, path errors, eq. (8)
    "theta_f", "psi_f",  # rad, path-frame angles, eq. (5)
    "theta_d", "psi_d",  # rad, desired angles (guidance)
    "theta_e", "psi_e",  # rad, estimated error angles (SPEC §3)
    "delta_theta", "delta_psi",  # m, look-ahead distances in use
    "U_r", "u_F",  # m/s, speed through the water, virtual-target speed, eq. (15)
    "q_d", "r_d",  # rad/s, virtual rates, eq. (15)
    "theta_d_dot", "psi_d_dot", "q_d_dot", "r_d_dot",  # filtered command derivatives (SPEC §4)
    "tau_hat_u", "tau_hat_q", "tau_hat_r",  # NDO estimates, eqs (22, 27, 32)
    "tau_u", "tau_v", "tau_w", "tau_q", "tau_r",  # true disturbances (scenario)
    "X_tau", "M_tau", "N_tau",  # N, N m: inputs applied to the plant
    "current_u", "current_v", "current_w",  # m/s: earth-frame current
    "alpha", "beta",  # rad: true angle of attack and crab angle, eq. (7)
    "X_cmd", "M_cmd", "N_cmd",  # N, N m: the controller's commands after saturation, before any rate limit
)  # fmt: skip
N_SIGNALS = len(SIGNALS)
(S_XE, S_YE, S_ZE, S_THF, S_PSF, S_THD, S_PSD, S_THE, S_PSE, S_DTH, S_DPS, S_UR, S_UF, S_QD, S_RD,
 S_THDD, S_PSDD, S_QDD, S_RDD, S_THU, S_THQ, S_THR, S_TU, S_TV, S_TW, S_TQ, S_TR, S_X, S_M, S_N,
 S_CU, S_CV, S_CW, S_AL, S_BE, S_XC, S_MC, S_NC) = range(N_SIGNALS)  # fmt: skip


class Problem(NamedTuple):
    """A scenario in the engine's form: scalars only (the schedules travel separately, as arrays), so that
    passing it to the closed loop costs no reference counting."""

    plant: Vehicle  # the simulated vehicle
    model: Vehicle  # the controller's nominal model
    path_kind: int
    path_prm: tuple  # the path's parameters (paths.pack_params)
    cf_max: float
    cu_max: float
    y_max: float  # failure limits (SPEC §8)
    z_max: float
    theta_max: float


@kernel
def closed_loop(X, E, dX, sig, pr: Problem, mp: MethodParams):
    """Derivative of the augmented state, and the signals, at state X with environment values E.

    E holds every schedule channel (environment.CHANNELS) at the stage's time; the closed loop itself is
    time-invariant. The flow angles alpha, beta are output-only and left to :func:`flow_signals`.
    """
    x, y, z, th, ps = X[IX], X[IY], X[IZ], X[ITH], X[IPS]
    u, v, w, q, r = X[IU], X[IV], X[IW], X[IQ], X[IR]
    cu, cv, cw = E[env.CUR_U], E[env.CUR_V], E[env.CUR_W]
    tdu, tdv, tdw, tdq, tdr = E[env.DIST_U], E[env.DIST_V], E[env.DIST_W], E[env.DIST_Q], E[env.DIST_R]

    # Path and errors, eqs (5)-(8).
    px, py, pz, x1, y1, z1, x2, y2, z2 = path_point(pr.path_kind, pr.path_prm, X[IS])
    theta_f, psi_f = frame_angles(x1, y1, z1)
    c_f, c_u, speed = frame_rates(x1, y1, z1, x2, y2, z2)
    ct_f, st_f, cp_f, sp_f = frame_axes(x1, y1, z1)
    xe, ye, ze = position_error(mp.frame, ct_f, st_f, cp_f, sp_f, x - px, y - py, z - pz)

    # Guidance, eqs (11)-(12), (16) and SPEC §3.
    a_hat, b_hat, yi, zi = X[IAH], X[IBH], X[IYI], X[IZI]
    d_theta = d_psi = mp.delta
    a_dot = b_dot = yi_dot = zi_dot = 0.0
    if mp.guidance == guidance.ALOS:
        d_theta = lookahead_distance(mp.l, mp.k_ct, c_f, pr.cf_max)
        d_psi = lookahead_distance(mp.l, mp.k_cu, c_u, pr.cu_max)
        theta_d, psi_d = alos_desired_angles(theta_f, psi_f, ye, ze, d_theta, d_psi, a_hat, b_hat)
        theta_e, psi_e = alos_error_angles(th, ps, theta_f, psi_f, a_hat, b_hat)
        a_dot, b_dot = alos_adaptation(ye, ze, d_theta, d_psi, theta_e, mp.k_alpha, mp.k_beta)
        a_dot = projection(a_hat, a_dot, mp.alos_bound)
        b_dot = projection(b_hat, b_dot, mp.alos_bound)
    elif mp.guidance == guidance.ILOS:
        theta_d, psi_d = ilos_desired_angles(theta_f, psi_f, ye, ze, yi, zi, mp.delta, mp.sigma_y, mp.sigma_z)
        theta_e, psi_e = plain_error_angles(th, ps, theta_f, psi_f)
        yi_dot, zi_dot = ilos_integral_rates(ye, ze, yi, zi, mp.delta, mp.sigma_y, mp.sigma_z)
    elif mp.guidance == guidance.LOS:
        theta_d, psi_d = los_desired_angles(theta_f, psi_f, ye, ze, mp.delta)
        theta_e, psi_e = plain_error_angles(th, ps, theta_f, psi_f)
    else:
        theta_d, psi_d = theta_f, psi_f
        theta_e, psi_e = plain_error_angles(th, ps, theta_f, psi_f)

    # Kinematic control, eq. (15), with the command filters of SPEC §4.
    U_r = relative_speed(u, v, w)
    u_F = virtual_target_speed(mp.k_b, mp.k_1, U_r, psi_e, theta_e, xe)
    theta_d_dot = filter_rate(theta_d - X[IXTH], mp.T_f)
    psi_d_dot = filter_rate(wrap(psi_d - X[IXPS]), mp.T_f)
    q_d, r_d = virtual_rates(mp.k_theta, mp.k_psi, th, th - theta_d, wrap(ps - psi_d), theta_d_dot, psi_d_dot)
    q_d_dot = filter_rate(q_d - X[IXQ], mp.T_f)
    r_d_dot = filter_rate(r_d - X[IXR], mp.T_f)

    # Dynamic control and observer, eqs (20)-(35), on the controller's nominal model.
    md = pr.model
    f1, f2, f3 = model_terms(md, th, u, v, w, q, r)
    tau_hat_u = tau_hat_q = tau_hat_r = 0.0
    if mp.observer:
        tau_hat_u = ndo_estimate(X[IZ1], mp.h_1, u)
        tau_hat_q = ndo_estimate(X[IZ2], mp.h_2, q)
        tau_hat_r = ndo_estimate(X[IZ3], mp.h_3, r)
    u_e, q_e, r_e = u - mp.u_d, q - q_d, r - r_d
    if mp.controller == control.BACKSTEPPING:
        Xt = backstepping_input(md.m1, f1, X[ID1], smooth_sign(u_e, mp.sgn, mp.epsilon), tau_hat_u, 0.0, mp.k_u, u_e)
        Mt = backstepping_input(
            md.m4, f2, X[ID2], smooth_sign(q_e, mp.sgn, mp.epsilon), tau_hat_q, q_d_dot, mp.k_q, q_e
        )
        Nt = backstepping_input(
            md.m5, f3, X[ID3], smooth_sign(r_e, mp.sgn, mp.epsilon), tau_hat_r, r_d_dot, mp.k_r, r_e
        )
    else:
        Xt, Mt, Nt = E[env.THR_X], E[env.THR_M], E[env.THR_N]
    Xc, Mc, Nc = saturate(Xt, mp.X_max), saturate(Mt, mp.M_max), saturate(Nt, mp.N_max)
    if mp.rate_limited:  # the plant gets the actuator states, which chase the commands at bounded rates
        Xt, Mt, Nt = X[IXA], X[IMA], X[INA]
        dX[IXA] = rate_limited_rate(Xc, Xt, mp.act_T, mp.X_rate)
        dX[IMA] = rate_limited_rate(Mc, Mt, mp.act_T, mp.M_rate)
        dX[INA] = rate_limited_rate(Nc, Nt, mp.act_T, mp.N_rate)
    else:
        Xt, Mt, Nt = Xc, Mc, Nc
        dX[IXA] = dX[IMA] = dX[INA] = 0.0

    # Plant, eqs (3)-(4).
    xd, yd, zd, thd, psd = kinematics(th, ps, u, v, w, q, r, cu, cv, cw)
    ud, vd, wd, qd, rd = kinetics(pr.plant, th, u, v, w, q, r, Xt, Mt, Nt, tdu, tdv, tdw, tdq, tdr)

    dX[IX], dX[IY], dX[IZ], dX[ITH], dX[IPS] = xd, yd, zd, thd, psd
    dX[IU], dX[IV], dX[IW], dX[IQ], dX[IR] = ud, vd, wd, qd, rd
    dX[IS] = u_F / speed
    dX[IAH], dX[IBH], dX[IYI], dX[IZI] = a_dot, b_dot, yi_dot, zi_dot
    dX[IXTH], dX[IXPS], dX[IXQ], dX[IXR] = theta_d_dot, psi_d_dot, q_d_dot, r_d_dot
    if mp.observer:
        dX[IZ1] = ndo_rate(X[IZ1], mp.h_1, u, f1, Xt, md.m1)
        dX[IZ2] = ndo_rate(X[IZ2], mp.h_2, q, f2, Mt, md.m4)
        dX[IZ3] = ndo_rate(X[IZ3], mp.h_3, r, f3, Nt, md.m5)
    else:
        dX[IZ1] = dX[IZ2] = dX[IZ3] = 0.0
    if mp.controller == control.BACKSTEPPING:
        dX[ID1] = adaptive_bound_rate(mp.k_delta_1, u_e)
        dX[ID2] = adaptive_bound_rate(mp.k_delta_2, q_e)
        dX[ID3] = adaptive_bound_rate(mp.k_delta_3, r_e)
    else:
        dX[ID1] = dX[ID2] = dX[ID3] = 0.0

    sig[S_XE], sig[S_YE], sig[S_ZE] = xe, ye, ze
    sig[S_THF], sig[S_PSF], sig[S_THD], sig[S_PSD] = theta_f, psi_f, theta_d, psi_d
    sig[S_THE], sig[S_PSE], sig[S_DTH], sig[S_DPS] = theta_e, psi_e, d_theta, d_psi
    sig[S_UR], sig[S_UF], sig[S_QD], sig[S_RD] = U_r, u_F, q_d, r_d
    sig[S_THDD], sig[S_PSDD], sig[S_QDD], sig[S_RDD] = theta_d_dot, psi_d_dot, q_d_dot, r_d_dot
    sig[S_THU], sig[S_THQ], sig[S_THR] = tau_hat_u, tau_hat_q, tau_hat_r
    sig[S_TU], sig[S_TV], sig[S_TW], sig[S_TQ], sig[S_TR] = tdu, tdv, tdw, tdq, tdr
    sig[S_X], sig[S_M], sig[S_N] = Xt, Mt, Nt
    sig[S_CU], sig[S_CV], sig[S_CW] = cu, cv, cw
    sig[S_XC], sig[S_MC], sig[S_NC] = Xc, Mc, Nc


@kernel
def flow_signals(X, E, sig):
    """The true angle of attack and crab angle of eq. (7) into sig (for stored rows only)."""
    uc, vc, wc = current_in_body(X[ITH], X[IPS], E[env.CUR_U], E[env.CUR_V], E[env.CUR_W])
    sig[S_AL], sig[S_BE] = flow_angles(X[IU] + uc, X[IV] + vc, X[IW] + wc)


# --------------------------------------------------------------------------------------------- RK4

#: Butcher tableau of the classical RK4 method (data, tested for its invariants).
RK4_A = np.array([[0.0, 0.0, 0.0, 0.0], [0.5, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]])
RK4_B = np.array([1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0])
RK4_C = np.array([0.0, 0.5, 0.5, 1.0])


@kernel
def rk_stage_state(X, K, i, h, Xs):
    """Xs = X + h sum_k A[i, k] K[k]: the state at which stage i of the tableau is evaluated."""
    for j in range(X.shape[0]):
        acc = X[j]
        for k in range(i):
            acc += h * RK4_A[i, k] * K[k, j]
        Xs[j] = acc


@kernel
def rk_final_state(X, K, h, out):
    """out = X + h sum_k B[k] K[k]: the state after a step, from its stage derivatives."""
    for j in range(X.shape[0]):
        acc = X[j]
        for k in range(K.shape[0]):
            acc += h * RK4_B[k] * K[k, j]
        out[j] = acc


@kernel
def rk_step(t, h, X, K, Xs, E, sig0, sig, pr, tab, piece, mp, out, n_stages):
    """The first n_stages stages of an explicit Runge-Kutta step of the closed loop, tableau (RK4_A, B, C).

    ``piece`` holds the schedule pieces of this step (those in force at its midpoint, so no step straddles
    a switch); ``E`` must hold the environment at t on entry, and holds that of the last stage on return.
    Stage 0's signals (those at (t, X)) go to ``sig0``, the others' to the scratch ``sig``. With every
    stage evaluated, ``out`` receives X(t + h). The environment is evaluated once per distinct stage time.
    """
    for i in range(n_stages):
        if i > 0 and RK4_C[i] != RK4_C[i - 1]:
            env.evaluate_pieces(tab, piece, t + RK4_C[i] * h, E)
        rk_stage_state(X, K, i, h, Xs)
        closed_loop(Xs, E, K[i], sig0 if i == 0 else sig, pr, mp)
    if n_stages == K.shape[0]:
        rk_final_state(X, K, h, out)


def initialise(X0, pr: Problem, tab: env.ScheduleTable, mp: MethodParams):
    """Complete an initial state: filters start at the t = 0 commands, NDO states at -p(x(0)) (SPEC §4-5).

    ``X0`` holds the plant state and zeros; the filter and observer entries are filled in place. The signals
    at t = 0 come from a zero-step :func:`simulate`, so no second compiled entry point is needed.
    """

    unlimited = pr._replace(y_max=math.inf, z_max=math.inf, theta_max=math.inf)
    sig = simulate(X0, 1.0, 0, 1, 0, unlimited, tab, mp)[2][0]
    X0[IXTH], X0[IXPS] = sig[S_THD], sig[S_PSD]
    sig = simulate(X0, 1.0, 0, 1, 0, unlimited, tab, mp)[2][
        0
    ]  # now theta_d' = psi_d' = 0, so q_d, r_d are the t = 0 ones
    X0[IXQ], X0[IXR] = sig[S_QD], sig[S_RD]
    X0[IZ1], X0[IZ2], X0[IZ3] = -mp.h_1 * X0[IU], -mp.h_2 * X0[IQ], -mp.h_3 * X0[IR]
    sig = simulate(X0, 1.0, 0, 1, 0, unlimited, tab, mp)[2][0]  # every filter at rest: the t = 0 commands
    X0[IXA], X0[IMA], X0[INA] = sig[S_XC], sig[S_MC], sig[S_NC]  # rate-limited actuators start there


# ------------------------------------------------------------------------------------ the main loop

FAIL_NONE = 0
FAIL_NONFINITE = 1
FAIL_PITCH = 2
FAIL_CROSS_TRACK = 3
FAIL_VERTICAL = 4
FAIL_REASONS = {
    FAIL_NONE: "",
    FAIL_NONFINITE: "a state or signal is not finite",
    FAIL_PITCH: "|theta| reached the pitch limit",
    FAIL_CROSS_TRACK: "|y_e| exceeded the cross-track limit",
    FAIL_VERTICAL: "|z_e| exceeded the vertical limit",
}

#: Accumulators of the metrics (SPEC §8), filled at every step inside the window.
ACC = ("n", "x_e_abs", "x_e_sq", "y_e_abs", "y_e_sq", "z_e_abs", "z_e_sq", "peak_X", "peak_M", "peak_N")
N_ACC = len(ACC)


@kernel
def accumulate(acc, sig) -> None:
    """Add one step's signals to the metric accumulators (order of ACC; SPEC §8): sample count, sums of |e|
    and e^2 of x_e, y_e, z_e, and running peaks of |X_tau|, |M_tau|, |N_tau|."""
    acc[0] += 1.0
    for a, s in ((1, S_XE), (3, S_YE), (5, S_ZE)):
        acc[a] += abs(sig[s])
        acc[a + 1] += sig[s] * sig[s]
    for a, s in ((7, S_X), (8, S_M), (9, S_N)):
        acc[a] = max(acc[a], abs(sig[s]))


@kernel
def record_step(n, t, X, sig0, E0, status, every, n_steps, n_window, T, XS, SIG, acc, stored) -> int:
    """Book-keeping of step n at (t, X): store the row when due (every `every` steps, the last one, or a
    failure), and add its signals to the metrics when inside the window and not failed. Returns the new
    number of stored rows. Shared by :func:`simulate` and the loops of auvbench.external."""
    if n % every == 0 or n == n_steps or status != FAIL_NONE:
        flow_signals(X, E0, sig0)
        T[stored] = t
        XS[stored, :] = X
        SIG[stored, :] = sig0
        stored += 1
    if status == FAIL_NONE and n >= n_window:
        accumulate(acc, sig0)
    return stored


@kernel
def _failure(X, sig, pr: Problem) -> int:
    # x * 0 is 0 for a finite x and NaN for an infinite or NaN one: one test for all the values
    probe = 0.0
    for j in range(X.shape[0]):
        probe += X[j] * 0.0
    for j in range(sig.shape[0]):
        probe += sig[j] * 0.0
    if probe != 0.0:
        return FAIL_NONFINITE
    if abs(X[ITH]) >= pr.theta_max:
        return FAIL_PITCH
    if abs(sig[S_YE]) > pr.y_max:
        return FAIL_CROSS_TRACK
    if abs(sig[S_ZE]) > pr.z_max:
        return FAIL_VERTICAL
    return FAIL_NONE


@loop_kernel
def simulate(X0, dt, n_steps, every, n_window, pr: Problem, tab: env.ScheduleTable, mp: MethodParams):
    """Integrate from t = 0 over n_steps of dt; store every ``every`` steps (and the last); accumulate metrics.

    Metrics are accumulated at every step n >= n_window, both ends included, from the signals of the
    first RK4 stage (which is f at the step's own point). A step whose state or signals fail the checks
    of SPEC §8 ends the run.

    Returns (T, XS, SIG, acc, n_stored, status, t_fail): the stored times, states and signals (only the
    first n_stored rows are valid), the accumulators named by ACC, the failure code and its time.
    """
    n_out = n_steps // every + 2
    T = np.zeros(n_out)
    XS = np.zeros((n_out, N_STATES))
    SIG = np.zeros((n_out, N_SIGNALS))
    acc = np.zeros(N_ACC)
    n_stages = RK4_B.shape[0]
    K = np.zeros((n_stages, N_STATES))
    Xs = np.zeros(N_STATES)
    sig0 = np.zeros(N_SIGNALS)
    sig = np.zeros(N_SIGNALS)
    E = np.zeros(env.N_CHANNELS)
    E0 = np.zeros(env.N_CHANNELS)
    piece = np.zeros(env.N_CHANNELS, dtype=np.int64)
    X = X0.copy()
    Xn = np.zeros(N_STATES)
    stored = 0
    status = FAIL_NONE
    t_fail = math.nan
    for n in range(n_steps + 1):
        t = n * dt
        # E still holds the environment at the end of the previous step; it is the same at t unless a piece
        # switches here (the previous step used the pieces at t - dt/2).
        if n == 0 or env.switch_between(tab, t - 0.5 * dt, t + 0.5 * dt):
            env.select_pieces(tab, t + 0.5 * dt, piece)
            env.evaluate_pieces(tab, piece, t, E)
        E0[:] = E
        rk_step(t, dt, X, K, Xs, E, sig0, sig, pr, tab, piece, mp, Xn, 1 if n == n_steps else n_stages)
        status = _failure(X, sig0, pr)
        stored = record_step(n, t, X, sig0, E0, status, every, n_steps, n_window, T, XS, SIG, acc, stored)
        if status != FAIL_NONE:
            t_fail = t
            break
        if n == n_steps:
            break
        X[:] = Xn
    return T, XS, SIG, acc, stored, status, t_fail
