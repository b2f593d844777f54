"""Monte Carlo studies and parameter sweeps: paired random conditions, chunked, resumable, any executor.

Run i of a study draws its conditions from ``numpy.random.default_rng([seed, i])`` in a fixed order, so
the conditions (and therefore every result) depend only on the study, the seed and i: not on the executor,
the number of workers or the order in which chunks finish. Every method runs on the same conditions
(paired). Runs are grouped into chunks; each finished chunk is written atomically under the study's folder
(named for a hash of the resolved study, its seed and its sweep grid) and is skipped when the same command
runs again, so an interrupted study resumes where it stopped. A run that fails is kept, with its conditions.
"""

from __future__ import annotations

import itertools
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from auvbench import engine
from auvbench import environment as env
from auvbench.config import PLANT_DRAW_KEYS, Study, config_hash
from auvbench.methods import method_params
from auvbench.metrics import METRIC_KEYS, from_accumulators
from auvbench.runner import build_problem, build_schedules, initial_state, simulate_method
from auvbench.vehicle import make_vehicle, table1_of

#: The metrics a study summarises (peak inputs included: an unrealistic torque is part of the comparison).
STUDY_METRICS = METRIC_KEYS


@dataclass(frozen=True)
class Task:
    """One unit of work: runs [first, last) of one sweep point of a study."""

    study: Study
    point: int
    values: tuple[tuple[str, float], ...]  # the sweep point: (parameter, value) pairs
    first: int
    last: int

    @property
    def key(self) -> str:
        return f"p{self.point:03d}-r{self.first:06d}-{self.last:06d}"


# ------------------------------------------------------------------------------------------------ draws


def _sample(rng: np.random.Generator, dist: dict[str, list[float]]) -> float:
    if "uniform" in dist:
        lo, hi = dist["uniform"]
        return float(rng.uniform(lo, hi))
    mean, std = dist["normal"]
    return float(rng.normal(mean, std))


def _channels_with_terms(study: Study, group: str) -> list[str]:
    """The channels of a group that the scenario drives (any term with a non-zero amplitude)."""
    return [name.split(".", 1)[1] for name, sched in study.scenario.schedules.items()
            if name.startswith(group + ".") and any(t.a != 0.0 for p in sched for t in p.terms)]  # fmt: skip


def draw_conditions(study: Study, run: int) -> dict[str, float]:
    """The random conditions of run `run`, as {name: value}, drawn in a fixed order from (seed, run)."""
    rng = np.random.default_rng([study.seed, run])
    out: dict[str, float] = {}
    for group in ("current", "disturbance"):
        spec = study.draws.get(group)
        if not spec:
            continue
        for ch in spec.get("channels") or _channels_with_terms(study, group):
            for key in ("amplitude_scale", "omega_scale", "phase_offset"):
                if key in spec:
                    out[f"{group}.{ch}.{key}"] = _sample(rng, spec[key])
    plant = study.draws.get("plant")
    if plant:
        for key in plant.get("keys") or PLANT_DRAW_KEYS:
            out[f"plant.{key}.scale"] = _sample(rng, plant["scale"])
    for key, dist in study.draws.get("initial", {}).items():
        out[f"initial.{key}.offset"] = _sample(rng, dist)
    return out


def _term_channels(tab: env.ScheduleTable) -> np.ndarray:
    """The channel index of every term of a packed schedule table."""
    out = np.zeros(tab.term_a.shape[0], dtype=np.int64)
    for c in range(len(env.CHANNELS)):
        for k in range(tab.piece_ptr[c], tab.piece_ptr[c + 1]):
            out[tab.term_ptr[k] : tab.term_ptr[k + 1]] = c
    return out


def perturbed_inputs(study: Study, method, conditions: dict[str, float], sweep: dict[str, float]):
    """Engine inputs (problem, schedules, method params, initial state) of one run of one method."""
    sc = study.scenario
    pr = build_problem(sc, method)
    tab = build_schedules(sc, method)
    chan = _term_channels(tab)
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
    tab = tab._replace(term_a=a, term_omega=omega, term_phi=phi)
    table = table1_of(sc.plant)
    for name, value in conditions.items():
        if name.startswith("plant."):
            table[name.split(".")[1]] *= value
    if "plant.scale" in sweep:
        plant_keys = (study.draws.get("plant") or {}).get("keys") or PLANT_DRAW_KEYS
        for key in plant_keys:
            table[key] *= sweep["plant.scale"]
    pr = pr._replace(plant=make_vehicle(**table))
    mp = method_params(method, sc.vehicle)
    offsets = {n.split(".")[1]: v for n, v in conditions.items() if n.startswith("initial.")}
    return pr, tab, mp, initial_state(sc, pr, tab, mp, offsets)


