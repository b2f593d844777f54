"""From validated configurations to a finished run: the engine's inputs (for every caller), the run, its result.

:func:`prepare` is the one place that turns a scenario and a method (and, for studies, a run's random
conditions and a sweep point) into :class:`~auvbench.sim.engine.EngineInputs`; :func:`simulate` runs them with
the built-in controllers or a user law; :func:`run` makes a :class:`~auvbench.runs.results.RunResult` of it.
"""

from __future__ import annotations

import functools
import math
import time
from typing import Any

import numpy as np

from auvbench._version import __version__
from auvbench.config import PLANT_DRAW_KEYS, Method, Scenario, config_hash
from auvbench.config.method import incompatibility
from auvbench.core.errors import ConfigError, PluginError
from auvbench.core.layout import (
    N_ALL_STATES,
    N_BASE_SIGNALS,
    N_CONTENDER_STATES,
    N_FIN_STATES,
    N_STATES,
    PLANT_STATES,
    SIGNALS,
    STATES,
    ix,
    sx,
)
from auvbench.core.metrics import (
    A_N,
    ACTUATOR_METRIC_KEYS,
    METRIC_KEYS,
    actuator_metrics,
    from_accumulators,
    target_times,
)
from auvbench.model import environment as env
from auvbench.model import sensors as nav
from auvbench.model.actuators import ACTUATIONS, FINS, NO_FINS, RHO, fins_model
from auvbench.model.actuators.forces import actuator_params
from auvbench.model.control import control_record
from auvbench.model.control.policy import ACTIVATIONS, PolicyParams, no_policy, policy_record
from auvbench.model.guidance import guidance_record
from auvbench.model.paths import FRAMES, PATH_TYPES, max_rates, path_tuple
from auvbench.model.plants import GRAVITY, NO_REMUS, PLANTS
from auvbench.model.plants.remus100 import remus_model
from auvbench.model.registry import FIN_CONTROLLERS, los_record
from auvbench.model.vehicle import make_vehicle, physical_problems, table1_of
from auvbench.runs.results import RunResult
from auvbench.sim import engine
from auvbench.sim.closed_loop import OBSERVER_INPUTS


def method_params(method: Method, vehicle) -> engine.MethodParams:
    """The engine record of a validated method; look-ahead distances are scaled by the vehicle length."""
    return engine.MethodParams(
        guidance=guidance_record(method.guidance, method.guidance_spec, vehicle.L),
        control=control_record(method.controller, method.controller_spec, method.sgn),
        actuators=actuator_params(method.thrust_limits, method.thrust_rates, method.actuator_time_constant),
        frame=FRAMES[method.frame],
        observer_input=OBSERVER_INPUTS[method.observer_input],
        direct=int(method.fins),
        los=los_record(method.los_observer),
        policy=no_policy(),
    )


def command_limits(scenario: Scenario, pr: engine.Problem) -> np.ndarray:
    """The commands a policy's (or the Gymnasium environment's) outputs of 1 stand for: the propeller's and
    fins' limits (rpm, rad) on a vehicle with actuators, else the ideal vehicle's ``actuator_limits`` (X, M, N)."""
    if pr.actuation == FINS:
        return np.array([pr.fins.max_rpm, pr.fins.max_s, pr.fins.max_r])
    limits = scenario.resolved["vehicle"].get("actuator_limits")
    if not limits:
        raise ConfigError(f"{scenario.name}: its ideal vehicle declares no actuator_limits to scale commands by")
    return np.array([limits["X"], limits["M"], limits["N"]], dtype=float)


def policy_params(method: Method, scenario: Scenario, pr: engine.Problem) -> PolicyParams:
    """The engine record of a method's policy network on a scenario (the placeholder for other methods)."""
    if method.policy is None:
        return no_policy()
    p = method.policy
    return policy_record(p.weights, p.sizes, ACTIVATIONS[p.activation], command_limits(scenario, pr))


def _key(value):
    """A hashable form of a path's parameters (lists of waypoints as tuples)."""
    if isinstance(value, dict):
        return tuple(sorted((k, _key(v)) for k, v in value.items()))
    if isinstance(value, (list, tuple, np.ndarray)):
        return tuple(_key(v) for v in value)
    return value


@functools.lru_cache(maxsize=64)
def _max_rates(path_type: str, params: tuple, s_range: tuple) -> tuple[float, float]:
    """:func:`auvbench.model.paths.max_rates` of a path, once per path (20001 samples; every run of a study
    shares its path)."""
    prm = path_tuple(path_type, {k: _plain(v) for k, v in params})
    return max_rates(PATH_TYPES[path_type].code, prm, *s_range)


