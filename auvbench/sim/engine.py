"""Fixed-step classical RK4 over one augmented state: plant, virtual target, estimator, filter and actuator
states.

The fixed-step loop is written once, :func:`march`, for the scalar engine here and the lanes engine
(:mod:`auvbench.sim.lanes`), which run it with hooks of their own: metrics accumulate at every step, the
trajectory is stored every ``every`` steps, and a step that fails the checks of docs/model.md §8 ends the run. It
integrates whatever its ``STAGE`` evaluates, and calls ``SAMPLE`` before each step (sampled control: the
discrete update, measurement and control of a sample); :func:`specialise` makes a copy of the scalar run
around other hooks (the sampled closed loop here, the user-law loops of :mod:`auvbench.sim.external`). The
closed loop itself is :mod:`auvbench.sim.closed_loop`.
"""

from __future__ import annotations

import math
import types
from typing import NamedTuple

import numpy as np

from auvbench.core import jit
from auvbench.core.jit import kernel
from auvbench.core.layout import N_SIGNALS, PLANT_STATES, ix, sx
from auvbench.core.metrics import (
    A_ABS_RUDDER,
    A_ABS_STERN,
    A_N,
    A_OUT,
    A_PEAK_M,
    A_PEAK_N,
    A_PEAK_X,
    A_SAT_PROP,
    A_SAT_RUDDER,
    A_SAT_STERN,
    A_TRAVEL_RUDDER,
    A_TRAVEL_STERN,
    A_XE_ABS,
    A_XE_SQ,
    A_YE_ABS,
    A_YE_SQ,
    A_ZE_ABS,
    A_ZE_SQ,
    N_ACC,
    TARGETS,
)
from auvbench.model import environment as env
from auvbench.model import paths
from auvbench.model.actuators import FINS, IDEAL
from auvbench.model.control.discrete import zoh_gain
from auvbench.model.plants import TABLE1
from auvbench.sim.closed_loop import (
    IDEAL_PIECES,
    MethodParams,
    Problem,
    Sampled,
    closed_loop,
    closed_loop_stage,
    control_sample,
    flow_signals,
    plant_stage,
)

__all__ = ["MethodParams", "Problem", "closed_loop", "flow_signals"]


class EngineInputs(NamedTuple):
    """One run, ready for :func:`simulate`: initial state, step and counts, problem, schedules and method, and
    for sampled control its period in steps and the sensor errors (continuous: every = 0)."""

    X0: np.ndarray  # the augmented initial state (layout.STATES of the run, then a user law's states)
    dt: float  # s
    n_steps: int
    every: int  # store every `every` steps (and the last)
    n_window: int  # metrics from step n_window on
    problem: Problem
    schedules: env.ScheduleTable
    method: MethodParams
    control_every: int = 0  # steps per control period; 0: continuous control
    sensors: np.ndarray = np.zeros((0, len(PLANT_STATES)))  # (n_samples, 10) errors of the measurements
    first: int = 0  # the step X0 is at: a run resumed there (auvbench.runs.stepper) marches steps first..n_steps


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
    """out = X + h sum_k B[k] K[k]: the state after a step, from its stage derivatives (out may be X)."""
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
    """The docs/model.md §8 check of one step: FAIL_NONE, or why the run has failed."""
    # x * 0 is 0 for a finite x and NaN for an infinite or NaN one: one test for all the values
    probe = 0.0
    for j in range(X.shape[0]):
        probe += X[j] * 0.0
    for j in range(sig.shape[0]):
        probe += sig[j] * 0.0
    if probe != 0.0:
        return FAIL_NONFINITE
    return limit_failure(X, sig, pr)


@kernel
def limit_failure(X, sig, pr: Problem) -> int:
    """The limits of docs/model.md §8 on finite values: FAIL_NONE, or which limit the step broke."""
    if abs(X[ix.theta]) >= pr.theta_max:
        return FAIL_PITCH
    if abs(sig[sx.y_e]) > pr.y_max:
        return FAIL_CROSS_TRACK
    if abs(sig[sx.z_e]) > pr.z_max:
        return FAIL_VERTICAL
    return FAIL_NONE


