"""User laws (auvbench.model.plugins) in the engine's one fixed-step loop: the stages that call them.

Each stage calls the compiled closed loop twice: first for the signals (errors, guidance, filters — none of
which depend on the inputs), then, with the law's inputs in the open-loop thrust channels, for the state
derivative. The law's own states are appended to the augmented state and integrated by the same RK4
tableau; metrics, failure checks and storage are the engine's.

- A plain Python law runs in the loop interpreted (:func:`python_law_stage`, calling the compiled kernels).
- A :class:`~auvbench.model.plugins.CompiledLaw` runs in a compiled copy of the loop (:func:`compiled_law_stage`),
  specialised for its function on first use in a process (so not cached on disk); the closed loop it calls
  is compiled once, on its own, and cached on disk.
"""

from __future__ import annotations

import math
import types
from typing import Any, NamedTuple

import numpy as np

from auvbench.core import jit
from auvbench.core.errors import PluginError
from auvbench.core.jit import kernel
from auvbench.core.layout import PLANT_STATES, SIGNALS
from auvbench.model import environment as env
from auvbench.sim import engine

N_PLANT = len(PLANT_STATES)


class PythonLaw(NamedTuple):
    """The context of an interpreted law's stages: the law, the method record and scratch arrays."""

    law: Any
    method: engine.MethodParams
    n_engine: int  # the engine's states (the law's follow them)
    n_law: int
    E: np.ndarray  # the environment with the law's inputs in the thrust channels


def python_law_stage(t, X, E, dX, sig, pr, ctx: PythonLaw) -> None:
    """One stage of a plain Python law: signals, the law's inputs and state rates, then the plant."""
    Eu, n = ctx.E, ctx.n_engine
    Eu[:] = E
    Eu[env.THR_X] = Eu[env.THR_M] = Eu[env.THR_N] = 0.0
    x = X[:n]
    engine.closed_loop(x, Eu, dX[:n], sig, pr, ctx.method)
    signals = dict(zip(SIGNALS, sig.tolist(), strict=True))
    try:
        out = ctx.law(t, x[:N_PLANT].copy(), signals, X[n:].copy())
    except (Exception, SystemExit) as exc:  # noqa: BLE001 - the user's code: reported in one line with the time
        raise PluginError(f"the law raised {type(exc).__name__}: {exc} (at t = {t:.3f} s)") from None
    try:
        Xt, Mt, Nt, dz = out
    except (TypeError, ValueError):
        raise PluginError("the law must return (X, M, N, dz)") from None
    Eu[env.THR_X], Eu[env.THR_M], Eu[env.THR_N] = _number(Xt, "X", t), _number(Mt, "M", t), _number(Nt, "N", t)
    engine.closed_loop(x, Eu, dX[:n], sig, pr, ctx.method)
    try:
        dz = np.asarray(dz, dtype=float).reshape(-1)
    except (TypeError, ValueError, OverflowError):
        raise PluginError(f"the law returned a non-number among its state derivatives (at t = {t:.3f} s)") from None
    if dz.shape[0] != ctx.n_law:
        raise PluginError(f"the law returned {dz.shape[0]} state derivatives for {ctx.n_law} states")
    if not np.all(np.isfinite(dz)):
        raise PluginError(f"the law returned a non-finite state derivative: {dz.tolist()} (at t = {t:.3f} s)")
    dX[n:] = dz


def _number(value, name: str, t: float) -> float:
    try:
        v = float(value)
    except OverflowError:
        raise PluginError(f"the law returned {name} too large for a float (at t = {t:.3f} s)") from None
    except (TypeError, ValueError):
        raise PluginError(f"the law returned a non-number for {name}: {str(value)[:60]!r} (at t = {t:.3f} s)") from None
    if not math.isfinite(v):
        raise PluginError(f"the law returned a non-finite {name}: {v} (at t = {t:.3f} s)")
    return v


_python_loop = engine.specialise(python_law_stage, "simulate_python_law", compiled=False)