def _plain(value):
    """The inverse of :func:`_key` for one parameter: tuples back to lists."""
    return [_plain(v) for v in value] if isinstance(value, tuple) else value


def build_problem(scenario: Scenario, plant=None, authority: float = 1.0) -> engine.Problem:
    """The engine form of a scenario (with another simulated vehicle if ``plant`` is given, and its fin areas
    times ``authority``)."""
    ptype = PATH_TYPES[scenario.path_type]
    prm = path_tuple(scenario.path_type, scenario.path_params)
    cf_max, cu_max = _max_rates(scenario.path_type, _key(scenario.path_params), tuple(scenario.s_range))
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
        actuation=ACTUATIONS[scenario.actuation],
        fins=NO_FINS if scenario.actuators is None else fins_model(scenario.actuators, authority),
        plant_kind=PLANTS[scenario.plant_model],
        remus=NO_REMUS if scenario.hull is None else remus_model(scenario.hull, RHO, GRAVITY),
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
    run: int = 0,
    initialise: bool = True,
) -> engine.EngineInputs:
    """The engine's inputs of one run.

    ``conditions`` are a study run's draws ({"current.u.amplitude_scale": 1.2, "plant.m.scale": 0.9,
    "initial.psi.offset": 0.1, ...}) and ``sweep`` a sweep point ({"current.scale": 1.5, ...}; plant.scale
    multiplies ``plant_keys``, actuators.scale the fin areas, sensors.scale every navigation error). With
    ``store`` False only the first and last rows are kept (studies). ``run`` (a study's run index) seeds the
    sensor errors with the scenario's seed. ``initialise`` False leaves the controller's initial states at
    zero instead of running the continuous loop for them (a compile of another loop that need not wait for
    that one: :func:`auvbench.api.warm_up_loop`).
    """
    why = incompatibility(scenario, method)
    if why:
        raise ConfigError(why)
    tab = env.pack({**scenario.schedules, **method.thrust}, scenario.duration)
    plant = None
    if conditions is not None or sweep is not None:
        conditions, sweep = conditions or {}, sweep or {}
        tab = _perturbed_schedules(tab, conditions, sweep)
        plant = _perturbed_plant(scenario, conditions, sweep, plant_keys)
    pr = build_problem(scenario, plant, (sweep or {}).get("actuators.scale", 1.0))
    mp = method_params(method, scenario.vehicle)._replace(policy=policy_params(method, scenario, pr))
    if sweep and "guidance.adaptation_scale" in sweep:
        k = sweep["guidance.adaptation_scale"]
        mp = mp._replace(guidance=mp.guidance._replace(k_alpha=k * mp.guidance.k_alpha, k_beta=k * mp.guidance.k_beta))
    offsets = {n.split(".")[1]: v for n, v in (conditions or {}).items() if n.startswith("initial.")}
    X0 = np.zeros(n_states(scenario, method))
    for i, name in enumerate(PLANT_STATES):
        X0[i] = scenario.initial[name] + offsets.get(name, 0.0)
    if scenario.plant_model != "table1":  # roll, where the plant has it
        X0[ix.phi] = scenario.initial.get("phi", 0.0) + offsets.get("phi", 0.0)
        X0[ix.p] = scenario.initial.get("p", 0.0) + offsets.get("p", 0.0)
    if initialise:
        engine.initialise(X0, pr, tab, mp, scenario.control_every * scenario.dt)
    every = round(scenario.output_interval / scenario.dt) if store else scenario.n_steps
    n_window = round(scenario.window_start / scenario.dt)
    inp = engine.EngineInputs(X0, scenario.dt, scenario.n_steps, every, n_window, pr, tab, mp)
    if not scenario.control_every:
        return inp
    return inp._replace(
        control_every=scenario.control_every,
        sensors=sensor_errors(scenario, run) * (sweep or {}).get("sensors.scale", 1.0),
    )


def n_states(scenario: Scenario, method: Method | None = None) -> int:
    """The width of a run's augmented state: the ideal-actuator layout, with the vehicle's actuators, or with
    those and roll (a 6-DOF plant); with the LOS observer's and the autopilots' states for a method using them."""
    if method is not None and (method.los_observer is not None or method.controller in FIN_CONTROLLERS):
        return N_CONTENDER_STATES
    if scenario.plant_model != "table1":
        return N_ALL_STATES
    return N_FIN_STATES if scenario.actuation == "vehicle" else N_STATES


