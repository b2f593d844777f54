"""The lanes engine: L runs of one method advanced side by side, for studies.

Every quantity of the L runs lives in a row of L values — states ``X[j, l]``, signals, environment, the RK4
stage derivatives ``K[i, j, l]`` — and each stage evaluates the closed loop in one loop over the lanes,
through lane views (:mod:`auvbench.sim.soa`), so that the compiler turns it into packed instructions. The closed
loop is not written twice: it is :func:`auvbench.sim.closed_loop.closed_loop` itself, copied by
:func:`auvbench.core.jit.variant` with

- the elementary functions of :mod:`auvbench.sim.vecmath` in place of libm's (libm calls cannot vectorise), and
- the pieces a lanes configuration does not take swapped for the ones it does (ideal actuators, the 5-DOF
  plant, a path given by a formula), so that the loop carries no branch it never runs.

What may differ between the lanes of a block is what a study draws or a search tries: the initial state,
the simulated vehicle (Table 1), the schedules' term values (their pieces and terms are shared) and the
method's gains. Everything else — the method's laws, step, horizon, path, limits — is common;
:func:`block_key` says which runs can share a block. All the lanes' per-stage values live in one workspace
block at offsets the compiler knows (see OFF_X), so that it can prove the loop's writes never overlap its
reads and vectorise it without run-time checks.

Each lane is computed exactly as it would be alone — its own operations in the scalar loop's order, the
lane count and the other lanes have no effect on a bit of it (tests/unit/test_lanes.py) — and it differs
from the scalar engine only by rounding: of the elementary functions (at most 2 ulp each) and of the
products fused with the sums they feed (one rounding instead of two, :data:`auvbench.core.jit.FUSED`; 1.2x the
speed); metrics agree to ~1e-13 relative, and the scalar engine stays the reference. A failed lane stops: its state is
frozen, its record kept, the other lanes go on.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from auvbench.core import angles, jit
from auvbench.core.jit import kernel
from auvbench.core.layout import N_SIGNALS, N_STATES
from auvbench.core.metrics import N_ACC
from auvbench.model import environment as env
from auvbench.model import paths
from auvbench.model.control import ControlParams
from auvbench.model.guidance import GuidanceParams
from auvbench.model.vehicle import Vehicle
from auvbench.sim import closed_loop as cl
from auvbench.sim import engine, vecmath
from auvbench.sim.engine import (
    FAIL_NONE,
    FAIL_NONFINITE,
    RK4_A,
    RK4_B,
    EngineInputs,
    EngineOutput,
    limit_failure,
    record_step,
)
from auvbench.sim.soa import WIDTH, flat, lane, values

#: A chunk runs on lanes (``--engine auto``) when it holds at least this many runs of one method.
MIN_RUNS = 4
ENGINES = ("auto", "scalar", "lanes")  # the CLI's --engine (checked in cli_base._engine)


# ------------------------------------------------------------------------------------------ one lane


@kernel
def lane_vehicle(p) -> Vehicle:
    """A lane's simulated vehicle from its column p (one row per Vehicle field)."""
    return Vehicle(*values(p, N_VEHICLE))


N_VEHICLE = len(Vehicle._fields)


@kernel
def lane_problem(pr: cl.Problem, p) -> cl.Problem:
    """A lane's problem: the block's common problem with the lane's vehicle (its column p)."""
    return cl.Problem(
        lane_vehicle(p), pr.model, pr.path_kind, pr.path_prm, pr.cf_max, pr.cu_max, pr.y_max, pr.z_max,
        pr.theta_max, pr.actuation, pr.fins, pr.plant_kind, pr.remus,
    )  # fmt: skip


assert len(cl.Problem._fields) == 13, "lane_problem lists every Problem field"


