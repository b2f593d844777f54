"""Many sampled runs advanced one control period each in one compiled call: the step of the vector environment
(:mod:`auvbench.gym.vector`).

Each run is what :class:`auvbench.runs.stepper.Stepper` steps: its :class:`~auvbench.sim.engine.EngineInputs`
and its :class:`~auvbench.sim.closed_loop.Sampled` context, held in numba typed lists, so that one call marches
every run from its step ``n`` to ``last`` through the same compiled sampled loop as ``auvbench run``
(:func:`auvbench.sim.engine.resume_sampled`) and takes the observation of the sample at its end. A run marched
this way is the stepper's run bit for bit (tests/unit/test_gym_vector.py); the batch only removes the Python
between runs (the dispatch of two large tuples per run and step, most of a single environment's step).
"""

from __future__ import annotations

from auvbench.core import jit
from auvbench.core.layout import sx
from auvbench.sim.closed_loop import Sampled
from auvbench.sim.engine import SAMPLED, EngineInputs
from auvbench.sim.observe import observation


def march_all(inps, ctxs, X, n, last, resume, hold, limits, frame, obs, sig, status, t, reference) -> None:
    """For every run i but those with resume[i] < -1 (left as they are): hold ``hold[i]`` (unless resume[i] is
    -1: a run's first sample, which sets its own), march from step n[i] (state X[i]) to last[i] with the sample
    at step resume[i] taken already, and store its end's step, state, signals, status and time, its observation
    and the commands its method would hold next (``reference``), in place."""
    for i in range(len(inps)):
        if resume[i] < -1:
            continue
        inp, c = inps[i], ctxs[i]
        if resume[i] >= 0:
            for j in range(3):
                c.hold[j] = hold[i, j]
        run = EngineInputs(
            X[i].copy(), inp.dt, last[i], inp.every, inp.n_window, inp.problem, inp.schedules, inp.method,
            inp.control_every, inp.sensors, n[i],
        )  # fmt: skip
        out = SAMPLED(run, Sampled(c.method, c.every, c.T, c.sensors, c.hold, c.rates, c.y, resume[i]))
        k = out.n_stored - 1
        X[i, :] = out.states[k]
        sig[i, :] = out.signals[k]
        status[i], t[i] = out.status, out.t[k]
        n[i] = int(round(out.t[k] / inp.dt))
        for j in range(3):
            reference[i, j] = c.hold[j]
        observation(sig[i, sx.meas_x : sx.meas_x + 10], X[i], sig[i], inp.problem, frame, limits, obs[i])


MARCH_ALL = jit.compile_loop(march_all, cache=True)


def is_compiled() -> bool:
    """Whether :data:`MARCH_ALL` is in the on-disk cache (else its first call compiles it, 1-2 min)."""
    return not jit.ENABLED or any(jit.cache_dir().rglob("stepped.march_all-*.nbi"))


def typed_list(items: list):
    """``items`` as a numba typed list (interpreted: the list itself)."""
    if not jit.ENABLED:
        return list(items)
    from numba.typed import List

    out = List()
    for item in items:
        out.append(item)
    return out


__all__ = ["MARCH_ALL", "is_compiled", "march_all", "typed_list"]
