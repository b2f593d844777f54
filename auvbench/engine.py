"""Fixed-step classical RK4 over one augmented state: plant, virtual target, estimator and filter states.

The closed loop, :func:`closed_loop`, is pure in ``(X, E, problem, method)``: it writes the state derivative
and the signals (errors, desired angles, estimates, inputs) into preallocated arrays and allocates nothing.
Where each value lives is documented in :mod:`auvbench.layout`.

The fixed-step loop is written once, :func:`fixed_step_loop`: metrics accumulate at every step, the
trajectory is stored every ``every`` steps, and a step that fails the checks of SPEC §8 ends the run. It
integrates whatever its ``STAGE`` evaluates; :func:`specialise` makes a copy of it around another stage
(the user-law loops of :mod:`auvbench.external`), and :func:`simulate` is the copy around the closed loop.
"""

from __future__ import annotations

import math
import types
from typing import NamedTuple

import numpy as np

from auvbench import environment as env
from auvbench import jit
from auvbench.angles import wrap
from auvbench.control import BACKSTEPPING, ControlParams, dynamic_inputs
from auvbench.control.actuators import ActuatorParams, rate_limited_rate, saturate
from auvbench.control.dynamic import adaptive_bound_rate, ndo_estimate, ndo_rate
from auvbench.control.kinematic import filter_rate, relative_speed, virtual_rates, virtual_target_speed
from auvbench.guidance import GuidanceParams, guide
from auvbench.jit import kernel
from auvbench.layout import (
    IAH,
    IBH,
    ID1,
    ID2,
    ID3,
    IMA,
    INA,
    IPS,
    IQ,
    IR,
    IS,
    ITH,
    IU,
    IV,
    IW,
    IX,
    IXA,
    IXPS,
    IXQ,
    IXR,
    IXTH,
    IY,
    IYI,
    IZ,
    IZ1,
    IZ2,
    IZ3,
    IZI,
    N_SIGNALS,
    S_AL,
    S_BE,
    S_CU,
    S_CV,
    S_CW,
    S_DPS,
    S_DTH,
    S_M,
    S_MC,
    S_N,
    S_NC,
    S_PSD,
    S_PSDD,
    S_PSE,
    S_PSF,
    S_QD,
    S_QDD,
    S_RD,
    S_RDD,
    S_THD,
    S_THDD,
    S_THE,
    S_THF,
    S_THQ,
    S_THR,
    S_THU,
    S_TQ,
    S_TR,
    S_TU,
    S_TV,
    S_TW,
    S_UF,
    S_UR,
    S_X,
    S_XC,
    S_XE,
    S_YE,
    S_ZE,
)
from auvbench.metrics import (
    A_N,
    A_PEAK_M,
    A_PEAK_N,
    A_PEAK_X,
    A_XE_ABS,
    A_XE_SQ,
    A_YE_ABS,
    A_YE_SQ,
    A_ZE_ABS,
    A_ZE_SQ,
    N_ACC,
)
from auvbench.paths import frame_angles, frame_axes, frame_rates, path_point, position_error
from auvbench.vehicle import Vehicle, current_in_body, flow_angles, kinematics, kinetics, model_terms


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


class MethodParams(NamedTuple):
    """Everything the engine needs of a method: its guidance, controller and actuator records, and R1's frame."""

    guidance: GuidanceParams
    control: ControlParams
    actuators: ActuatorParams
    frame: int


class EngineInputs(NamedTuple):
    """One run, ready for :func:`simulate`: initial state, step and counts, problem, schedules and method."""

    X0: np.ndarray  # the augmented initial state (layout.STATES, then a user law's states)
    dt: float  # s
    n_steps: int
    every: int  # store every `every` steps (and the last)
    n_window: int  # metrics from step n_window on
    problem: Problem
    schedules: env.ScheduleTable
    method: MethodParams


class EngineOutput(NamedTuple):
    """What a run leaves: the stored rows (only the first ``n_stored`` are valid), the metric accumulators
    (metrics.ACC), and the failure code (FAIL_*) with its time (NaN if none)."""

    t: np.ndarray
    states: np.ndarray
    signals: np.ndarray
    acc: np.ndarray
    n_stored: int
    status: int
    t_fail: float


# ------------------------------------------------------------------------------------ the closed loop