#: A method's gains, which may differ between the lanes of a block (its kinds, actuators and frame may not):
#: the last fields of each record (generated from the laws' declarations, auvbench.core.spec).
GUIDANCE_GAINS = GuidanceParams.lanes
CONTROL_GAINS = ControlParams.lanes
N_GUIDANCE_SHARED = len(GuidanceParams._fields) - len(GUIDANCE_GAINS)
N_CONTROL_SHARED = len(ControlParams._fields) - len(CONTROL_GAINS)
N_GUIDANCE_GAINS = len(GUIDANCE_GAINS)
N_CONTROL_GAINS = len(CONTROL_GAINS)
assert GuidanceParams._fields[N_GUIDANCE_SHARED:] == GUIDANCE_GAINS
assert ControlParams._fields[N_CONTROL_SHARED:] == CONTROL_GAINS


@kernel
def lane_method(mp: cl.MethodParams, g) -> cl.MethodParams:
    """A lane's method: the block's common method with the lane's gains (its column g, GUIDANCE_GAINS then
    CONTROL_GAINS)."""
    gp, cp = mp.guidance, mp.control
    return cl.MethodParams(
        GuidanceParams(*gp[:N_GUIDANCE_SHARED], *values(g, N_GUIDANCE_GAINS)),
        ControlParams(*cp[:N_CONTROL_SHARED], *values(g, N_CONTROL_GAINS, N_GUIDANCE_GAINS)),
        mp.actuators, mp.frame, mp.observer_input, mp.direct, mp.los, mp.policy,
    )  # fmt: skip


def method_gains(mp: cl.MethodParams) -> list[float]:
    """A method's gains in :func:`lane_method`'s order."""
    return [float(getattr(mp.guidance, f)) for f in GUIDANCE_GAINS] + [
        float(getattr(mp.control, f)) for f in CONTROL_GAINS
    ]


def method_shape(mp: cl.MethodParams) -> cl.MethodParams:
    """What the lanes of a block share of their methods: everything but the gains (set to 0 here)."""
    return mp._replace(
        guidance=mp.guidance._replace(**dict.fromkeys(GUIDANCE_GAINS, 0.0)),
        control=mp.control._replace(**dict.fromkeys(CONTROL_GAINS, 0.0)),
    )


class LaneTerms(NamedTuple):
    """The schedule values of a block's lanes, one column per lane (the pieces and terms are shared)."""

    a: np.ndarray  # (n_terms, WIDTH)
    omega: np.ndarray
    phi: np.ndarray
    samples: np.ndarray  # (n_samples, WIDTH)


@kernel
def add_term_lanes(W, kind: int, samples, t: float) -> None:
    """The term in rows OFF_TERM..+2 of W (a, omega, phi; a kind other than a series, whose ``samples`` are
    then not read) added to the sum in row OFF_TERM + 3, every lane: lane views of W, rows the compiler can
    tell apart, so the loop vectorises."""
    for l in range(WIDTH):  # noqa: E741
        v = lane(W, l, OFF_TERM, 4)
        v[3] += env.term_value(kind, v[0], v[1], v[2], 0, samples, t)


@kernel
def evaluate_lanes(tab: env.ScheduleTable, terms: LaneTerms, piece, t: float, W) -> None:
    """:func:`auvbench.model.environment.evaluate_pieces` on every lane, into the workspace rows OFF_E: the pieces
    (``piece``, selected on ``tab``) are shared, each lane has its own term values; each lane's sum is the
    scalar one, term by term in the same order."""
    for channel in range(piece.shape[0]):
        k = piece[channel]
        for l in range(WIDTH):  # noqa: E741  (rows OFF_TERM: the term's a, omega, phi and the channel's sum)
            W[OFF_TERM + 3, l] = 0.0
        for i in range(tab.term_ptr[k], tab.term_ptr[k + 1]):
            kind, first = tab.term_kind[i], tab.term_first[i]
            if kind == env.TERM_GM:  # a series of each lane's own: lane by lane
                for l in range(WIDTH):  # noqa: E741
                    W[OFF_TERM + 3, l] += env.term_value(
                        kind, terms.a[i, l], terms.omega[i, l], terms.phi[i, l], first, lane(terms.samples, l), t
                    )
                continue
            for l in range(WIDTH):  # noqa: E741
                W[OFF_TERM, l], W[OFF_TERM + 1, l] = terms.a[i, l], terms.omega[i, l]
                W[OFF_TERM + 2, l] = terms.phi[i, l]
            # one loop per kind, the kind a constant in it: branch-free, it vectorises
            if kind == env.TERM_SIN:
                add_term_lanes(W, env.TERM_SIN, lane(terms.samples, 0), t)
            elif kind == env.TERM_COS:
                add_term_lanes(W, env.TERM_COS, lane(terms.samples, 0), t)
            else:
                add_term_lanes(W, env.TERM_CONST, lane(terms.samples, 0), t)
        for l in range(WIDTH):  # noqa: E741
            W[OFF_E + channel, l] = W[OFF_TERM + 3, l]


