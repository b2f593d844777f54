"""Scenario and vehicle files: validated once, at load, into the plain values the engine is built from.

Validation has two layers: the pydantic schema (:mod:`auvbench.config.schema`), then what depends on the
registries or on several keys at once (path parameters per type, dt against the switch times).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from auvbench.config.files import check_name, locate, overridden, read_source
from auvbench.config.messages import did_you_mean, show, validate
from auvbench.config.schema import PieceSpec, PlantSpec, RemusVehicleFile, ScenarioFile, VehicleFile
from auvbench.core.errors import ConfigError
from auvbench.core.io import read_yaml
from auvbench.model.registry import PATH_TYPES

# The model modules load numba when first imported; they are imported only where a file is turned into model
# objects, so that reading descriptions (`auvbench list`) stays instant.
if TYPE_CHECKING:
    from auvbench.model import environment as env
    from auvbench.model.vehicle import Vehicle


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: everything the engine needs, in plain values."""

    name: str
    source: str
    description: str
    vehicle: Vehicle  # the controller's nominal model
    plant: Vehicle  # the simulated vehicle (differs from `vehicle` under model uncertainty)
    path_type: str
    path_params: dict[str, Any]  # the type's numbers; a waypoint path also has "points"
    s_range: tuple[float, float]
    schedules: dict[str, env.Schedule]
    initial: dict[str, float]
    duration: float
    dt: float
    output_interval: float
    window_start: float
    limits: dict[str, float]
    resolved: dict[str, Any]  # the fully resolved configuration, as recorded in the manifest
    actuation: str = "ideal"  # "ideal" or "vehicle" (its propeller and fins)
    actuators: dict[str, Any] | None = None  # the vehicle file's resolved `actuators:` (with "vehicle")
    control_rate: float | None = None  # Hz: sampled control; None: continuous
    sensors: dict[str, Any] | None = None  # the resolved `sensors:` section (with sampled control)
    plant_model: str = "table1"  # plants.PLANTS: the simulated vehicle's model
    hull: dict[str, Any] | None = None  # a 6-DOF plant's resolved `hull:` (remus100)

    @property
    def n_steps(self) -> int:
        return round(self.duration / self.dt)

    @property
    def control_every(self) -> int:
        """Steps per control period (0: continuous control)."""
        return 0 if self.control_rate is None else round(1.0 / (self.control_rate * self.dt))


def load_vehicle(ref: str) -> tuple[Vehicle, dict[str, Any]]:
    """A vehicle file (name or path) as the controllers' Vehicle and its resolved entries (with its
    `actuators:` section, if it declares one, under "actuators"). A ``model: remus100`` file's Vehicle is
    derived from its hull (auvbench.model.plants.nominal); its resolved entries hold the hull and that model."""
    from auvbench.model.vehicle import TABLE1_FIELDS, make_vehicle, physical_problems

    path = locate(ref, "vehicles", "vehicle")
    data = read_yaml(path)
    if isinstance(data, dict) and data.get("model") == "remus100":
        return _load_remus(data, path)
    spec = validate(VehicleFile, data, path.name)
    table = {k: getattr(spec, k) for k in TABLE1_FIELDS}
    problems = physical_problems(table)
    if problems:
        raise ConfigError(f"{path.name}: {problems[0]}")
    limits = spec.actuator_limits.model_dump() if spec.actuator_limits else None
    resolved = {"name": path.stem, **table, "actuator_limits": limits}
    if spec.actuators is not None:
        resolved["actuators"] = spec.actuators.model_dump()
    return make_vehicle(**table), resolved


def _load_remus(data: dict[str, Any], path: Path) -> tuple[Vehicle, dict[str, Any]]:
    from auvbench.model.actuators import RHO
    from auvbench.model.plants import GRAVITY
    from auvbench.model.plants.nominal import nominal_table1
    from auvbench.model.plants.remus100 import hull_problem, remus_model
    from auvbench.model.vehicle import make_vehicle

    spec = validate(RemusVehicleFile, data, path.name)
    hull = spec.hull.model_dump()
    problem = hull_problem(hull, RHO, GRAVITY)
    if problem:
        raise ConfigError(f"{path.name}: {problem}")
    table = nominal_table1(remus_model(hull, RHO, GRAVITY), spec.nominal.speed)
    bad = next((k for k, v in table.items() if not math.isfinite(v)), None)
    if bad is not None:
        raise ConfigError(f"{path.name}: nominal: the controllers' model entry {bad} is {table[bad]} (not finite)")
    limits = spec.actuator_limits.model_dump() if spec.actuator_limits else None
    resolved = {
        "name": path.stem,
        "model": "remus100",
        "hull": hull,
        "nominal": {"speed": spec.nominal.speed, **table},
        "actuator_limits": limits,
        "actuators": spec.actuators.model_dump(),
    }
    return make_vehicle(**table), resolved