@kernel
def path_frame(pr: Problem, frame: int, x: float, y: float, z: float, s: float):
    """The virtual target's frame and the errors to it, eqs (5)-(8): (x_e, y_e, z_e, theta_f, psi_f, c_f, c_u,
    |p'(s)|)."""
    px, py, pz, x1, y1, z1, x2, y2, z2 = path_point(pr.path_kind, pr.path_prm, s)
    theta_f, psi_f = frame_angles(x1, y1, z1)
    c_f, c_u, speed = frame_rates(x1, y1, z1, x2, y2, z2)
    ct_f, st_f, cp_f, sp_f = frame_axes(x1, y1, z1)
    xe, ye, ze = position_error(frame, ct_f, st_f, cp_f, sp_f, x - px, y - py, z - pz)
    return xe, ye, ze, theta_f, psi_f, c_f, c_u, speed


@kernel
def apply_actuators(X, dX, Xc: float, Mc: float, Nc: float, ap: ActuatorParams):
    """The inputs the plant receives: the commands, or with thrust_rates the rate-limited actuator states
    (whose rates are written to dX)."""
    if ap.rate_limited:
        dX[IXA] = rate_limited_rate(Xc, X[IXA], ap.act_T, ap.X_rate)
        dX[IMA] = rate_limited_rate(Mc, X[IMA], ap.act_T, ap.M_rate)
        dX[INA] = rate_limited_rate(Nc, X[INA], ap.act_T, ap.N_rate)
        return X[IXA], X[IMA], X[INA]
    dX[IXA] = dX[IMA] = dX[INA] = 0.0
    return Xc, Mc, Nc


@kernel
def closed_loop(X, E, dX, sig, pr: Problem, mp: MethodParams):
    """Derivative of the augmented state, and the signals, at state X with environment values E.

    E holds every schedule channel (environment.CHANNELS) at the stage's time; the closed loop itself is
    time-invariant. The flow angles alpha, beta are output-only and left to :func:`flow_signals`.
    """
    th, ps = X[ITH], X[IPS]
    u, v, w, q, r = X[IU], X[IV], X[IW], X[IQ], X[IR]
    gp, cp, md = mp.guidance, mp.control, pr.model

    xe, ye, ze, theta_f, psi_f, c_f, c_u, speed = path_frame(pr, mp.frame, X[IX], X[IY], X[IZ], X[IS])
    theta_d, psi_d, theta_e, psi_e, d_theta, d_psi, a_dot, b_dot, yi_dot, zi_dot = guide(
        gp, th, ps, theta_f, psi_f, c_f, c_u, pr.cf_max, pr.cu_max, ye, ze, X[IAH], X[IBH], X[IYI], X[IZI]
    )

    # Kinematic control, eq. (15), with the command filters of SPEC §4.
    U_r = relative_speed(u, v, w)
    u_F = virtual_target_speed(cp.k_b, cp.k_1, U_r, psi_e, theta_e, xe)
    theta_d_dot = filter_rate(theta_d - X[IXTH], cp.T_f)
    psi_d_dot = filter_rate(wrap(psi_d - X[IXPS]), cp.T_f)
    q_d, r_d = virtual_rates(cp.k_theta, cp.k_psi, th, th - theta_d, wrap(ps - psi_d), theta_d_dot, psi_d_dot)
    q_d_dot = filter_rate(q_d - X[IXQ], cp.T_f)
    r_d_dot = filter_rate(r_d - X[IXR], cp.T_f)

    # Dynamic control and observer, eqs (20)-(35), on the controller's nominal model.
    f1, f2, f3 = model_terms(md, th, u, v, w, q, r)
    tau_hat_u = tau_hat_q = tau_hat_r = 0.0
    if cp.observer:
        tau_hat_u = ndo_estimate(X[IZ1], cp.h_1, u)
        tau_hat_q = ndo_estimate(X[IZ2], cp.h_2, q)
        tau_hat_r = ndo_estimate(X[IZ3], cp.h_3, r)
    u_e, q_e, r_e = u - cp.u_d, q - q_d, r - r_d
    Xt, Mt, Nt = dynamic_inputs(
        cp,
        md,
        f1,
        f2,
        f3,
        X[ID1],
        X[ID2],
        X[ID3],
        u_e,
        q_e,
        r_e,
        tau_hat_u,
        tau_hat_q,
        tau_hat_r,
        q_d_dot,
        r_d_dot,
        E[env.THR_X],
        E[env.THR_M],
        E[env.THR_N],
    )
    ap = mp.actuators
    Xc, Mc, Nc = saturate(Xt, ap.X_max), saturate(Mt, ap.M_max), saturate(Nt, ap.N_max)
    Xt, Mt, Nt = apply_actuators(X, dX, Xc, Mc, Nc, ap)

    # Plant, eqs (3)-(4).
    cu, cv, cw = E[env.CUR_U], E[env.CUR_V], E[env.CUR_W]
    tdu, tdv, tdw, tdq, tdr = E[env.DIST_U], E[env.DIST_V], E[env.DIST_W], E[env.DIST_Q], E[env.DIST_R]
    dX[IX], dX[IY], dX[IZ], dX[ITH], dX[IPS] = kinematics(th, ps, u, v, w, q, r, cu, cv, cw)
    dX[IU], dX[IV], dX[IW], dX[IQ], dX[IR] = kinetics(pr.plant, th, u, v, w, q, r, Xt, Mt, Nt, tdu, tdv, tdw, tdq, tdr)

    dX[IS] = u_F / speed
    dX[IAH], dX[IBH], dX[IYI], dX[IZI] = a_dot, b_dot, yi_dot, zi_dot
    dX[IXTH], dX[IXPS], dX[IXQ], dX[IXR] = theta_d_dot, psi_d_dot, q_d_dot, r_d_dot
    if cp.observer:  # fed the input the plant received
        dX[IZ1] = ndo_rate(X[IZ1], cp.h_1, u, f1, Xt, md.m1)
        dX[IZ2] = ndo_rate(X[IZ2], cp.h_2, q, f2, Mt, md.m4)
        dX[IZ3] = ndo_rate(X[IZ3], cp.h_3, r, f3, Nt, md.m5)
    else:
        dX[IZ1] = dX[IZ2] = dX[IZ3] = 0.0
    if cp.code == BACKSTEPPING:  # the adaptive bounds of eqs (24), (29), (34)
        dX[ID1] = adaptive_bound_rate(cp.k_delta_1, u_e)
        dX[ID2] = adaptive_bound_rate(cp.k_delta_2, q_e)
        dX[ID3] = adaptive_bound_rate(cp.k_delta_3, r_e)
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
def closed_loop_stage(t, X, E, dX, sig, pr: Problem, mp: MethodParams) -> None:
    """The stage of the built-in controllers: the closed loop (time-invariant: t is not needed)."""
    closed_loop(X, E, dX, sig, pr, mp)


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