# ---------------------------------------------------------------------------------------- RK4 on lanes


@kernel
def rk_stage_lanes(X, K, i, h, Xs):
    """:func:`auvbench.sim.engine.rk_stage_state` on every lane: each lane's sum in the same order, over the
    block as one flat loop (lanes innermost), which vectorises. Written apart from it for that loop order alone
    (the tableau RK4_A, B, C is the one of the engine; tests/unit/test_lanes.py checks each lane bit for bit
    against a run alone)."""
    x, xs = flat(X), flat(Xs)
    n = x.shape[0]
    for m in range(n):
        xs[m] = x[m]
    for k in range(i):
        c = h * RK4_A[i, k]
        kk = flat(K[k])
        for m in range(n):
            xs[m] += c * kk[m]


@kernel
def rk_final_lanes(X, K, h, out):
    """:func:`auvbench.sim.engine.rk_final_state` on every lane, likewise (``out`` may be X)."""
    x, o = flat(X), flat(out)
    n = x.shape[0]
    for m in range(n):
        o[m] = x[m]
    for k in range(K.shape[0]):
        c = h * RK4_B[k]
        kk = flat(K[k])
        for m in range(n):
            o[m] += c * kk[m]


# The workspace of one stage: every lane view the closed loop gets is a row range of one block, at an offset
# the compiler knows, so it can prove that the loop's writes (derivatives, signals) never touch what the same
# or another lane reads (state, environment, vehicle) — with separate arrays it would need run-time overlap
# checks, which it does not emit for a loop of WIDTH iterations.
OFF_X = 0
OFF_E = OFF_X + N_STATES
OFF_DX = OFF_E + env.N_CHANNELS
OFF_SIG = OFF_DX + N_STATES
OFF_P = OFF_SIG + N_SIGNALS
OFF_G = OFF_P + len(Vehicle._fields)
OFF_TERM = OFF_G + len(GUIDANCE_GAINS) + len(CONTROL_GAINS)  # one schedule term's a, omega, phi; their sum
ROWS = OFF_TERM + 4


def closed_loop_lanes(W, pr, mp) -> None:
    """One RK4 stage of every lane: the closed loop on each lane's column of the workspace (the loop that
    vectorises; compiled as a function of its own)."""
    for l in range(WIDTH):  # noqa: E741
        cl.closed_loop(
            lane(W, l, OFF_X, N_STATES), lane(W, l, OFF_E, env.N_CHANNELS), lane(W, l, OFF_DX, N_STATES),
            lane(W, l, OFF_SIG, N_SIGNALS), lane_problem(pr, lane(W, l, OFF_P)), lane_method(mp, lane(W, l, OFF_G)),
        )  # fmt: skip


def book_lanes(n, t, X, W, every, n_steps, n_window, T, XS, SIG, ACC, stored, status, t_fail, active, probe, pr):
    """The scalar loop's failure check and book-keeping of step n, lane by lane (the active ones), on the
    state X and the signals and environment of the step's first stage (in the workspace); returns how many
    lanes failed at this step. Compiled as a function of its own."""
    for l in range(WIDTH):  # noqa: E741  (engine.failure's finiteness probe, every lane at once)
        probe[l] = 0.0
    for j in range(X.shape[0]):
        for l in range(WIDTH):  # noqa: E741
            probe[l] += X[j, l] * 0.0
    for j in range(OFF_SIG, OFF_SIG + N_SIGNALS):
        for l in range(WIDTH):  # noqa: E741
            probe[l] += W[j, l] * 0.0
    failed = 0
    for l in range(WIDTH):  # noqa: E741
        if not active[l]:
            continue
        x, s0 = lane(X, l), lane(W, l, OFF_SIG, N_SIGNALS)
        code = FAIL_NONFINITE if probe[l] != 0.0 else limit_failure(x, s0, pr)
        e0 = lane(W, l, OFF_E, env.N_CHANNELS)
        stored[l] = record_step(
            n, t, x, s0, e0, code, every, n_steps, n_window, T[l], XS[l], SIG[l], ACC[l], stored[l],
            lane_problem(pr, lane(W, l, OFF_P)),
        )  # fmt: skip
        if code != FAIL_NONE:
            status[l], t_fail[l], active[l] = code, t, False
            failed += 1
    return failed