# ---------------------------------------------------------------------------------------- schedules


def parse_schedule(pieces: list[PieceSpec], source: str, key: str) -> env.Schedule:
    """A validated schedule (its pieces start at 0 and in increasing order; each term takes its keys)."""
    from auvbench.model import environment as env

    if not pieces:
        raise ConfigError(f"{source}: {key}: expected at least one piece")
    if pieces[0].start != 0.0:
        raise ConfigError(f"{source}: {key}[0].start: the first piece must start at 0, got {pieces[0].start}")
    out = []
    for i, piece in enumerate(pieces):
        if i and piece.start <= pieces[i - 1].start:
            raise ConfigError(
                f"{source}: {key}[{i}].start: pieces must start in increasing order, got {piece.start} "
                f"after {pieces[i - 1].start}"
            )
        terms = []
        for j, t in enumerate(piece.terms):
            where = f"{source}: {key}[{i}].terms[{j}]"
            gm_keys = [k for k in ("tau", "bound", "seed", "step") if getattr(t, k) is not None]
            if t.kind == "const" and (t.omega is not None or t.phi is not None or gm_keys):
                raise ConfigError(f"{where}: a 'const' term takes only 'a'")
            if t.kind in ("sin", "cos"):
                if t.omega is None:
                    raise ConfigError(f"{where}.omega: missing required key")
                if gm_keys:
                    raise ConfigError(f"{where}.{gm_keys[0]}: only a 'gauss-markov' term takes it")
            if t.kind == "gauss-markov":
                if t.omega is not None or t.phi is not None:
                    raise ConfigError(f"{where}: a 'gauss-markov' term takes a, tau, bound, seed, step")
                if t.tau is None:
                    raise ConfigError(f"{where}.tau: missing required key")
                if t.a <= 0.0:
                    raise ConfigError(f"{where}.a: expected the process's standard deviation > 0, got {t.a}")
                bound = t.bound if t.bound is not None else math.inf
                terms.append(env.Term(t.kind, t.a, 0.0, 0.0, t.tau, bound, t.seed or 0, t.step or 0.1))
                continue
            terms.append(env.Term(t.kind, t.a, t.omega or 0.0, t.phi or 0.0))
        out.append(env.Piece(piece.start, tuple(terms)))
    return tuple(out)


def dump_schedule(sched: env.Schedule) -> list[dict[str, Any]]:
    """A schedule as the plain data of its resolved configuration (the manifest)."""

    def term(t):
        if t.kind == "gauss-markov":
            bound = None if math.isinf(t.bound) else t.bound
            return {"kind": t.kind, "a": t.a, "tau": t.tau, "bound": bound, "seed": t.seed, "step": t.step}
        return {"kind": t.kind, "a": t.a, "omega": t.omega, "phi": t.phi}

    return [{"start": p.start, "terms": [term(t) for t in p.terms]} for p in sched]


def is_multiple(value: float, step: float) -> bool:
    """Whether value is a positive whole multiple of step (to 1e-9 relative)."""
    k = round(value / step)
    return k >= 1 and abs(k * step - value) <= 1e-9 * max(1.0, abs(value))


# ---------------------------------------------------------------------------------------- scenarios


def _path(spec: ScenarioFile, source: str) -> tuple[dict[str, Any], tuple[float, float]]:
    """The resolved path parameters (the type's defaults, then the file's), checked by the path type."""

    ptype = PATH_TYPES.get(spec.path.type)
    if ptype is None:
        raise ConfigError(f"{source}: path.type: expected one of {', '.join(PATH_TYPES)}, got {show(spec.path.type)}")
    params: dict[str, Any] = dict(ptype.defaults)
    extra = dict(spec.path.model_extra or {})
    if ptype.takes_points:
        params["points"] = extra.pop("points", None)
    for key, value in extra.items():
        if key not in ptype.params:
            raise ConfigError(
                f"{source}: path.{key}: unknown key for a '{spec.path.type}' path{did_you_mean(key, ptype.params)}"
            )
        if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
            raise ConfigError(f"{source}: path.{key}: expected a number, got {show(value)}")
        params[key] = float(value)
    problem = ptype.check(params)
    if problem:
        raise ConfigError(f"{source}: {problem}")
    s0, s1 = spec.path.s_range
    if not s1 > s0:
        raise ConfigError(f"{source}: path.s_range: expected [start, end] with end > start, got [{s0}, {s1}]")
    return params, (s0, s1)


