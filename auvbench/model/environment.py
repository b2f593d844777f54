"""Currents, disturbances and thrust schedules: piecewise-in-time sums of constant and sinusoidal terms.

Eqs (38)-(40) are such schedules: each channel is a list of pieces, piece k holding from its start time
until the next piece starts, and each piece is a sum of terms a, a sin(omega t + phi), a cos(omega t + phi).
Time t inside a term is absolute simulation time, as the paper writes it.

The engine evaluates a schedule at the time of an RK4 stage but picks the piece from the step's midpoint
(``t_piece``), so that a step that ends exactly on a switch time uses the piece it started in: no step
straddles a switch (docs/model.md §7; the scenario loader rejects a dt that does not divide the switch times).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from auvbench.core.jit import kernel

TERM_CONST = 0
TERM_SIN = 1
TERM_COS = 2
TERM_GM = 3
TERM_KINDS = {"const": TERM_CONST, "sin": TERM_SIN, "cos": TERM_COS, "gauss-markov": TERM_GM}

#: Channels of the schedule table, in engine order: earth-frame current (m/s), disturbances as
#: accelerations (eq. 4; m/s^2, rad/s^2), open-loop thrust (N, N m).
CHANNELS = tuple(
    "current.u current.v current.w disturbance.u disturbance.v disturbance.w disturbance.q disturbance.r "
    "thrust.X thrust.M thrust.N".split()
)
N_CHANNELS = len(CHANNELS)
CUR_U = CHANNELS.index("current.u")
CUR_V = CHANNELS.index("current.v")
CUR_W = CHANNELS.index("current.w")
DIST_U = CHANNELS.index("disturbance.u")
DIST_V = CHANNELS.index("disturbance.v")
DIST_W = CHANNELS.index("disturbance.w")
DIST_Q = CHANNELS.index("disturbance.q")
DIST_R = CHANNELS.index("disturbance.r")
THR_X = CHANNELS.index("thrust.X")
THR_M = CHANNELS.index("thrust.M")
THR_N = CHANNELS.index("thrust.N")


@dataclass(frozen=True)
class Term:
    """One term of a piece: kind 'const' (a), 'sin' (a sin(omega t + phi)), 'cos' (a cos(omega t + phi)), or
    'gauss-markov': a zero-mean first-order Gauss-Markov process of stationary std a, correlation time tau,
    clipped to +-bound, drawn from its seed on a grid of `step` seconds (see :func:`gauss_markov_series`)."""

    kind: str
    a: float
    omega: float = 0.0
    phi: float = 0.0
    tau: float = 0.0
    bound: float = math.inf
    seed: int = 0
    step: float = 0.1


@dataclass(frozen=True)
class Piece:
    """A schedule piece: the sum of its terms, from ``start`` [s] until the next piece starts."""

    start: float
    terms: tuple[Term, ...]


Schedule = tuple[Piece, ...]
ZERO: Schedule = (Piece(0.0, ()),)


def constant(value: float) -> Schedule:
    """A schedule holding one constant value for all time."""
    return (Piece(0.0, (Term("const", float(value)),)),)


def scaled(schedule: Schedule, factor: float) -> Schedule:
    """The schedule times ``factor`` (every term's amplitude and bound; a unit conversion)."""
    return tuple(
        Piece(p.start, tuple(replace(t, a=t.a * factor, bound=t.bound * abs(factor)) for t in p.terms))
        for p in schedule
    )


class ScheduleTable(NamedTuple):
    """All channels' schedules packed into flat arrays (the engine's form; build with :func:`pack`).

    Pieces of channel c are ``piece_ptr[c]:piece_ptr[c+1]``; terms of piece k are ``term_ptr[k]:term_ptr[k+1]``.
    """

    piece_ptr: np.ndarray  # int64 (n_channels + 1,)
    piece_start: np.ndarray  # float64 (n_pieces,)
    term_ptr: np.ndarray  # int64 (n_pieces + 1,)
    term_kind: np.ndarray  # int64 (n_terms,)
    term_a: np.ndarray  # float64 (n_terms,)
    term_omega: np.ndarray  # sinusoids: omega; Gauss-Markov: 1 / grid step
    term_phi: np.ndarray
    term_first: np.ndarray  # int64 (n_terms,): a Gauss-Markov term's first entry in samples
    samples: np.ndarray  # float64: unit-variance Gauss-Markov series, clipped (bound / a)


def gauss_markov_series(tau: float, bound_over_std: float, seed: int, step: float, duration: float) -> np.ndarray:
    """A unit-variance first-order Gauss-Markov (Ornstein-Uhlenbeck) series on a grid of `step` seconds.

    Exact discretisation, started in the stationary distribution: c_0 ~ N(0, 1),
    c_{k+1} = e^{-step/tau} c_k + sqrt(1 - e^{-2 step/tau}) xi_k, xi_k ~ N(0, 1) from default_rng(seed);
    then clipped to +-bound_over_std. It covers [0, duration] with one spare point for interpolation.
    """
    n = int(math.ceil(duration / step)) + 2
    rng = np.random.default_rng(seed)
    phi = math.exp(-step / tau)
    xi = rng.standard_normal(n)
    out = np.empty(n)
    out[0] = xi[0]
    scale = math.sqrt(1.0 - phi * phi)
    for k in range(1, n):
        out[k] = phi * out[k - 1] + scale * xi[k]
    return np.clip(out, -bound_over_std, bound_over_std)


def pack(channels: dict[str, Schedule], duration: float = 0.0) -> ScheduleTable:
    """Pack named channel schedules (missing channels are zero) into a :class:`ScheduleTable`.

    Gauss-Markov terms are sampled here, over [0, duration].
    """
    unknown = set(channels) - set(CHANNELS)
    if unknown:
        raise ValueError(f"unknown schedule channels {sorted(unknown)}")
    piece_ptr, starts, term_ptr = [0], [], [0]
    kinds, amps, omegas, phis, firsts, series = [], [], [], [], [], []
    n_samples = 0
    for name in CHANNELS:
        for piece in channels.get(name, ZERO):
            starts.append(piece.start)
            for term in piece.terms:
                kinds.append(TERM_KINDS[term.kind])
                amps.append(term.a)
                phis.append(term.phi)
                firsts.append(n_samples)
                if term.kind == "gauss-markov":
                    bound_over_std = term.bound / term.a if term.a else math.inf
                    s = gauss_markov_series(term.tau, bound_over_std, term.seed, term.step, duration)
                    series.append(s)
                    n_samples += s.shape[0]
                    omegas.append(1.0 / term.step)
                else:
                    omegas.append(term.omega)
            term_ptr.append(len(kinds))
        piece_ptr.append(len(starts))
    i64 = np.int64
    samples = np.concatenate(series) if series else np.zeros(1)
    return ScheduleTable(
        piece_ptr=np.array(piece_ptr, dtype=i64),
        piece_start=np.array(starts, dtype=float),
        term_ptr=np.array(term_ptr, dtype=i64),
        term_kind=np.array(kinds, dtype=i64),
        term_a=np.array(amps, dtype=float),
        term_omega=np.array(omegas, dtype=float),
        term_phi=np.array(phis, dtype=float),
        term_first=np.array(firsts, dtype=i64),
        samples=samples,
    )


@kernel
def select_pieces(tab: ScheduleTable, t_piece: float, piece) -> None:
    """Index of the piece in force at ``t_piece``, per channel, into ``piece`` (int64, N_CHANNELS)."""
    for channel in range(tab.piece_ptr.shape[0] - 1):
        first, last = tab.piece_ptr[channel], tab.piece_ptr[channel + 1]
        k = first
        for j in range(first + 1, last):
            if tab.piece_start[j] <= t_piece:
                k = j
        piece[channel] = k


@kernel
def term_value(kind: int, a: float, omega: float, phi: float, first: int, samples, t: float) -> float:
    """One term of a schedule at time t (eqs 38-40): a constant, a sinusoid, or a Gauss-Markov series
    interpolated linearly from its entry ``first`` of ``samples``."""
    if kind == TERM_CONST:
        return a
    if kind == TERM_SIN:
        return a * math.sin(omega * t + phi)
    if kind == TERM_COS:
        return a * math.cos(omega * t + phi)
    x = t * omega
    j = int(x)
    frac = x - j
    j += first
    return a * ((1.0 - frac) * samples[j] + frac * samples[j + 1])


@kernel
def evaluate_pieces(tab: ScheduleTable, piece, t: float, out) -> None:
    """Every channel at time t, each from its selected piece: the sum of the terms (eqs 38-40)."""
    for channel in range(piece.shape[0]):
        k = piece[channel]
        value = 0.0
        for i in range(tab.term_ptr[k], tab.term_ptr[k + 1]):
            kind, first = tab.term_kind[i], tab.term_first[i]
            value += term_value(kind, tab.term_a[i], tab.term_omega[i], tab.term_phi[i], first, tab.samples, t)
        out[channel] = value


@kernel
def schedule_values(tab: ScheduleTable, t: float, t_piece: float, out) -> None:
    """Every channel at time t, using the pieces in force at ``t_piece`` (eqs 38-40); out has N_CHANNELS.

    The environment depends on time only, so the engine evaluates it once per distinct stage time, and
    selects pieces only where one switches.
    """
    piece = np.zeros(N_CHANNELS, dtype=np.int64)
    select_pieces(tab, t_piece, piece)
    evaluate_pieces(tab, piece, t, out)


@kernel
def switch_between(tab: ScheduleTable, t_a: float, t_b: float) -> bool:
    """Whether any piece starts in (t_a, t_b]: the pieces in force at t_a and t_b differ somewhere."""
    for j in range(tab.piece_start.shape[0]):
        if t_a < tab.piece_start[j] <= t_b:
            return True
    return False


def schedule_value(tab: ScheduleTable, channel: int, t: float, t_piece: float) -> float:
    """One channel's value (a convenience over :func:`schedule_values`, for tests and plots)."""
    out = np.zeros(N_CHANNELS)
    schedule_values(tab, t, t_piece, out)
    return float(out[channel])


def term_channels(tab: ScheduleTable) -> np.ndarray:
    """The channel index of every term of a packed schedule table."""
    out = np.zeros(tab.term_a.shape[0], dtype=np.int64)
    for c in range(len(CHANNELS)):
        for k in range(tab.piece_ptr[c], tab.piece_ptr[c + 1]):
            out[tab.term_ptr[k] : tab.term_ptr[k + 1]] = c
    return out