# ------------------------------------------------------------------------- the loop, with the lanes' hooks


class LaneWorkspace(NamedTuple):
    """:class:`auvbench.sim.engine.Workspace` of a block of lanes: the stage state, environment and signals
    are row ranges of one workspace block W, and each lane has its own records (T, XS, SIG, acc: one per lane),
    counts, failure codes and times; ``count[0]``: the lanes still running."""

    K: np.ndarray  # (n_stages, n_all, WIDTH)
    Xs: np.ndarray  # W's state rows
    E: np.ndarray  # W
    sig0: np.ndarray  # W
    sig: np.ndarray  # W
    T: np.ndarray  # (WIDTH, n_out)
    XS: np.ndarray
    SIG: np.ndarray
    acc: np.ndarray  # (WIDTH, N_ACC)
    count: np.ndarray
    t_fail: np.ndarray  # (WIDTH,)
    every: int
    n_steps: int
    n_window: int
    W: np.ndarray
    terms: LaneTerms
    stored: np.ndarray
    status: np.ndarray
    active: np.ndarray
    Xn: np.ndarray
    probe: np.ndarray  # (WIDTH,): book_lanes' scratch
    first: int  # the step the march starts at (always 0: a block runs from the start)


@kernel
def environment_lanes(tab: env.ScheduleTable, piece, t: float, ws: LaneWorkspace) -> None:
    """:func:`auvbench.sim.engine.environment` on every lane."""
    evaluate_lanes(tab, ws.terms, piece, t, ws.W)


@kernel
def stage_lanes(t, Xs, W, Ki, sig, pr, mp) -> None:
    """One RK4 stage of every lane (``Xs`` is W's state rows): the closed loop, its derivatives into Ki."""
    closed_loop_lanes(W, pr, mp)
    ki, dx = flat(Ki), flat(W[OFF_DX : OFF_DX + Ki.shape[0]])
    for m in range(ki.shape[0]):
        ki[m] = dx[m]


@kernel
def book_step_lanes(n: int, t: float, X, ws: LaneWorkspace, pr) -> bool:
    """:func:`auvbench.sim.engine.book` on every lane still running; True when none is."""
    ws.count[0] -= book_lanes(
        n, t, X, ws.W, ws.every, ws.n_steps, ws.n_window, ws.T, ws.XS, ws.SIG, ws.acc, ws.stored, ws.status,
        ws.t_fail, ws.active, ws.probe, pr,
    )  # fmt: skip
    return ws.count[0] == 0


@kernel
def advance_lanes(X, K, h: float, ws: LaneWorkspace) -> None:
    """:func:`auvbench.sim.engine.advance` on every lane still running (a failed lane's state stays)."""
    if ws.count[0] == WIDTH:  # every lane running: in place
        rk_final_lanes(X, K, h, X)
        return
    rk_final_lanes(X, K, h, ws.Xn)
    for j in range(X.shape[0]):
        for l in range(WIDTH):  # noqa: E741
            X[j, l] = ws.Xn[j, l] if ws.active[l] else X[j, l]


#: The scalar engine's loop with the lanes' hooks: one loop for both engines (without reference counting, as
#: the scalar one: :func:`auvbench.core.jit.compile_march`), its multiply-adds fused (:data:`jit.FUSED`).
march_lanes = jit.compile_march(
    engine.hooked(
        engine.march,
        {
            "ENVIRONMENT": environment_lanes,
            "SAMPLE": engine.no_sample,
            "RK_STAGE": rk_stage_lanes,
            "STAGE": stage_lanes,
            "BOOK": book_step_lanes,
            "ADVANCE": advance_lanes,
        },
        "march_lanes",
    ),
    cache=True,
    fused=True,
)