def _check_work(spec: ScenarioFile, schedules: dict, out_dt: float, source: str) -> None:
    """Steps, stored rows, Gauss-Markov points and memory of one run, each within its limit."""
    from auvbench.core import limits
    from auvbench.core.layout import N_SIGNALS, N_STATES

    steps = spec.duration / spec.dt
    limits.check("STEPS", steps, f"{source}: duration / dt")
    rows = steps / max(1.0, round(out_dt / spec.dt)) + 2
    limits.check("ROWS", rows, f"{source}: duration / output_interval")
    points = sum(
        spec.duration / t.step + 2 for s in schedules.values() for p in s for t in p.terms if t.kind == "gauss-markov"
    )
    limits.check("SCHEDULE_POINTS", points, f"{source}: duration / gauss-markov step")
    # stored rows as arrays, as CSV text (~17 characters a value) and the Gauss-Markov series
    memory = rows * (1 + N_STATES + N_SIGNALS) * (8 + 17) + points * 8
    limits.check("MEMORY_MB", memory / 1e6, f"{source}: the run")


def _check_times(spec: ScenarioFile, schedules: dict, source: str) -> float:
    """dt must divide the duration, every switch time and the window start; returns the output interval."""
    from auvbench.core import limits

    dt = spec.dt
    limits.check("STEPS", spec.duration / dt, f"{source}: duration / dt")
    if not is_multiple(spec.duration, dt):
        raise ConfigError(f"{source}: dt: expected a step that divides duration {spec.duration}, got {dt}")
    for name, sched in schedules.items():
        for i, piece in enumerate(sched):
            if piece.start > 0.0 and not is_multiple(piece.start, dt):
                raise ConfigError(
                    f"{source}: dt: expected a step that divides every switch time, but {name}[{i}].start "
                    f"= {piece.start} is not a multiple of {dt}"
                )
    out_dt = spec.output_interval if spec.output_interval is not None else default_output_interval(spec)
    if not is_multiple(out_dt, dt):
        raise ConfigError(f"{source}: output_interval: expected a multiple of dt = {dt}, got {out_dt}")
    if out_dt > spec.duration:
        raise ConfigError(f"{source}: output_interval: expected at most the duration ({spec.duration}), got {out_dt}")
    _check_work(spec, schedules, out_dt, source)
    start = spec.metrics.window_start
    if start >= spec.duration:
        raise ConfigError(
            f"{source}: metrics.window_start: expected a time before the end ({spec.duration}), got {start}"
        )
    if start > 0 and not is_multiple(start, dt):
        raise ConfigError(f"{source}: metrics.window_start: expected a multiple of dt = {dt}, got {start}")
    return out_dt