@kernel
def accumulate(acc, sig) -> None:
    """Add one step's signals to the metric accumulators (metrics.ACC; docs/model.md §8)."""
    acc[A_N] += 1.0
    for a_abs, a_sq, s in ((A_XE_ABS, A_XE_SQ, sx.x_e), (A_YE_ABS, A_YE_SQ, sx.y_e), (A_ZE_ABS, A_ZE_SQ, sx.z_e)):
        acc[a_abs] += abs(sig[s])
        acc[a_sq] += sig[s] * sig[s]
    for a, s in ((A_PEAK_X, sx.X_tau), (A_PEAK_M, sx.M_tau), (A_PEAK_N, sx.N_tau)):
        acc[a] = max(acc[a], abs(sig[s]))


@kernel
def accumulate_actuators(acc, X, sig) -> None:
    """The vehicle's actuators: steps at a limit, fin travel |delta'| (times dt later), |delta| (metrics.ACC)."""
    acc[A_SAT_PROP] += sig[sx.sat_prop]
    acc[A_SAT_STERN] += sig[sx.sat_stern]
    acc[A_SAT_RUDDER] += sig[sx.sat_rudder]
    acc[A_TRAVEL_STERN] += abs(sig[sx.delta_s_dot])
    acc[A_TRAVEL_RUDDER] += abs(sig[sx.delta_r_dot])
    acc[A_ABS_STERN] += abs(X[ix.delta_s])
    acc[A_ABS_RUDDER] += abs(X[ix.delta_r])


@kernel
def track_targets(acc, sig, n: int) -> None:
    """Mark step n in each fixed target's accumulator when the path error is outside it (metrics.TARGETS)."""
    err = max(abs(sig[sx.y_e]), abs(sig[sx.z_e]))
    for k in range(len(TARGETS)):
        if err > TARGETS[k]:
            acc[A_OUT[k]] = n + 1.0


@kernel
def record_step(n, t, X, sig0, E0, status, every, n_steps, n_window, T, XS, SIG, acc, stored, pr) -> int:
    """Book-keeping of step n at (t, X): store the row when due (every `every` steps, the last one, or a
    failure), and add its signals to the metrics when inside the window and not failed. Returns the new
    number of stored rows."""
    if n % every == 0 or n == n_steps or status != FAIL_NONE:
        flow_signals(X, E0, sig0, pr)
        T[stored] = t
        for j in range(X.shape[0]):  # element by element: X and sig0 may be lanes of the lanes engine
            XS[stored, j] = X[j]
        for j in range(sig0.shape[0]):
            SIG[stored, j] = sig0[j]
        stored += 1
    if status == FAIL_NONE:
        track_targets(acc, sig0, n)
    if status == FAIL_NONE and n >= n_window:
        accumulate(acc, sig0)
        if pr.actuation == FINS:
            accumulate_actuators(acc, X, sig0)
    return stored


# ------------------------------------------------------------------------------------ the main loop


@kernel
def no_sample(n: int, X, E, sig, pr, ctx) -> None:
    """Continuous control: nothing happens between steps."""


class Workspace(NamedTuple):
    """What one engine's steps work on (1-D arrays for one run, rows of lanes for the lanes engine): the RK4
    stage derivatives K, the stage state Xs, the environment E, the signals of stage 0 and of the others, and
    the records the book-keeping fills (its counters in ``count``: rows stored and failure code, or lanes
    still running; ``t_fail``: the failure time)."""

    K: np.ndarray
    Xs: np.ndarray
    E: np.ndarray
    sig0: np.ndarray
    sig: np.ndarray
    T: np.ndarray
    XS: np.ndarray
    SIG: np.ndarray
    acc: np.ndarray
    count: np.ndarray
    t_fail: np.ndarray
    every: int
    n_steps: int
    n_window: int
    first: int  # the step the march starts at (0, or where a resumed run stands)