def lanes_loop(X0, dt, n_steps, every, n_window, pr, P, G, tab, terms, mp):
    """:func:`auvbench.sim.engine.march` on a block of WIDTH lanes (continuous control).

    X0 is (N_STATES, WIDTH); P (26, WIDTH) the lanes' vehicles; G their methods' gains (GUIDANCE_GAINS, then
    CONTROL_GAINS); tab the schedule table of the first lane (its pieces and terms are every lane's) and
    terms the lanes' term values; mp the method without its gains (:func:`method_shape`). Returns per lane
    the stored times (WIDTH, n_out), states (WIDTH, n_out, N_STATES), signals, accumulators (WIDTH, N_ACC),
    stored counts, failure codes and times. The failure checks and book-keeping are the scalar loop's, lane
    by lane (:func:`book_lanes`); the stages run in :func:`closed_loop_lanes`.
    """
    n_all = X0.shape[0]
    L = WIDTH
    n_out = n_steps // every + 2
    W = np.zeros((ROWS, L))
    W[OFF_P : OFF_P + P.shape[0], :] = P
    W[OFF_G : OFF_G + G.shape[0], :] = G
    ws = LaneWorkspace(
        np.zeros((RK4_B.shape[0], n_all, L)), W[OFF_X : OFF_X + n_all], W, W, W, np.zeros((L, n_out)),
        np.zeros((L, n_out, n_all)), np.zeros((L, n_out, N_SIGNALS)), np.zeros((L, N_ACC)), np.full(1, L),
        np.full(L, math.nan), every, n_steps, n_window, W, terms, np.zeros(L, dtype=np.int64),
        np.zeros(L, dtype=np.int64), np.ones(L, dtype=np.bool_), np.zeros((n_all, L)), np.zeros(L), 0,
    )  # fmt: skip
    piece = np.zeros(env.N_CHANNELS, dtype=np.int64)
    march_lanes(X0.copy(), dt, n_steps, tab, piece, ws, pr, mp)
    return ws.T, ws.XS, ws.SIG, ws.acc, ws.stored, ws.status, ws.t_fail


#: What a lanes configuration swaps: libm for vecmath, and each generic piece for the one it takes.
REPLACE = {math: vecmath.MATH, angles.wrap: vecmath.wrap, **cl.IDEAL_PIECES}


def build(replace: dict, suffix: str):
    """The lanes loop compiled with ``replace`` (its stage and book-keeping functions of their own)."""
    stage = kernel(jit.variant(closed_loop_lanes, replace, suffix))
    book = jit.compile_loop(jit.variant(book_lanes, replace, suffix), cache=True, fused=True)
    return jit.compile_loop(
        jit.variant(lanes_loop, {**replace, closed_loop_lanes: stage, book_lanes: book}, suffix), True, fused=True
    )


_SUFFIX = f"_lanes{WIDTH}"  # the compiled code is cached per width
_lanes_loop = build(REPLACE, _SUFFIX)


# ------------------------------------------------------------------------------------- the blocks


def unsupported(inp: EngineInputs) -> str:
    """Why a run cannot go on lanes ('' if it can)."""
    if inp.control_every:
        return "sampled control runs on the scalar engine"
    why = engine.not_ideal(inp.problem)
    if why:
        return f"{why} runs on the scalar engine"
    if inp.X0.shape[0] != N_STATES:
        return "a run with states of its own runs on the scalar engine"
    tab = inp.schedules
    sinusoid = (tab.term_kind == env.TERM_SIN) | (tab.term_kind == env.TERM_COS)
    if sinusoid.any():
        reach = np.abs(tab.term_omega[sinusoid]) * inp.n_steps * inp.dt + np.abs(tab.term_phi[sinusoid])
        if not np.all(reach < vecmath.SIN_RANGE):
            return "a schedule's phase leaves the range of the lanes engine's sin"
    return ""