def initial_law_state(law, X0, inp: engine.EngineInputs) -> np.ndarray:
    """The augmented initial state of a Python law: X0, then its states' values from law.initial_state."""
    E = np.zeros(env.N_CHANNELS)
    piece = np.zeros(env.N_CHANNELS, dtype=np.int64)
    env.select_pieces(inp.schedules, 0.5 * inp.dt, piece)
    env.evaluate_pieces(inp.schedules, piece, 0.0, E)
    sig = np.zeros(len(SIGNALS))
    n = X0.shape[0]
    engine.closed_loop(X0, E, np.zeros(n), sig, inp.problem, inp.method)
    names = tuple(getattr(law, "state_names", ()))
    try:
        z0 = getattr(law, "initial_state", lambda s: [])(dict(zip(SIGNALS, sig.tolist(), strict=True)))
        z0 = np.asarray(z0, dtype=float).reshape(-1)
    except (Exception, SystemExit) as exc:  # noqa: BLE001 - the user's code, in one line
        raise PluginError(f"law.initial_state failed: {type(exc).__name__}: {exc}") from None
    Xa = np.concatenate([X0, z0])
    if Xa.shape[0] != n + len(names):
        raise PluginError(f"law.initial_state gave {Xa.shape[0] - n} values for {len(names)} states")
    return Xa


def simulate_python(law, inp: engine.EngineInputs) -> engine.EngineOutput:
    """Run a plain Python law (interpreted loop around the compiled closed loop)."""
    n_law = len(tuple(getattr(law, "state_names", ())))
    Xa = initial_law_state(law, inp.X0, inp)
    ctx = PythonLaw(law, inp.method, inp.X0.shape[0], n_law, np.zeros(env.N_CHANNELS))
    return _python_loop(inp._replace(X0=Xa), ctx)


# ------------------------------------------------------------------------------------ the compiled contract


class CompiledContext(NamedTuple):
    """The context of a compiled law's stages: its numba function and parameters, and scratch arrays."""

    method: engine.MethodParams
    n_engine: int  # the engine's states (the law's follow them)
    fn: Any
    p: np.ndarray
    E: np.ndarray
    out: np.ndarray  # X, M, N, then the law's state rates


def _called_closed_loop():
    """engine.closed_loop compiled as a function of its own (not inlined; cached on disk): the compiled law's
    stage calls it twice, and inlining the whole closed loop twice into a loop that is compiled per law made
    that compile take ~2 minutes and ~2.4 GB per process (measured)."""
    if not jit.ENABLED:
        return engine.closed_loop
    py = engine.closed_loop.py_func
    fn = types.FunctionType(py.__code__, py.__globals__, "closed_loop_called")
    fn.__qualname__ = "closed_loop_called"  # its own name in numba's on-disk cache
    return jit.compile_loop(fn, cache=True)


closed_loop_called = _called_closed_loop()


@kernel
def compiled_law_stage(t, X, E, dX, sig, pr, ctx: CompiledContext) -> None:
    """One stage of a law under the compiled contract: signals, ``fn(t, x, sig, z, p, out)``, then the plant."""
    Eu, out, n = ctx.E, ctx.out, ctx.n_engine
    Eu[:] = E
    Eu[env.THR_X] = 0.0
    Eu[env.THR_M] = 0.0
    Eu[env.THR_N] = 0.0
    closed_loop_called(X[:n], Eu, dX[:n], sig, pr, ctx.method)
    ctx.fn(t, X[:n], sig, X[n:], ctx.p, out)
    Eu[env.THR_X] = out[0]
    Eu[env.THR_M] = out[1]
    Eu[env.THR_N] = out[2]
    closed_loop_called(X[:n], Eu, dX[:n], sig, pr, ctx.method)
    dX[n:] = out[3:]


_compiled_loop = None


def simulate_compiled(law, inp: engine.EngineInputs) -> engine.EngineOutput:
    """Run a law that follows the compiled contract (auvbench.model.plugins.CompiledLaw) in the compiled loop."""
    global _compiled_loop
    if _compiled_loop is None:  # built on first use: importing this module compiles nothing
        _compiled_loop = engine.specialise(compiled_law_stage, "simulate_compiled_law", counted=True)
    z0 = np.asarray(law.initial_state, dtype=float).reshape(-1)
    p = np.asarray(law.params, dtype=float).reshape(-1)
    ctx = CompiledContext(inp.method, inp.X0.shape[0], law.fn, p, np.zeros(env.N_CHANNELS), np.zeros(3 + z0.shape[0]))
    return _compiled_loop(inp._replace(X0=np.concatenate([inp.X0, z0])), ctx)
