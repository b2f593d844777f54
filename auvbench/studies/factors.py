"""What breaks which method: a realistic scenario's realism factors switched on one at a time (issue 24).

A realistic scenario changes three things from the paper's setting (docs/findings.md, "Does the ranking survive a real
vehicle?"): the vehicle's propeller and fins (**A**ctuators), the controller sampled at ``control.rate_hz``
(**S**ampling) and the **N**avigation errors of ``sensors:``. :func:`configurations` lists the runs that
attribute a result to them: the ideal case, each factor alone, each pair, all three (the scenario as it is);
within the actuators, each of their three departures from the controllers' model changed alone (the limits
doubled: +-30 deg, twice the rate limit and the rpm; the lags: servo and rpm time constants of one step and no
rate limit; the side forces: the fins' sway and heave forces, which the controllers' model omits, left out so
that the fins apply their moments only); and the actuators with sampling at other rates.

Choices, stated where the issue was silent:

- the limits are doubled, not removed: the fins' lift is linear in the deflection with no stall in this model,
  so unbounded deflections are no physical vehicle (every method then fails within 7 s on realistic-case2, on
  deflections of radians at start-up);
- navigation errors are taken at the control samples, so "navigation alone" samples the controller at every
  integration step (rate 1/dt, the nearest to continuous control this engine has), with the scenario's errors;
- a vehicle that has only its own fins (REMUS 100: a 6-DOF plant cannot take ideal forces) keeps them in every
  configuration: its ideal case is "fins, continuous, no errors" and the actuators are not a factor.

:func:`run_factors` runs every configuration for every method and returns one row each; :func:`write_factors`
writes them (factors.csv, factors.md, factors.json) under ``<out>/factors/<scenario>/``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from auvbench.config import Method, Scenario, load_scenario
from auvbench.core.errors import ConfigError
from auvbench.core.io import atomic_write_text, canonical_hash, write_json
from auvbench.runs import runner

#: The other sampling rates run with the actuators (besides the scenario's own), Hz.
RATES = (50.0, 100.0)


@dataclass(frozen=True)
class Configuration:
    """One run of the attribution: which factors are on, a fin change, and the control rate."""

    name: str
    actuators: bool
    sampling: bool
    navigation: bool
    fins: str = ""  # "", "limits x 2", "no lags" or "no side forces"
    rate: float | None = None  # Hz with sampling (None: the scenario's)
    group: str = field(default="factors", compare=False)  # factors | fins | rates


def realism_of(scenario: Scenario) -> tuple[bool, bool, bool]:
    """Which factors a scenario has: (its own actuators, sampled control, navigation errors)."""
    return scenario.actuation == "vehicle", scenario.control_rate is not None, bool(scenario.sensors)


def configurations(scenario: Scenario, rates=RATES) -> list[Configuration]:
    """The attribution's runs for a realistic scenario (module docstring), in the order of its table."""
    has_a, has_s, has_n = realism_of(scenario)
    if not (has_a and has_s and has_n):
        missing = [
            n for n, h in (("actuators: vehicle", has_a), ("control.rate_hz", has_s), ("sensors", has_n)) if not h
        ]
        raise ConfigError(
            f"{scenario.source}: factors: the scenario needs all three realism factors to switch; it lacks "
            f"{', '.join(missing)}"
        )
    fixed = scenario.plant_model != "table1"  # the plant has only its own fins: they stay on
    out = []
    for a in (False, True):
        for s in (False, True):
            for n in (False, True):
                if fixed and not a:
                    continue
                on = [name for name, f in (("actuators", a and not fixed), ("sampling", s), ("navigation", n)) if f]
                on = [f"sampling ({scenario.control_rate:g} Hz)" if x == "sampling" else x for x in on]
                out.append(Configuration(" + ".join(on) or ("fins" if fixed else "ideal"), a, s, n))
    out.sort(key=lambda c: (c.actuators + c.sampling + c.navigation, not c.actuators, not c.sampling))
    fins = "fins" if fixed else "actuators"
    for fin in ("limits x 2", "no lags", "no side forces"):
        out.append(Configuration(f"{fins}, {fin}", True, False, False, fin, group="fins"))
    for rate in (r for r in rates if r != scenario.control_rate):
        out.append(Configuration(f"{fins} + sampling at {rate:g} Hz", True, True, False, rate=rate, group="rates"))
    return out


def variant(scenario: Scenario, conf: Configuration) -> Scenario:
    """The scenario with the configuration's factors: its own file, with the factors that are off removed."""
    overrides: dict[str, Any] = {}
    if not conf.actuators and scenario.plant_model == "table1":
        overrides["actuators"] = "ideal"
    if conf.sampling:
        overrides["control"] = {"rate_hz": conf.rate or scenario.control_rate}
    elif conf.navigation:
        overrides["control"] = {"rate_hz": 1.0 / scenario.dt}  # the errors are taken at the samples: every step
    else:
        overrides["control"] = None
    if not conf.navigation:
        overrides["sensors"] = None
    return load_scenario(scenario.source, overrides)


