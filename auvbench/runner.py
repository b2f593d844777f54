"""From validated configurations to a finished run: the engine's inputs (for every caller), the run, its result.

:func:`prepare` is the one place that turns a scenario and a method (and, for studies, a run's random
conditions and a sweep point) into :class:`~auvbench.engine.EngineInputs`; :func:`simulate` runs them with
the built-in controllers or a user law; :func:`run` makes a :class:`~auvbench.results.RunResult` of it.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from auvbench import engine
from auvbench import environment as env
from auvbench._version import __version__
from auvbench.config import PLANT_DRAW_KEYS, Method, Scenario, config_hash
from auvbench.control import control_params
from auvbench.control.actuators import actuator_params
from auvbench.errors import PluginError
from auvbench.guidance import guidance_params
from auvbench.layout import N_STATES, PLANT_STATES, SIGNALS, STATES
from auvbench.metrics import A_N, METRIC_KEYS, from_accumulators
from auvbench.paths import FRAMES, PATH_TYPES, max_rates, path_tuple
from auvbench.results import RunResult
from auvbench.vehicle import make_vehicle, physical_problems, table1_of


def method_params(method: Method, vehicle) -> engine.MethodParams:
    """The engine record of a validated method; look-ahead distances are scaled by the vehicle length."""
    return engine.MethodParams(
        guidance=guidance_params(method.guidance, method.guidance_params, vehicle.L),
        control=control_params(method.controller, method.controller_params, method.sgn),
        actuators=actuator_params(method.thrust_limits, method.thrust_rates, method.actuator_time_constant),
        frame=FRAMES[method.frame],
    )


def build_problem(scenario: Scenario, plant=None) -> engine.Problem:
    """The engine form of a scenario (with another simulated vehicle if ``plant`` is given)."""
    ptype = PATH_TYPES[scenario.path_type]
    prm = path_tuple(scenario.path_type, scenario.path_params)
    cf_max, cu_max = max_rates(ptype.code, prm, *scenario.s_range)
    return engine.Problem(
        plant=scenario.plant if plant is None else plant,
        model=scenario.vehicle,
        path_kind=ptype.code,
        path_prm=prm,
        cf_max=float(cf_max),
        cu_max=float(cu_max),
        y_max=scenario.limits["cross_track"],
        z_max=scenario.limits["vertical"],
        theta_max=math.radians(scenario.limits["pitch_deg"]),
    )


def _perturbed_schedules(tab: env.ScheduleTable, conditions: dict[str, float], sweep: dict[str, float]):
    """A schedule table with a run's drawn factors (per channel) and a sweep point's (per group) applied."""
    chan = env.term_channels(tab)
    a, omega, phi = tab.term_a.copy(), tab.term_omega.copy(), tab.term_phi.copy()
    sinusoid = np.isin(tab.term_kind, [env.TERM_SIN, env.TERM_COS])  # frequency and phase apply to these only
    for name, value in conditions.items():
        group, what, key = name.split(".")
        if group in ("current", "disturbance"):
            sel = chan == env.CHANNELS.index(f"{group}.{what}")
            if key == "amplitude_scale":
                a[sel] *= value
            elif key == "omega_scale":
                omega[sel & sinusoid] *= value
            else:
                phi[sel & sinusoid] += value
    for name, value in sweep.items():
        if name in ("current.scale", "disturbance.scale", "current.omega_scale"):
            group = name.split(".")[0]
            sel = np.isin(chan, [i for i, c in enumerate(env.CHANNELS) if c.startswith(group + ".")])
            if name.endswith("omega_scale"):
                omega[sel & sinusoid] *= value
            else:
                a[sel] *= value
    return tab._replace(term_a=a, term_omega=omega, term_phi=phi)


class NonPhysicalPlant(Exception):
    """A run's drawn plant is not a physical vehicle (the study's checks at load make this rare)."""


def _perturbed_plant(scenario: Scenario, conditions: dict[str, float], sweep: dict[str, float], plant_keys):
    """The simulated vehicle with a run's drawn factors, then a sweep point's plant.scale, applied."""
    table = table1_of(scenario.plant)
    for name, value in conditions.items():
        if name.startswith("plant."):
            table[name.split(".")[1]] *= value
    if "plant.scale" in sweep:
        for key in plant_keys:
            table[key] *= sweep["plant.scale"]
    problems = physical_problems(table)
    if problems:
        raise NonPhysicalPlant(problems[0])
    return make_vehicle(**table)


def prepare(
    scenario: Scenario,
    method: Method,
    conditions: dict[str, float] | None = None,
    sweep: dict[str, float] | None = None,
    plant_keys=PLANT_DRAW_KEYS,
    store: bool = True,
) -> engine.EngineInputs:
    """The engine's inputs of one run.

    ``conditions`` are a study run's draws ({"current.u.amplitude_scale": 1.2, "plant.m.scale": 0.9,
    "initial.psi.offset": 0.1, ...}) and ``sweep`` a sweep point ({"current.scale": 1.5, ...}; plant.scale
    multiplies ``plant_keys``). With ``store`` False only the first and last rows are kept (studies).
    """
    tab = env.pack({**scenario.schedules, **method.thrust}, scenario.duration)
    plant = None
    if conditions is not None or sweep is not None:
        conditions, sweep = conditions or {}, sweep or {}
        tab = _perturbed_schedules(tab, conditions, sweep)
        plant = _perturbed_plant(scenario, conditions, sweep, plant_keys)
    pr = build_problem(scenario, plant)
    mp = method_params(method, scenario.vehicle)
    offsets = {n.split(".")[1]: v for n, v in (conditions or {}).items() if n.startswith("initial.")}
    X0 = np.zeros(N_STATES)
    for i, name in enumerate(PLANT_STATES):
        X0[i] = scenario.initial[name] + offsets.get(name, 0.0)
    engine.initialise(X0, pr, tab, mp)
    every = round(scenario.output_interval / scenario.dt) if store else scenario.n_steps
    n_window = round(scenario.window_start / scenario.dt)
    return engine.EngineInputs(X0, scenario.dt, scenario.n_steps, every, n_window, pr, tab, mp)


def simulate(method: Method, inp: engine.EngineInputs, vehicle) -> tuple[engine.EngineOutput, tuple[str, ...]]:
    """Run prepared inputs: the compiled engine for the built-in controllers, a user law's loop for a python
    controller. Returns the output and the names of the law's own states (stored after the engine's)."""
    if method.controller != "python":
        return engine.simulate(inp), ()
    from auvbench import external
    from auvbench.plugins import CompiledLaw, load_law

    c = method.controller_params
    law = None
    try:
        law = load_law(c["entry"], c["params"], vehicle, method.law_folder)
        if isinstance(law, CompiledLaw):
            return external.simulate_compiled(law, inp), tuple(law.state_names)
        return external.simulate_python(law, inp), tuple(getattr(law, "state_names", ()))
    except PluginError as exc:
        raise PluginError(f"{method.name} ({c['entry']}): {exc}") from None
    except (Exception, SystemExit) as exc:  # noqa: BLE001 - a compiled law that raised inside the loop
        if not isinstance(law, CompiledLaw):
            raise
        raise PluginError(f"{method.name} ({c['entry']}): the law raised {type(exc).__name__}: {exc}") from None


def outcome(out: engine.EngineOutput, missing=None) -> dict[str, Any]:
    """The metrics of a run (``missing`` for each one if it failed) and its failure record."""
    failed = out.status != engine.FAIL_NONE
    values = dict.fromkeys(METRIC_KEYS, missing) if failed else from_accumulators(out.acc)
    return {
        **values,
        "diverged": failed,
        "t_diverged": float(out.t_fail) if failed else (None if missing is None else math.nan),
        "failure": engine.FAIL_REASONS[out.status] or (None if missing is None else ""),
    }


def early_failure_hint(out: engine.EngineOutput, inp: engine.EngineInputs) -> str:
    """Why a run that failed in its first 1 % of steps may be the step's fault, not the vehicle's (or '')."""
    if out.status == engine.FAIL_NONE:
        return ""
    step = round(out.t_fail / inp.dt)
    if step > 0.01 * inp.n_steps:
        return ""
    return (
        f" (at step {step} of {inp.n_steps}, in the first 1 % of the run: the step dt = {inp.dt:g} s may be too large)"
    )


def run(scenario: Scenario, method: Method) -> RunResult:
    """Simulate one (scenario, method) pair with the fixed-step RK4 engine."""
    start = time.perf_counter()
    inp = prepare(scenario, method)
    out, law_names = simulate(method, inp, scenario.vehicle)
    wall = time.perf_counter() - start
    result = outcome(out)
    if result["failure"]:
        result["failure"] += early_failure_hint(out, inp)
    metrics = {
        "scenario": scenario.name,
        "method": method.name,
        **{k: result[k] for k in METRIC_KEYS},
        "diverged": result["diverged"],
        "t_diverged": result["t_diverged"],
        "failure": result["failure"],
        "window_start": scenario.window_start,
        "window_end": scenario.duration,
        "n_samples": int(out.acc[A_N]),
        "dt": scenario.dt,
        "frame": method.frame,
        "sgn": method.sgn,
        "config_hash": config_hash(scenario.resolved, method.resolved),
    }
    manifest = {
        "scenario": scenario.name,
        "method": method.name,
        "config_hash": metrics["config_hash"],
        "auvbench_version": __version__,
        "dt": scenario.dt,
        "n_steps": scenario.n_steps,
        "output_interval": scenario.output_interval,
        "wall_time_s": wall,
        "sources": {"scenario": scenario.source, "method": method.source},
        "scenario_config": scenario.resolved,
        "method_config": method.resolved,
    }
    n = out.n_stored
    return RunResult(
        scenario=scenario.name,
        method=method.name,
        t=out.t[:n],
        states=out.states[:n, :N_STATES],
        signals=out.signals[:n],
        metrics=metrics,
        manifest=manifest,
        state_names=STATES,
        signal_names=SIGNALS,
        law_names=law_names,
        law_states=out.states[:n, N_STATES:] if law_names else None,
    )