def run_task(task: Task) -> list[dict[str, Any]]:
    """Every method on runs [first, last) of one sweep point: one row per (run, method)."""
    study, sc = task.study, task.study.scenario
    sweep = dict(task.values)
    n_window = round(sc.window_start / sc.dt)
    rows = []
    for run in range(task.first, task.last):
        conditions = draw_conditions(study, run)
        for method in study.methods:
            pr, tab, mp, X0 = perturbed_inputs(study, method, conditions, sweep)
            res = simulate_method(method, sc.vehicle, X0, sc.dt, sc.n_steps, sc.n_steps, n_window, pr, tab, mp)
            status, t_fail = res[5], res[6]
            failed = status != engine.FAIL_NONE
            metrics = dict.fromkeys(METRIC_KEYS, math.nan) if failed else from_accumulators(res[3])
            rows.append({
                "point": task.point, "run": run, "method": method.name, **sweep, **conditions, **metrics,
                "diverged": failed, "t_diverged": float(t_fail) if failed else math.nan,
                "failure": engine.FAIL_REASONS[status],
            })  # fmt: skip
    return rows


# -------------------------------------------------------------------------------------------- planning


def sweep_points(grid: dict[str, tuple[float, float, int]]) -> list[tuple[tuple[str, float], ...]]:
    """Every point of the cartesian grid of the sweep (one empty point without a sweep)."""
    if not grid:
        return [()]
    axes = [[(name, float(v)) for v in np.linspace(lo, hi, n)] for name, (lo, hi, n) in grid.items()]
    return [tuple(p) for p in itertools.product(*axes)]


def plan(study: Study, grid: dict[str, tuple[float, float, int]]) -> list[Task]:
    tasks = []
    for p, values in enumerate(sweep_points(grid)):
        for first in range(0, study.runs, study.chunk_size):
            tasks.append(Task(study, p, values, first, min(study.runs, first + study.chunk_size)))
    return tasks


def study_folder(out: Path, study: Study, kind: str, grid) -> Path:
    """``<out>/studies/<study>/<kind>-<hash>``: the hash covers the resolved study, seed, runs and grid."""
    h = config_hash({**study.resolved, "kind": kind, "grid": {k: list(v) for k, v in grid.items()}})
    return Path(out) / "studies" / study.name / f"{kind}-{h[:12]}"


# ------------------------------------------------------------------------------------------- executing


def _chunk_path(folder: Path, task: Task) -> Path:
    return folder / "chunks" / f"{task.key}.csv"


def _write_chunk(folder: Path, task: Task, rows: list[dict[str, Any]]) -> None:
    import pandas as pd

    from auvbench.results import atomic_write_text

    atomic_write_text(_chunk_path(folder, task), pd.DataFrame(rows).to_csv(index=False, float_format="%.17g"))


def _local_pool(jobs: int):
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else None
    return ProcessPoolExecutor(max_workers=jobs, mp_context=ctx)


def execute(tasks: list[Task], folder: Path, jobs: int, scheduler: str | None = None, progress=None) -> dict:
    """Run every task whose chunk is not on disk yet; returns counts and the executor used."""
    todo = [t for t in tasks if not _chunk_path(folder, t).is_file()]
    n_methods = len(tasks[0].study.methods)
    on_disk = sum(t.last - t.first for t in tasks) * n_methods - sum(t.last - t.first for t in todo) * n_methods
    counts = {"chunks": len(tasks), "resumed_from": len(tasks) - len(todo), "simulations_computed":
              sum(t.last - t.first for t in todo) * n_methods}  # fmt: skip
    if progress is not None:
        progress.update(on_disk)
    if not todo:
        return {**counts, "executor": "none (all chunks on disk)"}
    if scheduler:
        from dask.distributed import Client, as_completed

        with Client(scheduler, timeout="10s") as client:
            futures = {client.submit(run_task, t, pure=False, key=f"auvbench-{folder.name}-{t.key}"): t for t in todo}
            for fut in as_completed(futures):
                _finish(folder, futures[fut], fut.result(), progress)
        executor = f"dask {scheduler}"
    elif jobs <= 1:
        for t in todo:
            _finish(folder, t, run_task(t), progress)
        executor = "serial"
    else:
        from concurrent.futures import as_completed

        with _local_pool(jobs) as pool:
            futures = {pool.submit(run_task, t): t for t in todo}
            for fut in as_completed(futures):
                _finish(folder, futures[fut], fut.result(), progress)
        executor = f"local process pool, {jobs} workers"
    return {**counts, "executor": executor}


def _finish(folder: Path, task: Task, rows, progress) -> None:
    _write_chunk(folder, task, rows)
    if progress is not None:
        progress.update(len(rows))


