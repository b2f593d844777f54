"""A sampled run advanced one control period at a time, with the commands held over each period given from
outside (a learned policy, through :mod:`auvbench.gym`) instead of by the method's controller.

At each sample the engine measures the plant through the scenario's sensors and runs the method's guidance,
observer and controller exactly as in ``auvbench run`` (their states, the virtual target's speed and the
commands they would hold: :attr:`Stepper.reference`); :meth:`Stepper.step` then holds the commands it is given
over the next period, integrated by the same RK4 loop. Given the reference commands at every sample, a
stepped run is the run of ``auvbench run`` step for step (tests/unit/test_stepper.py).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from auvbench.config.method import Method
from auvbench.config.scenario import Scenario
from auvbench.core.errors import UsageError
from auvbench.sim import engine


class Sample(NamedTuple):
    """A run at a control sample: its step, time, augmented state and signals (the stored row), and its
    failure code (engine.FAIL_*, 0 for none) with the failure's text."""

    n: int
    t: float
    X: np.ndarray
    sig: np.ndarray
    status: int
    failure: str


class Stepper:
    """One run of ``scenario`` (sampled control: ``control.rate_hz``) under ``method``'s guidance, stepped one
    control period at a time. ``conditions``, ``run`` and ``plant_keys`` are a study draw's
    (:func:`auvbench.runs.runner.prepare`).
    """

    def __init__(
        self, scenario: Scenario, method: Method, conditions: dict | None = None, run: int = 0, plant_keys=None
    ):
        from auvbench.config import PLANT_DRAW_KEYS
        from auvbench.runs.runner import prepare

        if not scenario.control_every:
            raise UsageError(f"{scenario.name}: a stepped run needs sampled control (control.rate_hz)")
        inp = prepare(scenario, method, conditions, None, plant_keys or PLANT_DRAW_KEYS, run=run)
        self.every = inp.control_every
        self.inp = inp._replace(every=self.every)  # a stored row at every sample
        self.T = self.every * inp.dt
        self.sample: Sample | None = None
        self._ctx = None

    @property
    def done(self) -> bool:
        """Whether the run has failed or reached its duration."""
        return self.sample is not None and (self.sample.status != 0 or self.sample.n >= self.inp.n_steps)

    @property
    def reference(self) -> np.ndarray:
        """The commands the method's own controller would hold over the next period (rpm, delta_s, delta_r
        on a vehicle with actuators; X, M, N on an ideal one), a copy."""
        return self._ctx.hold.copy()

    def reset(self) -> Sample:
        """Back to t = 0: the run's initial state and its first sample taken."""
        self._ctx = engine.sampled_context(self.inp)
        self.sample = self._march(self.inp.X0, 0, 0, -1)
        return self.sample

    def step(self, commands) -> Sample:
        """Hold ``commands`` (3 values, the units of :attr:`reference`) over one control period (or what is left
        of the run) and take the sample at its end."""
        if self.sample is None:
            raise UsageError("reset() the run before stepping it")
        if self.done:
            raise UsageError("the run is over (failed or at its duration): reset() it")
        c = np.asarray(commands, dtype=float)
        if c.shape != (3,) or not np.isfinite(c).all():
            raise UsageError(f"expected 3 finite commands, got {np.asarray(commands).tolist()!r}")
        self._ctx.hold[:] = c
        n = self.sample.n
        self.sample = self._march(self.sample.X, n, min(n + self.every, self.inp.n_steps), n)
        return self.sample

    def _march(self, X, first: int, last: int, resume: int) -> Sample:
        out = engine.resume_sampled(
            self.inp._replace(X0=np.ascontiguousarray(X), first=first, n_steps=last), self._ctx._replace(resume=resume)
        )
        k = out.n_stored - 1
        status = int(out.status)
        return Sample(
            round(out.t[k] / self.inp.dt),
            float(out.t[k]),
            out.states[k].copy(),
            out.signals[k].copy(),
            status,
            engine.FAIL_REASONS.get(status, ""),
        )