def load_scenario(ref, overrides: dict[str, Any] | None = None) -> Scenario:
    """Load and validate a scenario (bundled name, path, or a mapping), with optional `--set` overrides."""
    from auvbench.model.vehicle import table1_of

    data, source_name, path = read_source(ref, "", "scenario")
    check_name(path.stem, source_name, None if isinstance(ref, dict) else path)
    if isinstance(ref, dict):
        data.pop("name", None)  # a mapping may carry its name (the results folder); files take their stem
    data, source = overridden(data, overrides, source_name)
    spec: ScenarioFile = validate(ScenarioFile, data, source)
    vehicle, vehicle_resolved = load_vehicle(spec.vehicle)
    actuators = vehicle_resolved.pop("actuators", None)  # recorded only where a run uses them
    if spec.actuators == "vehicle":
        if actuators is None:
            raise ConfigError(f"{source}: actuators: 'vehicle' needs a vehicle file with an `actuators:` section")
        vehicle_resolved["actuators"] = actuators
    plant_model = vehicle_resolved.get("model", "table1")
    if plant_model != "table1":
        if spec.actuators != "vehicle":
            raise ConfigError(
                f"{source}: actuators: a {plant_model} vehicle has only its own propeller and fins: set "
                "`actuators: vehicle`"
            )
        if spec.plant.scale or spec.plant.set:
            raise ConfigError(f"{source}: plant: perturbations of the Table 1 entries apply to table1 vehicles only")
    plant = _perturbed(vehicle, spec.plant, source)
    initial = spec.initial.model_dump(exclude_defaults=True, include={"phi", "p"})  # roll: only where given
    initial = {**spec.initial.model_dump(exclude={"phi", "p"}), **initial}
    if plant_model == "table1" and ("phi" in initial or "p" in initial):
        key = "phi" if "phi" in initial else "p"
        raise ConfigError(f"{source}: initial.{key}: the {plant_model} plant has no roll (5-DOF); a 6-DOF vehicle has")
    params, (s0, s1) = _path(spec, source)
    if params.get("switch_radius", 0.0) > 0.0 and spec.control is None:
        raise ConfigError(f"{source}: path.switch_radius: the switch happens at a control sample: set control.rate_hz")
    schedules = {}
    for group in ("current", "disturbance"):
        for ch, pieces in getattr(spec, group):
            schedules[f"{group}.{ch}"] = parse_schedule(pieces, source, f"{group}.{ch}")
    out_dt = _check_times(spec, schedules, source)
    _check_sampling(spec, source)
    points = params.get("points")
    numbers = {k: v for k, v in params.items() if k != "points"}
    resolved = {
        "scenario": path.stem,
        "description": spec.description,
        "vehicle": vehicle_resolved,
        "plant": table1_of(plant),
        "path": {"type": spec.path.type, **numbers, **({"points": points} if points else {}), "s_range": [s0, s1]},
        "schedules": {k: dump_schedule(v) for k, v in schedules.items()},
        "initial": initial,
        "duration": spec.duration,
        "dt": spec.dt,
        "output_interval": out_dt,
        "metrics": {"window_start": spec.metrics.window_start},
        "limits": spec.limits.model_dump(),
    }
    if spec.actuators != "ideal":
        resolved["actuators"] = spec.actuators
    if spec.control is not None:
        resolved["control"] = spec.control.model_dump()
    if spec.sensors is not None:
        resolved["sensors"] = spec.sensors.model_dump(exclude_none=True)
    return Scenario(
        name=path.stem,
        source=str(path),
        description=spec.description,
        vehicle=vehicle,
        plant=plant,
        path_type=spec.path.type,
        path_params={**numbers, **({"points": points} if points else {})},
        s_range=(s0, s1),
        schedules=schedules,
        initial=initial,
        duration=spec.duration,
        dt=spec.dt,
        output_interval=out_dt,
        window_start=spec.metrics.window_start,
        limits=spec.limits.model_dump(),
        resolved=resolved,
        actuation=spec.actuators,
        actuators=actuators if spec.actuators == "vehicle" else None,
        control_rate=None if spec.control is None else spec.control.rate_hz,
        sensors=resolved.get("sensors"),
        plant_model=plant_model,
        hull=vehicle_resolved.get("hull"),
    )


def _check_sampling(spec: ScenarioFile, source: str) -> None:
    """A control rate must make a whole number of steps per period; sensors are read at the control samples."""
    if spec.control is not None:
        steps = 1.0 / (spec.control.rate_hz * spec.dt)
        if round(steps) < 1 or abs(steps - round(steps)) > 1e-9 * steps:
            raise ConfigError(
                f"{source}: control.rate_hz: expected a rate that divides 1/dt = {1.0 / spec.dt:g} Hz (a whole "
                f"number of steps per control period), got {spec.control.rate_hz:g}"
            )
    if spec.sensors is not None and spec.control is None:
        raise ConfigError(f"{source}: sensors: the measurements are taken at the control samples: set control.rate_hz")


def default_output_interval(spec: ScenarioFile) -> float:
    """Store about 3,000 rows per run whatever its length: the largest multiple of dt not above T/3000."""
    k = max(1, math.floor(spec.duration / 3000.0 / spec.dt + 1e-9))
    return k * spec.dt


def _perturbed(vehicle: Vehicle, spec: PlantSpec, source: str) -> Vehicle:
    from auvbench.model.vehicle import make_vehicle, physical_problems, table1_of

    table = table1_of(vehicle)
    for group, values in (("scale", spec.scale), ("set", spec.set)):
        for key, value in values.items():
            if key not in table:
                raise ConfigError(f"{source}: plant.{group}.{key}: not a Table 1 parameter{did_you_mean(key, table)}")
            table[key] = table[key] * value if group == "scale" else value
    problems = physical_problems(table)
    if problems:
        raise ConfigError(f"{source}: plant: the simulated vehicle is not physical: {problems[0]}")
    return make_vehicle(**table)