def collect(folder: Path, tasks: list[Task]):
    """Every chunk of the study, in (point, run, method) order, as one DataFrame."""
    import pandas as pd

    frames = [pd.read_csv(_chunk_path(folder, t), keep_default_na=False, na_values=["nan", "NaN", ""],
                          dtype={"failure": str, "method": str})
              for t in tasks]  # fmt: skip
    df = pd.concat(frames, ignore_index=True)
    order = {m.name: i for i, m in enumerate(tasks[0].study.methods)}
    df["_m"] = df["method"].map(order)
    df = df.sort_values(["point", "run", "_m"], kind="stable").drop(columns="_m").reset_index(drop=True)
    df["failure"] = df["failure"].fillna("").astype(str)
    return df


# ------------------------------------------------------------------------------------------- summaries


def summary_table(df, study: Study):
    """Per (sweep point,) method and metric: the statistics of auvbench.stats.summarize."""
    import pandas as pd

    from auvbench.stats import summarize

    rows = []
    for (point, method), g in df.groupby(["point", "method"], sort=False):
        failed = g["diverged"].astype(bool).to_numpy()
        for metric in STUDY_METRICS:
            s = summarize(g[metric].to_numpy(), failed, seed=study.seed)
            rows.append({"point": point, "method": method, "metric": metric, **s})
    return pd.DataFrame(rows)


def paired_table(df, study: Study):
    """The reference method against every other, per (sweep point,) metric, over the same runs."""
    import pandas as pd

    from auvbench.stats import paired

    rows = []
    for point, g in df.groupby("point", sort=False):
        ref = g[g["method"] == study.reference].set_index("run")
        for other in (m.name for m in study.methods if m.name != study.reference):
            oth = g[g["method"] == other].set_index("run").reindex(ref.index)
            for metric in STUDY_METRICS:
                rows.append({"point": point, "reference": study.reference, "other": other, "metric": metric,
                             **paired(ref[metric].to_numpy(), oth[metric].to_numpy())})  # fmt: skip
    return pd.DataFrame(rows)


def write_runs_table(folder: Path, df) -> Path:
    """The per-run table: Parquet if pyarrow is installed, else CSV."""
    from auvbench.results import atomic_write_bytes, atomic_write_text

    try:
        import io

        import pyarrow  # noqa: F401

        buf = io.BytesIO()
        df.to_parquet(buf, index=False)
        path = folder / "runs.parquet"
        atomic_write_bytes(path, buf.getvalue())
    except ImportError:
        path = folder / "runs.csv"
        atomic_write_text(path, df.to_csv(index=False, float_format="%.17g"))
    return path


def run_study(
    study: Study, out: Path, kind: str, grid: dict[str, tuple[float, float, int]], jobs: int,
    scheduler: str | None = None, progress_bar: bool = True,
) -> dict[str, Any]:  # fmt: skip
    """Plan, execute (resuming), collect, summarise and draw one study; returns its record."""
    from tqdm import tqdm

    from auvbench.results import atomic_write_text, write_json

    folder = study_folder(out, study, kind, grid)
    tasks = plan(study, grid)
    total = sum(t.last - t.first for t in tasks) * len(study.methods)
    start = time.perf_counter()
    with tqdm(total=total, desc=f"{study.name} ({kind})", unit="run", disable=None if progress_bar else True) as bar:
        info = execute(tasks, folder, jobs, scheduler, bar)
    wall = time.perf_counter() - start
    df = collect(folder, tasks)
    runs_path = write_runs_table(folder, df)
    summary = summary_table(df, study)
    pairs = paired_table(df, study)
    atomic_write_text(folder / "summary.csv", summary.to_csv(index=False, float_format="%.6g"))
    atomic_write_text(folder / "paired.csv", pairs.to_csv(index=False, float_format="%.6g"))
    points = sweep_points(grid)
    computed = info["simulations_computed"]
    record = {
        "study": study.name, "kind": kind, "folder": str(folder), "runs": study.runs, "seed": study.seed,
        "methods": [m.name for m in study.methods], "reference": study.reference,
        "grid": {k: list(v) for k, v in grid.items()}, "points": [dict(p) for p in points],
        "simulations": total, "chunks": info["chunks"], "chunks_resumed": info["resumed_from"],
        "executor": info["executor"], "wall_time_s": wall,
        "simulations_per_s": (computed / wall) if computed > 0 and wall > 0 else None,
        "runs_table": runs_path.name, "config": study.resolved, "cores": os.cpu_count(),
    }  # fmt: skip
    write_json(folder / "study.json", record)
    from auvbench.report import study_figures, study_markdown

    record["figures"] = [str(p) for p in study_figures(folder, df, study, kind, grid)]
    atomic_write_text(folder / "summary.md", study_markdown(record, summary, pairs, study))
    write_json(folder / "study.json", record)
    return record
