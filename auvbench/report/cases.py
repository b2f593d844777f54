"""The figures of a case, from its stored runs: trajectories, the desired path and each method's gains."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from auvbench.core.errors import ResultsError
from auvbench.model.paper import ordered
from auvbench.runs.results import read_manifest, read_trajectory, stored_runs


def desired_path(manifest: dict[str, Any], s_max: float, n: int = 2000):
    """The desired path p(s) for s in [0, s_max], from a run's resolved scenario, as (x, y, z) arrays."""
    import numpy as np

    from auvbench.model.paths import sample_path

    p = manifest["scenario_config"]["path"]
    pts = sample_path(p["type"], p, np.linspace(0.0, s_max, n))
    return pts[:, 0], pts[:, 1], pts[:, 2]


def switch_times(scenario_config: dict[str, Any]) -> list[float]:
    """Every time after 0 at which a schedule of the scenario switches piece (eqs 39-40: 100 s, 200 s)."""
    starts = {p["start"] for pieces in scenario_config.get("schedules", {}).values() for p in pieces}
    return sorted(s for s in starts if s > 0.0)


def figure_context(out: Path, case: str, trajs: dict) -> dict[str, Any]:
    """What the figures need beyond the trajectories: the desired path (and its waypoints, if it has any), each
    ILOS method's gains, the vehicle's actuator limits (its fins', with a fin vehicle) and the schedule switch
    times."""
    manifests = {m: read_manifest(out, case, m) for m in trajs}
    first = next(iter(manifests.values()))
    s_max = max(float(df["s"].max()) for df in trajs.values())
    ilos = {}
    for m, man in manifests.items():
        g = man["method_config"]["guidance"]
        if g["type"] == "ilos":
            vehicle = man["scenario_config"]["vehicle"]
            length = vehicle["L"] if "L" in vehicle else vehicle["hull"]["L"]  # Table 1, or a 6-DOF hull
            ilos[m] = (g["sigma_y"], g["sigma_z"], g["lookahead"] * length)
    scenario = first["scenario_config"]
    fins = None
    if scenario.get("actuators") == "vehicle":
        act = scenario["vehicle"]["actuators"]
        fins = {
            "n_prop": act["propeller"]["max_rpm"],
            "delta_s": math.radians(act["stern_planes"]["max_deg"]),
            "delta_r": math.radians(act["rudder"]["max_deg"]),
        }
    return {
        "desired": desired_path(first, s_max),
        "waypoints": scenario["path"].get("points"),  # a path through waypoints: drawn as markers
        "fins": fins,
        "ilos": ilos,
        "limits": scenario["vehicle"].get("actuator_limits"),
        "switches": switch_times(scenario),
    }


def load_case(out: Path, case: str, methods: list[str] | None = None) -> dict:
    """Stored trajectories of one case, {method: DataFrame}, for the selected (or every stored) method."""
    available = stored_runs(out).get(case, [])
    if not available:
        raise ResultsError(f"{out}/{case}: no stored runs; run `auvbench run {case}` first")
    chosen = ordered(set(available)) if methods is None else methods
    return {m: read_trajectory(out, case, m) for m in chosen}


def plot_cases(out: Path, cases: list[str], methods: list[str] | None = None, formats=("png",)) -> list[Path]:
    """Draw every figure of each case from stored results into <out>/<case>/figures/."""
    from auvbench.report import figures

    written = []
    for case in cases:
        trajs = load_case(out, case, methods)
        ctx = figure_context(out, case, trajs)
        written += figures.draw_case(trajs, case, Path(out) / case / "figures", formats, ctx)
    return written