def sensor_errors(scenario: Scenario, run: int = 0) -> np.ndarray:
    """The measurement errors of every control sample of one run (zeros without sensors)."""
    n_samples = scenario.n_steps // scenario.control_every + 1
    if not scenario.sensors:
        return np.zeros((n_samples, len(PLANT_STATES)))
    T = scenario.control_every * scenario.dt
    groups = {k: v for k, v in scenario.sensors.items() if k != "seed"}
    return nav.offsets(groups, n_samples, T, scenario.sensors.get("seed", 0), run)


def signal_columns(scenario: Scenario) -> list[int]:
    """The signals a run stores: every run's, then the actuators' (vehicle), then the measurements (sampled)."""
    cols = list(range(N_BASE_SIGNALS))
    if scenario.actuation == "vehicle":
        cols += list(range(sx.Y_tau, sx.sat_rudder + 1))
    if scenario.control_every:
        cols += list(range(sx.meas_x, sx.meas_x + len(PLANT_STATES)))
    if scenario.plant_model != "table1":
        cols += [sx.u, sx.v, sx.w, sx.K_tau]
    return cols


def simulate(method: Method, inp: engine.EngineInputs, vehicle) -> tuple[engine.EngineOutput, tuple[str, ...]]:
    """Run prepared inputs: the compiled engine for the built-in controllers, a user law's loop for a python
    controller. Returns the output and the names of the law's own states (stored after the engine's)."""
    if method.controller != "python":
        return engine.simulate(inp), ()
    from auvbench.model.plugins import CompiledLaw, load_law
    from auvbench.sim import external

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


def simulate_many(runs: list[tuple[Method, engine.EngineInputs, Any]], engine_name: str, min_runs: int = 1):
    """Several runs [(method, inputs, vehicle)] -> their outputs, in order, as :func:`simulate` gives them.

    With ``engine_name`` 'lanes' or 'auto', every run the lanes engine takes (:func:`auvbench.sim.lanes.unsupported`,
    a built-in controller) goes on lanes, grouped by :func:`auvbench.sim.lanes.block_key` (their gains, vehicles,
    start and schedule values may differ); a group of fewer than ``min_runs`` runs, and every other run, goes
    on the scalar engine. 'scalar': every run on the scalar engine. A run's result does not depend on the
    other runs: which engine runs it depends on the group it falls in, a lane's bits on nothing else (see
    auvbench.sim.lanes)."""
    from auvbench.sim import lanes

    groups: dict[tuple, list[int]] = {}
    if engine_name != "scalar":
        for k, (method, inp, _) in enumerate(runs):
            if lanes.method_supported(method) and not lanes.unsupported(inp):
                groups.setdefault(lanes.block_key(inp), []).append(k)
    on_lanes = {}
    for members in groups.values():
        if len(members) >= min_runs:
            on_lanes.update(zip(members, lanes.simulate_lanes([runs[k][1] for k in members]), strict=True))
    return [on_lanes[k] if k in on_lanes else simulate(*runs[k])[0] for k in range(len(runs))]


def outcome(out: engine.EngineOutput, missing=None, inp: engine.EngineInputs | None = None) -> dict[str, Any]:
    """The metrics of a run (``missing`` for each one if it failed) and its failure record; with the vehicle's
    actuators (``inp`` says so) also their saturation, travel and mean deflection."""
    failed = out.status != engine.FAIL_NONE
    values = dict.fromkeys(METRIC_KEYS, missing) if failed else from_accumulators(out.acc)
    if inp is not None and inp.problem.actuation == FINS:
        values.update(dict.fromkeys(ACTUATOR_METRIC_KEYS, missing) if failed else actuator_metrics(out.acc, inp.dt))
    if inp is not None:
        values.update(target_times(out.acc, inp.dt, inp.n_steps, failed))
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
    result = outcome(out, inp=inp)
    if result["failure"]:
        result["failure"] += early_failure_hint(out, inp)
    metrics = {
        "scenario": scenario.name,
        "method": method.name,
        **{k: result[k] for k in (*METRIC_KEYS, *ACTUATOR_METRIC_KEYS) if k in result},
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
        "label": method.label,  # what a report calls it (auvbench.config.labels)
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
    n, width, cols = out.n_stored, n_states(scenario, method), signal_columns(scenario)
    return RunResult(
        scenario=scenario.name,
        method=method.name,
        t=out.t[:n],
        states=out.states[:n, :width],
        signals=out.signals[:n][:, cols],
        metrics=metrics,
        manifest=manifest,
        state_names=STATES[:width],
        signal_names=tuple(SIGNALS[i] for i in cols),
        law_names=law_names,
        law_states=out.states[:n, width:] if law_names else None,
    )
