"""From validated configurations to a finished run: the engine's inputs, the run, and its result object."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from auvbench import engine
from auvbench import environment as env
from auvbench.config import Method, Scenario, config_hash
from auvbench.methods import MethodParams, method_params
from auvbench.metrics import METRIC_KEYS, from_accumulators
from auvbench.paths import PATH_TYPES, max_rates, path_tuple


def build_schedules(scenario: Scenario, method: Method) -> env.ScheduleTable:
    """Every schedule channel of a run: the scenario's, and the method's open-loop thrust, if any."""
    return env.pack({**scenario.schedules, **method.thrust}, scenario.duration)


def build_problem(scenario: Scenario, method: Method) -> engine.Problem:
    """The engine form of a scenario."""
    ptype = PATH_TYPES[scenario.path_type]
    prm = path_tuple(scenario.path_type, scenario.path_params)
    cf_max, cu_max = max_rates(ptype.code, prm, *scenario.s_range)
    return engine.Problem(
        plant=scenario.plant,
        model=scenario.vehicle,
        path_kind=ptype.code,
        path_prm=prm,
        cf_max=float(cf_max),
        cu_max=float(cu_max),
        y_max=scenario.limits["cross_track"],
        z_max=scenario.limits["vertical"],
        theta_max=math.radians(scenario.limits["pitch_deg"]),
    )


def initial_state(
    scenario: Scenario, pr: engine.Problem, tab: env.ScheduleTable, mp: MethodParams, offsets=None
) -> np.ndarray:
    """The augmented initial state: the scenario's plant state (plus any offsets by state name), s = 0,
    estimates 0, filters and NDO set."""
    X0 = np.zeros(engine.N_STATES)
    for i, name in enumerate(engine.STATES[:10]):
        X0[i] = scenario.initial[name] + (offsets or {}).get(name, 0.0)
    engine.initialise(X0, pr, tab, mp)
    return X0


@dataclass
class RunResult:
    """One finished (or failed) run: stored trajectory, metrics and provenance."""

    scenario: str
    method: str
    t: np.ndarray
    states: np.ndarray
    signals: np.ndarray
    metrics: dict[str, Any]
    manifest: dict[str, Any] = field(default_factory=dict)
    extra_names: tuple[str, ...] = ()  # a user law's own states (columns "law.<name>")
    extra: np.ndarray | None = None

    @property
    def failed(self) -> bool:
        return bool(self.metrics["diverged"])

    @property
    def columns(self) -> list[str]:
        """Column names of the stored trajectory: time, every state, then every signal."""
        return ["t", *engine.STATES, *engine.SIGNALS, *(f"law.{n}" for n in self.extra_names)]

    def table(self) -> np.ndarray:
        """The stored trajectory as one (rows, columns) array, in the order of :attr:`columns`."""
        parts = [self.t, self.states, self.signals] + ([self.extra] if self.extra_names else [])
        return np.column_stack(parts)

    def plot(self, kind: str = "errors"):
        """One figure of this run (a key of auvbench.figures.FIGURES) as a matplotlib Figure."""
        from auvbench.api import plot_result

        return plot_result(self, kind)

    def to_pandas(self):
        """The stored trajectory as a DataFrame with :attr:`columns`."""
        import pandas as pd

        return pd.DataFrame(self.table(), columns=self.columns)


def run(scenario: Scenario, method: Method) -> RunResult:
    """Simulate one (scenario, method) pair with the fixed-step RK4 engine."""
    start = time.perf_counter()
    pr = build_problem(scenario, method)
    tab = build_schedules(scenario, method)
    mp = method_params(method, scenario.vehicle)
    X0 = initial_state(scenario, pr, tab, mp)
    dt = scenario.dt
    n_steps = scenario.n_steps
    every = round(scenario.output_interval / dt)
    n_window = round(scenario.window_start / dt)
    T, XS, SIG, acc, stored, status, t_fail, extra = simulate_method(
        method, scenario.vehicle, X0, dt, n_steps, every, n_window, pr, tab, mp
    )
    wall = time.perf_counter() - start

    failed = status != engine.FAIL_NONE
    values = dict.fromkeys(METRIC_KEYS) if failed else from_accumulators(acc)
    metrics = {
        "scenario": scenario.name,
        "method": method.name,
        **values,
        "diverged": failed,
        "t_diverged": None if not failed else float(t_fail),
        "failure": engine.FAIL_REASONS[status] or None,
        "window_start": scenario.window_start,
        "window_end": scenario.duration,
        "n_samples": int(acc[0]),
        "dt": dt,
        "frame": method.frame,
        "sgn": method.sgn,
        "config_hash": config_hash(scenario.resolved, method.resolved),
    }
    from auvbench import __version__

    manifest = {
        "scenario": scenario.name,
        "method": method.name,
        "config_hash": metrics["config_hash"],
        "auvbench_version": __version__,
        "dt": dt,
        "n_steps": n_steps,
        "output_interval": scenario.output_interval,
        "wall_time_s": wall,
        "sources": {"scenario": scenario.source, "method": method.source},
        "scenario_config": scenario.resolved,
        "method_config": method.resolved,
    }
    names, Z = extra if extra is not None else ((), None)
    return RunResult(scenario.name, method.name, T[:stored], XS[:stored], SIG[:stored], metrics, manifest, names,
                     None if Z is None else Z[:stored])  # fmt: skip


def simulate_method(method: Method, vehicle, X0, dt, n_steps, every, n_window, pr, tab, mp):
    """engine.simulate for the built-in controllers; the interpreted loop of auvbench.external for a python law.

    Returns engine.simulate's tuple plus (law state names, their stored values) or None.
    """
    if method.controller == "python":
        from auvbench import external
        from auvbench.plugins import load_law

        c = method.controller_params
        from auvbench.plugins import CompiledLaw

        law = load_law(c["entry"], c["params"], vehicle)
        run_law = external.simulate_compiled if isinstance(law, CompiledLaw) else external.simulate
        return run_law(law, X0, dt, n_steps, every, n_window, pr, tab, mp)
    return (*engine.simulate(X0, dt, n_steps, every, n_window, pr, tab, mp), None)