def is_compiled() -> bool:
    """Whether the lanes engine's compiled code is in the on-disk cache (else its first use compiles it)."""
    return not jit.ENABLED or any(jit.cache_dir().rglob(f"lanes.lanes_loop{_SUFFIX}-*.nbi"))


def method_supported(method) -> bool:
    """Whether a method can run on lanes: the built-in controllers without a LOS observer (a user's law, and a
    method with a LOS observer, run on the scalar engine: the ideal pieces leave the observer out)."""
    return method.controller != "python" and method.los_observer is None


STRUCTURE = ("piece_ptr", "piece_start", "term_ptr", "term_kind", "term_first")  # what a block's lanes share


def _hashable(value):
    """``value`` (numbers, arrays, tuples of them) as a hashable key that is equal exactly when the values
    are: an array by its type, shape and bytes, a NaN as one key. The key of a block (:func:`block_key`) and
    the check that its runs share their problem (:func:`simulate_lanes`); a study's ~800 keys take milliseconds
    (the repr of the method's arrays took 13 % of a study's time)."""
    if isinstance(value, tuple):
        return tuple(_hashable(v) for v in value)
    if isinstance(value, np.ndarray):
        return (value.dtype.str, value.shape, value.tobytes())
    if isinstance(value, float) and value != value:
        return "nan"
    return value


def block_key(inp: EngineInputs) -> tuple:
    """What the runs of one block share: everything but the initial state, the vehicle, the schedule values
    and the gains (a hashable summary; :func:`simulate_lanes` checks the full equality)."""
    tab = inp.schedules
    shape = tuple(tuple(getattr(tab, f).tolist()) for f in STRUCTURE) + (tab.samples.shape,)
    return (inp.dt, inp.n_steps, inp.every, inp.n_window, inp.X0.shape, _hashable(method_shape(inp.method)), shape)


def simulate_lanes(inputs: list[EngineInputs], loop=None) -> list[EngineOutput]:
    """Run runs on lanes, WIDTH at a time (the last block padded with copies of its first run, whose results
    are dropped); they must share :func:`block_key` and pass :func:`unsupported`. Each run's result is the
    same whatever block it falls in. ``loop``: another :func:`build` of the loop (the bench's breakdown)."""
    if not inputs:
        return []
    first = inputs[0]
    key, problem = block_key(first), _hashable(first.problem._replace(plant=None))
    for inp in inputs:
        why = unsupported(inp)
        if why:
            raise ValueError(f"simulate_lanes: {why}")
        if block_key(inp) != key or _hashable(inp.problem._replace(plant=None)) != problem:
            raise ValueError("simulate_lanes: the runs of a block must share their laws, step, horizon and problem")
    out = []
    for start in range(0, len(inputs), WIDTH):
        block = inputs[start : start + WIDTH]
        out += _simulate_block(block + [block[0]] * (WIDTH - len(block)), loop or _lanes_loop)[: len(block)]
    return out


def _simulate_block(inputs: list[EngineInputs], loop) -> list[EngineOutput]:
    first = inputs[0]
    X0 = np.ascontiguousarray(np.stack([inp.X0 for inp in inputs], axis=1))
    P = np.ascontiguousarray(np.array([list(inp.problem.plant) for inp in inputs], dtype=float).T)
    G = np.ascontiguousarray(np.array([method_gains(inp.method) for inp in inputs], dtype=float).T)
    terms = LaneTerms(
        *(np.ascontiguousarray(np.stack([getattr(i.schedules, f) for i in inputs], axis=1)) for f in
          ("term_a", "term_omega", "term_phi", "samples"))
    )  # fmt: skip
    # the path's parameters without the waypoint table (an array in the loop would be reference-counted there)
    pr = first.problem._replace(path_prm=tuple(first.problem.path_prm[: paths.N_PATH_PRM]))
    T, XS, SIG, ACC, stored, status, t_fail = loop(
        X0, first.dt, first.n_steps, first.every, first.n_window, pr, P, G, first.schedules, terms,
        method_shape(first.method),
    )  # fmt: skip
    return [
        EngineOutput(T[l], XS[l], SIG[l], ACC[l], int(stored[l]), int(status[l]), float(t_fail[l]))
        for l in range(len(inputs))  # noqa: E741
    ]