@kernel
def environment(tab: env.ScheduleTable, piece, t: float, ws: Workspace) -> None:
    """The schedules' values at t (their pieces chosen) into the workspace."""
    env.evaluate_pieces(tab, piece, t, ws.E)


@kernel
def book(n: int, t: float, X, ws: Workspace, pr: Problem) -> bool:
    """Step n's checks and book-keeping (on X and stage 0's signals): store, accumulate, stop on a failure."""
    status = failure(X, ws.sig0, pr)
    ws.count[0] = record_step(
        n, t, X, ws.sig0, ws.E, status, ws.every, ws.n_steps, ws.n_window, ws.T, ws.XS, ws.SIG, ws.acc,
        ws.count[0], pr,
    )  # fmt: skip
    ws.count[1] = status
    if status != FAIL_NONE:
        ws.t_fail[0] = t
    return status != FAIL_NONE


@kernel
def advance(X, K, h: float, ws: Workspace) -> None:
    """The state after a step, in place."""
    rk_final_state(X, K, h, X)


#: The hooks of :func:`march` (each engine sets its own): the environment, the sample before a step, the RK4
#: stage state, the stage, the book-keeping of a step and the step's end.
ENVIRONMENT = environment
SAMPLE = no_sample  # called at the start of each step, on its state (sampled control: update, measure, control)
RK_STAGE = rk_stage_state
STAGE = closed_loop_stage  # what the loop integrates at each stage
BOOK = book
ADVANCE = advance


def march(X, dt: float, n_steps: int, tab: env.ScheduleTable, piece, ws: Workspace, pr, ctx) -> None:
    """The fixed-step RK4 loop, written once for every engine: from t = 0 (or from step ws.first, where a
    resumed run stands) to t = n_steps dt.

    Each step first calls ``SAMPLE(n, X, E, sig0, problem, ctx)``; each stage of it then calls
    ``STAGE(t, X, E, dX, sig, problem, ctx)``, which writes the state derivative dX and the signals. After
    the first stage (f at the step's own point) ``BOOK`` checks the step (docs/model.md §8), stores its row when due and
    accumulates its metrics; a failure ends the run. The schedules' pieces are those in force at a step's
    midpoint (no step straddles a switch), and the environment is evaluated once per distinct stage time.
    The scalar engine runs it with the hooks above; the lanes engine (:mod:`auvbench.sim.lanes`) with hooks
    that do the same on every lane of a block.
    """
    n_stages = RK4_B.shape[0]
    for n in range(ws.first, n_steps + 1):
        t = n * dt
        # E still holds the environment at the end of the previous step; it is the same at t unless a piece
        # switches here (the previous step used the pieces at t - dt/2). A resumed run first recomputes that
        # environment as the previous step evaluated it (its last stage time), so that it goes on bit for bit.
        if n == ws.first and n > 0:
            env.select_pieces(tab, (n - 1) * dt + 0.5 * dt, piece)
            ENVIRONMENT(tab, piece, (n - 1) * dt + RK4_C[n_stages - 1] * dt, ws)
        if n == 0 or env.switch_between(tab, t - 0.5 * dt, t + 0.5 * dt):
            env.select_pieces(tab, t + 0.5 * dt, piece)
            ENVIRONMENT(tab, piece, t, ws)
        SAMPLE(n, X, ws.E, ws.sig0, pr, ctx)
        for i in range(1 if n == n_steps else n_stages):  # the last step needs only its signals
            if i > 0 and RK4_C[i] != RK4_C[i - 1]:
                ENVIRONMENT(tab, piece, t + RK4_C[i] * dt, ws)
            RK_STAGE(X, ws.K, i, dt, ws.Xs)
            STAGE(t + RK4_C[i] * dt, ws.Xs, ws.E, ws.K[i], ws.sig0 if i == 0 else ws.sig, pr, ctx)
            if i == 0 and BOOK(n, t, X, ws, pr):
                return
        if n == n_steps:
            return
        ADVANCE(X, ws.K, dt, ws)


