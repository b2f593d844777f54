"""Study files: a scenario, its methods, and the per-run random conditions or the sweep grid."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from auvbench.config.files import check_name, locate
from auvbench.config.messages import did_you_mean, validate
from auvbench.config.method import Method, load_method
from auvbench.config.scenario import Scenario, load_scenario
from auvbench.config.schema import StudyFile
from auvbench.core.errors import ConfigError
from auvbench.core.io import read_yaml

#: Sweepable knobs of `auvbench sweep --param NAME=lo:hi:n` and a study's `sweep:` section.
SWEEP_PARAMS = {
    "current.scale": "multiplies every current amplitude",
    "current.omega_scale": "multiplies every current frequency",
    "disturbance.scale": "multiplies every disturbance amplitude",
    "plant.scale": "multiplies every drawn plant entry (hydrodynamics, mass, inertia) of the plant",
    "actuators.scale": "multiplies the fin areas of the vehicle's actuators (scenarios with `actuators: vehicle`)",
    "sensors.scale": "multiplies every navigation error: white noise, bias and drift (scenarios with `sensors:`)",
    "guidance.adaptation_scale": "multiplies the adaptation gains k_alpha, k_beta of an ALOS law (others: no effect)",
}

#: Table 1 entries a plant draw perturbs by default: hydrodynamic coefficients, mass and inertia.
PLANT_DRAW_KEYS = tuple(
    "m X_u Y_v Z_w M_q N_r X_udot Y_vdot Z_wdot M_qdot N_rdot X_uu Y_vv Z_ww M_qq N_rr I_yy I_zz".split()
)


@dataclass(frozen=True)
class Study:
    """A validated study: base scenario, methods, and the per-run random conditions."""

    name: str
    source: str
    description: str
    scenario: Scenario
    methods: tuple[Method, ...]
    reference: str
    runs: int
    seed: int
    chunk_size: int
    draws: dict[str, Any]  # the resolved `draws` section (plain data)
    sweep: dict[str, tuple[float, float, int]]
    resolved: dict[str, Any]
    objective: dict[str, Any] = field(default_factory=dict)


def parse_sweep(text: str, source: str = "--param") -> tuple[str, tuple[float, float, int]]:
    """`current.scale=0.5:2.0:7` -> ("current.scale", (0.5, 2.0, 7)), checked against SWEEP_PARAMS."""
    name, sep, rng = text.partition("=")
    parts = rng.split(":")
    if not sep or len(parts) != 3:
        raise ConfigError(f"{source} {text}: expected NAME=LO:HI:N, e.g. current.scale=0.5:2.0:7")
    _check_sweep_name(name, source)
    try:
        lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
    except ValueError:
        raise ConfigError(f"{source} {text}: expected numbers LO:HI and an integer N") from None
    if n < 2 or not (math.isfinite(lo) and math.isfinite(hi)):
        raise ConfigError(f"{source} {text}: expected finite LO, HI and N >= 2")
    return name, (lo, hi, n)


def _check_sweep_name(name: str, source: str) -> None:
    if name not in SWEEP_PARAMS:
        raise ConfigError(
            f"{source}: {name}: not a sweepable parameter{did_you_mean(name, SWEEP_PARAMS)}; "
            f"known: {', '.join(SWEEP_PARAMS)}"
        )


def distributions(draws: dict[str, Any]):
    """(path tuple, dotted name) of every distribution in a resolved draws section, in a fixed order."""
    for group in ("current", "disturbance"):
        for key in ("amplitude_scale", "omega_scale", "phase_offset"):
            if key in draws.get(group, {}):
                yield (group, key), f"{group}.{key}"
    if "plant" in draws:
        yield ("plant", "scale"), "plant.scale"
    for key in draws.get("initial", {}):
        yield ("initial", key), f"initial.{key}"


def _dig(d: dict[str, Any], keys: tuple[str, ...]) -> dict[str, Any]:
    for k in keys:
        d = d[k]
    return d


def _factor_range(dist: dict[str, list[float]]) -> tuple[float, float, str]:
    """The range a drawn factor can take (a normal one: mean +- 6 std) and how the message names it."""
    if "uniform" in dist:
        lo, hi = dist["uniform"]
        return lo, hi, "uniform"
    mean, std = dist["normal"]
    return mean - 6.0 * std, mean + 6.0 * std, "normal (mean +- 6 std)"


def plant_scale_range(draws: dict[str, Any], sweep: tuple[float, float] | None = None) -> tuple[float, float] | None:
    """The range of the factor a study can apply to a plant entry: its draw times its plant.scale sweep."""
    plant = draws.get("plant")
    lo, hi = _factor_range(plant["scale"])[:2] if plant else (1.0, 1.0)
    if sweep is not None:
        corners = [a * b for a in (lo, hi) for b in sweep]
        lo, hi = min(corners), max(corners)
    return (lo, hi) if plant or sweep is not None else None


def _check_plant_factors(scenario: Scenario, keys, low: float, high: float, where: str) -> None:
    from auvbench.model.vehicle import scaled_problems, table1_of

    problems = scaled_problems(table1_of(scenario.plant), keys, low, high)
    if problems:
        raise ConfigError(f"{where}: the plant would not be physical: {problems[0]}")


def check_draws(draws: dict[str, Any], scenario: Scenario, source: str) -> None:
    from auvbench.model import environment as env
    from auvbench.model.vehicle import TABLE1_FIELDS

    for group in ("current", "disturbance"):
        for i, ch in enumerate(draws.get(group, {}).get("channels") or []):
            if f"{group}.{ch}" not in env.CHANNELS:
                raise ConfigError(f"{source}: draws.{group}.channels[{i}]: unknown channel {ch!r}")
    for i, key in enumerate((draws.get("plant") or {}).get("keys") or []):
        if key not in TABLE1_FIELDS:
            raise ConfigError(f"{source}: draws.plant.keys[{i}]: not a Table 1 parameter: {key!r}")
    known = [
        *scenario.initial,
        *(k for k in ("phi", "p") if scenario.plant_model != "table1" and k not in scenario.initial),
    ]
    for key in draws.get("initial", {}):
        if key not in known:
            raise ConfigError(f"{source}: draws.initial.{key}: not an initial-state entry (known: {', '.join(known)})")
    for group, dist_key in distributions(draws):
        dist = _dig(draws, group)
        lo_hi = dist.get("uniform")
        if lo_hi is not None and not lo_hi[0] <= lo_hi[1]:
            raise ConfigError(f"{source}: draws.{dist_key}.uniform: expected [low, high] with low <= high")
        mean_std = dist.get("normal")
        if mean_std is not None and mean_std[1] < 0:
            raise ConfigError(f"{source}: draws.{dist_key}.normal: expected [mean, std] with std >= 0")
    if "plant" in draws and scenario.plant_model != "table1":
        raise ConfigError(
            f"{source}: draws.plant: perturbs the Table 1 entries, which a {scenario.plant_model} plant does not have"
        )
    if "plant" in draws:
        lo, hi, how = _factor_range(draws["plant"]["scale"])
        keys = draws["plant"].get("keys") or PLANT_DRAW_KEYS
        _check_plant_factors(scenario, keys, lo, hi, f"{source}: draws.plant.scale ({how})")


def check_grid(study: Study, grid: dict[str, tuple[float, float, int]], where: str) -> None:
    """A sweep grid within the limits (points, simulations) whose plant.scale keeps the plant physical."""
    import math as _math

    from auvbench.core import limits

    points = _math.prod(n for _, _, n in grid.values()) if grid else 1
    limits.check("SWEEP_POINTS", points, f"{where}: the sweep grid")
    limits.check("SIMULATIONS", points * study.runs * len(study.methods), f"{where}: the sweep")
    if "actuators.scale" in grid:
        if study.scenario.actuation != "vehicle":
            raise ConfigError(
                f"{where}: actuators.scale: the study's scenario has ideal actuators (set `actuators: "
                "vehicle` to sweep the fins' authority)"
            )
        lo, hi, _ = grid["actuators.scale"]
        if not min(lo, hi) > 0.0:
            raise ConfigError(f"{where}: actuators.scale: expected factors > 0, got {lo:g} to {hi:g}")
    if "sensors.scale" in grid:
        if not study.scenario.sensors:
            raise ConfigError(f"{where}: sensors.scale: the study's scenario has no `sensors:` to scale")
        lo, hi, _ = grid["sensors.scale"]
        if not min(lo, hi) >= 0.0:
            raise ConfigError(f"{where}: sensors.scale: expected factors >= 0, got {lo:g} to {hi:g}")
    if "guidance.adaptation_scale" in grid:
        lo, hi, _ = grid["guidance.adaptation_scale"]
        if not min(lo, hi) > 0.0:
            raise ConfigError(f"{where}: guidance.adaptation_scale: expected factors > 0, got {lo:g} to {hi:g}")
        if not any(m.guidance == "alos" for m in study.methods):
            raise ConfigError(f"{where}: guidance.adaptation_scale: no method of the study has an ALOS law to scale")
    if "plant.scale" in grid and study.scenario.plant_model != "table1":
        raise ConfigError(
            f"{where}: plant.scale: the study's {study.scenario.plant_model} plant has no Table 1 entries"
        )
    if "plant.scale" in grid:
        lo, hi, _ = grid["plant.scale"]
        rng = plant_scale_range(study.draws, (lo, hi))
        keys = (study.draws.get("plant") or {}).get("keys") or PLANT_DRAW_KEYS
        _check_plant_factors(study.scenario, keys, rng[0], rng[1], f"{where}: plant.scale")


def load_study(ref: str, runs: int | None = None, seed: int | None = None) -> Study:
    """Load and validate a study file (bundled name in scenarios/studies/ or a path)."""
    from auvbench.core.metrics import METRIC_KEYS

    path = locate(ref, "studies", "study")
    source = path.name
    check_name(path.stem, source, path)
    spec: StudyFile = validate(StudyFile, read_yaml(path), source)
    try:
        scenario = load_scenario(spec.scenario)
        methods = tuple(load_method(m) for m in spec.methods)
    except ConfigError as exc:
        raise ConfigError(f"{source}: {exc}") from None
    from auvbench.config.method import incompatibility

    for m in methods:
        why = incompatibility(scenario, m)
        if why:
            raise ConfigError(f"{source}: {why}")
    names = [m.name for m in methods]
    if len(set(names)) != len(names):
        raise ConfigError(f"{source}: methods: a method is listed twice")
    if spec.reference not in names:
        raise ConfigError(
            f"{source}: reference: expected one of the study's methods ({', '.join(names)}), got {spec.reference!r}"
        )
    draws = spec.draws.model_dump(exclude_none=True)
    check_draws(draws, scenario, source)
    sweep = {}
    for name, (lo, hi, n) in spec.sweep.items():
        _check_sweep_name(name, f"{source}: sweep")
        if n != int(n) or n < 2:
            raise ConfigError(f"{source}: sweep.{name}: expected [low, high, n] with an integer n >= 2")
        sweep[name] = (lo, hi, int(n))
    runs = spec.runs if runs is None else runs
    seed = spec.seed if seed is None else seed
    from auvbench.core import limits

    limits.check("RUNS", runs, f"{source}: runs (or --n)")
    limits.check("SIMULATIONS", runs * len(methods), f"{source}: runs x methods")
    resolved = {
        "study": path.stem,
        "description": spec.description,
        "scenario": scenario.resolved,
        "methods": [m.resolved for m in methods],
        "reference": spec.reference,
        "runs": runs,
        "seed": seed,
        "chunk_size": spec.chunk_size,
        "draws": draws,
        "sweep": {k: list(v) for k, v in sweep.items()},
        "objective": spec.objective.model_dump(),
    }
    for i, metric in enumerate(spec.objective.metrics):
        if metric not in METRIC_KEYS:
            raise ConfigError(
                f"{source}: objective.metrics[{i}]: expected one of {', '.join(METRIC_KEYS)}, got {metric!r}"
            )
    return Study(
        name=path.stem,
        source=str(path),
        description=spec.description,
        scenario=scenario,
        methods=methods,
        reference=spec.reference,
        runs=runs,
        seed=seed,
        chunk_size=spec.chunk_size,
        draws=draws,
        sweep=sweep,
        resolved=resolved,
        objective=spec.objective.model_dump(),
    )