# ------------------------------------------------------------------------------------ failure and metrics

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


@kernel
def failure(X, sig, pr: Problem) -> int:
    """The SPEC §8 check of one step: FAIL_NONE, or why the run has failed."""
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


@kernel
def accumulate(acc, sig) -> None:
    """Add one step's signals to the metric accumulators (metrics.ACC; SPEC §8)."""
    acc[A_N] += 1.0
    for a_abs, a_sq, s in ((A_XE_ABS, A_XE_SQ, S_XE), (A_YE_ABS, A_YE_SQ, S_YE), (A_ZE_ABS, A_ZE_SQ, S_ZE)):
        acc[a_abs] += abs(sig[s])
        acc[a_sq] += sig[s] * sig[s]
    for a, s in ((A_PEAK_X, S_X), (A_PEAK_M, S_M), (A_PEAK_N, S_N)):
        acc[a] = max(acc[a], abs(sig[s]))


@kernel
def record_step(n, t, X, sig0, E0, status, every, n_steps, n_window, T, XS, SIG, acc, stored) -> int:
    """Book-keeping of step n at (t, X): store the row when due (every `every` steps, the last one, or a
    failure), and add its signals to the metrics when inside the window and not failed. Returns the new
    number of stored rows."""
    if n % every == 0 or n == n_steps or status != FAIL_NONE:
        flow_signals(X, E0, sig0)
        T[stored] = t
        XS[stored, :] = X
        SIG[stored, :] = sig0
        stored += 1
    if status == FAIL_NONE and n >= n_window:
        accumulate(acc, sig0)
    return stored


# ------------------------------------------------------------------------------------ the main loop

STAGE = closed_loop_stage  # what fixed_step_loop integrates; specialise() makes copies around other stages