def hooked(fn, hooks: dict, name: str):
    """A copy of ``fn`` (:func:`march`, or a loop calling it) whose global hooks are ``hooks`` ({global
    name: function}), named ``name`` (so that numba's on-disk cache keeps each copy apart)."""
    new = types.FunctionType(fn.__code__, {**fn.__globals__, **hooks}, name, fn.__defaults__)
    new.__qualname__ = name
    new.__doc__ = fn.__doc__
    return new


MARCH = march  # the loop fixed_step_loop runs (specialise sets each copy's own)


def fixed_step_loop(inp: EngineInputs, ctx) -> EngineOutput:
    """One run of :func:`march` on the scalar engine: store every ``every`` steps (and the last), accumulate
    metrics at every step n >= n_window, both ends included."""
    X0, dt, n_steps, every, pr, tab = inp.X0, inp.dt, inp.n_steps, inp.every, inp.problem, inp.schedules
    n_all = X0.shape[0]
    n_out = (n_steps - inp.first) // every + 2
    ws = Workspace(
        np.zeros((RK4_B.shape[0], n_all)), np.zeros(n_all), np.zeros(env.N_CHANNELS), np.zeros(N_SIGNALS),
        np.zeros(N_SIGNALS), np.zeros(n_out), np.zeros((n_out, n_all)), np.zeros((n_out, N_SIGNALS)),
        np.zeros(N_ACC), np.zeros(2, dtype=np.int64), np.full(1, math.nan), every, n_steps, inp.n_window,
        inp.first,
    )  # fmt: skip
    piece = np.zeros(env.N_CHANNELS, dtype=np.int64)
    X = X0.copy()
    MARCH(X, dt, n_steps, tab, piece, ws, pr, ctx)
    return EngineOutput(ws.T, ws.XS, ws.SIG, ws.acc, int(ws.count[0]), int(ws.count[1]), float(ws.t_fail[0]))


def specialise(stage, name: str, compiled: bool = True, cache: bool = False, sample=no_sample, counted=False):
    """A copy of :func:`fixed_step_loop` whose stages call ``stage`` (and whose steps ``sample``): compiled
    with numba (cached on disk if ``cache``) when the engine is, else plain Python (which may call compiled
    stages). Its step loop is compiled without reference counting (:func:`auvbench.core.jit.compile_march`),
    but ``counted`` (a user's law, which may allocate arrays): inlined into the loop with counting on."""
    if not compiled:  # plain Python calls the sample with Python objects: take its Python form
        sample = getattr(sample, "py_func", sample)
    loop = hooked(march, {"STAGE": stage, "SAMPLE": sample}, f"{name}_march")
    if compiled:
        loop = kernel(loop) if counted else jit.compile_march(loop, cache)
    fn = hooked(fixed_step_loop, {"MARCH": loop}, name)
    return jit.compile_loop(fn, cache) if compiled else fn


def not_ideal(pr: Problem) -> str:
    """What keeps a problem from being an ideal one (closed_loop.IDEAL_PIECES), or '' if it is one."""
    if pr.actuation != IDEAL:
        return "the vehicle's own actuators"
    if pr.plant_kind != TABLE1:
        return "a 6-DOF plant"
    if pr.path_kind in paths.TABLE_PATHS:
        return "a waypoint path"
    return ""


#: The compiled loops, by name: continuous control in general and on an ideal problem, and sampled control.
CLOSED_LOOP, IDEAL_LOOP, SAMPLED_LOOP = "simulate_closed_loop", "simulate_ideal_loop", "simulate_sampled_loop"

_simulate = specialise(closed_loop_stage, CLOSED_LOOP, cache=True)
_simulate_ideal = specialise(
    kernel(jit.variant(closed_loop_stage, IDEAL_PIECES, "_ideal")) if jit.ENABLED else closed_loop_stage,
    IDEAL_LOOP,
    cache=True,
)
_simulate_sampled = specialise(plant_stage, SAMPLED_LOOP, cache=True, sample=control_sample)
SAMPLED = _simulate_sampled  # the compiled sampled loop, for a compiled caller (auvbench.sim.stepped)