def changed_fins(fins, change: str, dt: float):
    """The vehicle's fins with one departure from the controllers' model changed (module docstring)."""
    if change == "limits x 2":
        return fins._replace(
            max_s=2 * fins.max_s, max_r=2 * fins.max_r, rate_s=2 * fins.rate_s, rate_r=2 * fins.rate_r,
            max_rpm=2 * fins.max_rpm,
        )  # fmt: skip
    if change == "no lags":  # a time constant of one step: RK4 is stable there (h/T = 1 < 2.78)
        return fins._replace(t_s=dt, t_r=dt, t_prop=dt, rate_s=math.inf, rate_r=math.inf)
    if change == "no side forces":
        return fins._replace(side=0.0)
    return fins


def run_one(scenario: Scenario, sc: Scenario, method: Method, conf: Configuration) -> dict[str, Any]:
    """One configuration of one method on ``sc``, the scenario's :func:`variant` for it: its failure record,
    errors and saturation."""
    inp = runner.prepare(sc, method, store=False)
    if conf.fins:
        inp = inp._replace(problem=inp.problem._replace(fins=changed_fins(inp.problem.fins, conf.fins, sc.dt)))
    out, _ = runner.simulate(method, inp, sc.vehicle)
    rec = runner.outcome(out, inp=inp)
    keys = ("y_e_rmse", "z_e_rmse", "sat_stern", "sat_rudder", "sat_prop")
    return {
        "scenario": scenario.name,
        "configuration": conf.name,
        "group": conf.group,
        "method": method.name,
        "failed": bool(rec["diverged"]),
        "t_failed": rec["t_diverged"],
        "failure": rec["failure"],
        **{k: rec.get(k) for k in keys},
    }


def run_factors(scenario: Scenario, methods: list[Method], jobs: int = 1, progress=None) -> list[dict[str, Any]]:
    """Every configuration (in table order) for every method, on ``jobs`` threads (the compiled engine runs
    without the GIL); ``progress()`` is called after each run."""
    from auvbench.studies.batch import map_ordered

    variants = [(conf, variant(scenario, conf)) for conf in configurations(scenario)]  # each file read once
    items = [(conf, sc, method) for conf, sc in variants for method in methods]

    def one(item):
        conf, sc, method = item
        row = run_one(scenario, sc, method, conf)
        if progress is not None:
            progress()
        return row

    return map_ordered(one, items, jobs, processes=False)


def cell(row: dict[str, Any]) -> str:
    """A table cell: 'fails at 24.4 s (pitch)' or 'y_e / z_e RMSE m; stern / rudder saturated'."""
    if row["failed"]:
        return f"fails at {row['t_failed']:.1f} s"
    text = f"{row['y_e_rmse']:.3f} / {row['z_e_rmse']:.3f}"
    if row.get("sat_stern") is not None:
        text += f" ({row['sat_stern']:.0%} / {row['sat_rudder']:.0%})"
    return text


def factors_table(rows: list[dict[str, Any]]):
    """Configurations by methods, each cell from :func:`cell`."""
    import pandas as pd

    from auvbench.config.labels import method_label

    confs = list(dict.fromkeys(r["configuration"] for r in rows))
    methods = list(dict.fromkeys(r["method"] for r in rows))
    by = {(r["configuration"], r["method"]): r for r in rows}
    data = [{"configuration": c, **{method_label(m): cell(by[c, m]) for m in methods}} for c in confs]
    return pd.DataFrame(data)


def write_factors(out: Path, scenario: Scenario, rows: list[dict[str, Any]]) -> Path:
    """factors.csv (every row), factors.json (with the hash of the resolved scenario) and factors.md under
    <out>/factors/<scenario>/; returns the folder."""
    import pandas as pd

    folder = Path(out) / "factors" / scenario.name
    folder.mkdir(parents=True, exist_ok=True)
    atomic_write_text(folder / "factors.csv", pd.DataFrame(rows).to_csv(index=False))
    doc = {"scenario": scenario.name, "scenario_hash": canonical_hash(scenario.resolved), "rows": rows}
    write_json(folder / "factors.json", doc)  # no file paths: the same on every machine
    md = [
        f"# What breaks which method: {scenario.name}",
        "",
        "Each realism factor switched on alone, in pairs and all together (auvbench/studies/factors.py says how); per",
        "method y_e / z_e RMSE in m and, with the vehicle's fins, the share of the time the stern planes /",
        f"rudder are saturated, or when the run fails. Regenerate: `auvbench factors {scenario.name} --method ...`.",
        "",
        factors_table(rows).to_markdown(index=False),
        "",
    ]
    atomic_write_text(folder / "factors.md", "\n".join(md))
    return folder