def fixed_step_loop(inp: EngineInputs, ctx) -> EngineOutput:
    """Integrate from t = 0 over n_steps of dt; store every ``every`` steps (and the last); accumulate metrics.

    Each stage of a step calls ``STAGE(t, X, E, dX, sig, problem, ctx)``, which writes the state derivative
    dX and the signals. Metrics are accumulated at every step n >= n_window, both ends included, from the
    signals of the first RK4 stage (which is f at the step's own point). A step whose state or signals fail
    the checks of SPEC §8 ends the run. The schedules' pieces are those in force at a step's midpoint (no
    step straddles a switch), and the environment is evaluated once per distinct stage time.
    """
    X0, dt, n_steps, every, pr, tab = inp.X0, inp.dt, inp.n_steps, inp.every, inp.problem, inp.schedules
    n_all = X0.shape[0]
    n_out = n_steps // every + 2
    T = np.zeros(n_out)
    XS = np.zeros((n_out, n_all))
    SIG = np.zeros((n_out, N_SIGNALS))
    acc = np.zeros(N_ACC)
    n_stages = RK4_B.shape[0]
    K = np.zeros((n_stages, n_all))
    Xs = np.zeros(n_all)
    sig0 = np.zeros(N_SIGNALS)
    sig = np.zeros(N_SIGNALS)
    E = np.zeros(env.N_CHANNELS)
    E0 = np.zeros(env.N_CHANNELS)
    piece = np.zeros(env.N_CHANNELS, dtype=np.int64)
    X = X0.copy()
    Xn = np.zeros(n_all)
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
        for i in range(1 if n == n_steps else n_stages):  # the last step needs only its signals
            if i > 0 and RK4_C[i] != RK4_C[i - 1]:
                env.evaluate_pieces(tab, piece, t + RK4_C[i] * dt, E)
            rk_stage_state(X, K, i, dt, Xs)
            STAGE(t + RK4_C[i] * dt, Xs, E, K[i], sig0 if i == 0 else sig, pr, ctx)
        status = failure(X, sig0, pr)
        stored = record_step(n, t, X, sig0, E0, status, every, n_steps, inp.n_window, T, XS, SIG, acc, stored)
        if status != FAIL_NONE:
            t_fail = t
            break
        if n == n_steps:
            break
        rk_final_state(X, K, dt, Xn)
        X[:] = Xn
    return EngineOutput(T, XS, SIG, acc, stored, status, t_fail)


def specialise(stage, name: str, compiled: bool = True, cache: bool = False):
    """A copy of :func:`fixed_step_loop` whose stages call ``stage``: compiled with numba (cached on disk if
    ``cache``) when the engine is, else plain Python (which may call compiled stages)."""
    glb = dict(fixed_step_loop.__globals__)
    glb["STAGE"] = stage
    fn = types.FunctionType(fixed_step_loop.__code__, glb, name)
    fn.__qualname__ = name  # its own name, so that numba's on-disk cache keeps it apart
    fn.__doc__ = fixed_step_loop.__doc__
    return jit.compile_loop(fn, cache) if compiled else fn


_simulate = specialise(closed_loop_stage, "simulate_closed_loop", cache=True)


def simulate(inp: EngineInputs) -> EngineOutput:
    """Run the built-in controllers (every stage is :func:`closed_loop`)."""
    return _simulate(inp, inp.method)


def initialise(X0, pr: Problem, tab: env.ScheduleTable, mp: MethodParams) -> None:
    """Complete an initial state in place: filters start at the t = 0 commands, NDO states at -p(x(0)) (SPEC §4-5).

    ``X0`` holds the plant state and zeros. The signals at t = 0 come from zero-step runs, so no second
    compiled entry point is needed.
    """
    unlimited = pr._replace(y_max=math.inf, z_max=math.inf, theta_max=math.inf)

    def signals_at_zero():
        return simulate(EngineInputs(X0, 1.0, 0, 1, 0, unlimited, tab, mp)).signals[0]

    sig = signals_at_zero()
    X0[IXTH], X0[IXPS] = sig[S_THD], sig[S_PSD]
    sig = signals_at_zero()  # now theta_d' = psi_d' = 0, so q_d, r_d are the t = 0 ones
    X0[IXQ], X0[IXR] = sig[S_QD], sig[S_RD]
    cp = mp.control
    X0[IZ1], X0[IZ2], X0[IZ3] = -cp.h_1 * X0[IU], -cp.h_2 * X0[IQ], -cp.h_3 * X0[IR]
    sig = signals_at_zero()  # every filter at rest: the t = 0 commands
    X0[IXA], X0[IMA], X0[INA] = sig[S_XC], sig[S_MC], sig[S_NC]  # rate-limited actuators start there