def loops_of(pr: Problem, control_every: int) -> tuple[str, ...]:
    """The compiled loops a run needs: its continuous one (which its initial state needs too), and under
    sampled control the sampled one."""
    continuous = CLOSED_LOOP if not_ideal(pr) else IDEAL_LOOP
    return (continuous, SAMPLED_LOOP) if control_every else (continuous,)


def sampled_context(inp: EngineInputs) -> Sampled:
    """The context of a sampled run (its scratch arrays are fresh: one context per run)."""
    n = inp.X0.shape[0]
    T = inp.control_every * inp.dt
    return Sampled(inp.method, inp.control_every, T, inp.sensors, np.zeros(3), np.zeros(n), np.zeros(len(PLANT_STATES)))


def simulate(inp: EngineInputs) -> EngineOutput:
    """Run the built-in controllers: every stage is the closed loop, or under sampled control the plant with
    the commands of the last sample."""
    if inp.control_every > 0:
        return _simulate_sampled(inp, sampled_context(inp))
    if not_ideal(inp.problem) or inp.method.los.on:  # the ideal pieces have no LOS observer
        return _simulate(inp, inp.method)
    return _simulate_ideal(inp, inp.method)


def resume_sampled(inp: EngineInputs, ctx: Sampled) -> EngineOutput:
    """The sampled loop from step ``inp.first`` (``inp.X0`` the state there) to ``inp.n_steps`` in the context
    ``ctx`` of its run, which carries the held commands and the controller's rates from call to call; a sample
    at ``ctx.resume`` has been taken already (by the call that ended there). Marching a run in pieces this
    way gives the states of one march bit for bit (tests/unit/test_stepper.py)."""
    return _simulate_sampled(inp, ctx)


def initialise(X0, pr: Problem, tab: env.ScheduleTable, mp: MethodParams, T: float = 0.0) -> None:
    """Complete an initial state in place: filters (and a LOS observer) start at the t = 0 commands, NDO states
    at -p(x(0)) (docs/model.md §4-5), with p's gain that of control period T (0: continuous;
    auvbench.model.control.discrete), so that tau_hat(0) = 0.

    ``X0`` holds the plant state and zeros. The signals at t = 0 come from zero-step runs, so no second
    compiled entry point is needed.
    """
    unlimited = pr._replace(y_max=math.inf, z_max=math.inf, theta_max=math.inf)

    def signals_at_zero(method=mp):
        return simulate(EngineInputs(X0, 1.0, 0, 1, 0, unlimited, tab, method)).signals[0]  # continuous, one stage

    if mp.los.on:  # the LOS observer starts at the guidance law's t = 0 angles, its rates at 0
        sig = signals_at_zero(mp._replace(los=mp.los._replace(on=0)))
        X0[ix.los_theta], X0[ix.los_psi] = sig[sx.theta_d], sig[sx.psi_d]
    sig = signals_at_zero()
    X0[ix.xi_theta], X0[ix.xi_psi] = sig[sx.theta_d], sig[sx.psi_d]
    sig = signals_at_zero()  # now theta_d' = psi_d' = 0, so q_d, r_d are the t = 0 ones
    X0[ix.xi_q], X0[ix.xi_r] = sig[sx.q_d], sig[sx.r_d]
    cp = mp.control
    X0[ix.z_1], X0[ix.z_2], X0[ix.z_3] = (
        -zoh_gain(cp.h_1, T) * X0[ix.u_r],
        -zoh_gain(cp.h_2, T) * X0[ix.q],
        -zoh_gain(cp.h_3, T) * X0[ix.r],
    )
    sig = signals_at_zero()  # every filter at rest: the t = 0 commands
    X0[ix.X_act], X0[ix.M_act], X0[ix.N_act] = (
        sig[sx.X_cmd],
        sig[sx.M_cmd],
        sig[sx.N_cmd],
    )  # rate-limited actuators start there
    # the vehicle's own actuators start at rest: the propeller stopped, the fins centred (X0's zeros)
