"""Monte Carlo studies and parameter sweeps: paired random conditions, chunked, resumable, any executor.

Run i of a study draws its conditions from ``numpy.random.default_rng([seed, i])`` in a fixed order, so
the conditions (and therefore every result) depend only on the study, the seed and i: not on the executor,
the number of workers or the order in which chunks finish. Every method runs on the same conditions
(paired). Runs are grouped into chunks; each finished chunk is written atomically under the study's folder
(named for a hash of the resolved study, its seed and its sweep grid) and is skipped when the same command
runs again, so an interrupted study resumes where it stopped. A run that fails is kept, with its conditions.

This module returns data and writes data files (chunks, runs table, summary.csv, paired.csv, study.json);
the report layer draws the figures and writes summary.md.
"""

from __future__ import annotations

import hashlib
import io
import itertools
import os
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from auvbench.config import PLANT_DRAW_KEYS, Study, config_hash
from auvbench.core.errors import ResultsError
from auvbench.core.io import atomic_write_bytes, atomic_write_text, read_text, remove_stale_temporaries, write_json
from auvbench.core.metrics import METRIC_KEYS
from auvbench.runs.runner import NonPhysicalPlant, build_problem, outcome, prepare, simulate, simulate_many
from auvbench.sim import engine as sim_engine
from auvbench.sim import lanes
from auvbench.studies import batch
from auvbench.studies.execution import ONE_WORKER, Execution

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
    engine: str = "scalar"  # lanes.ENGINES: which engine runs the chunk's simulations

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
    return [
        name.split(".", 1)[1]
        for name, sched in study.scenario.schedules.items()
        if name.startswith(group + ".") and any(t.a != 0.0 for p in sched for t in p.terms)
    ]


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


def plant_keys(study: Study) -> tuple[str, ...]:
    """The Table 1 entries a study's plant draws and `plant.scale` sweeps perturb."""
    return tuple((study.draws.get("plant") or {}).get("keys") or PLANT_DRAW_KEYS)


def _prepare_run(study: Study, method, conditions: dict[str, float], sweep: dict[str, float], run: int):
    """A run's engine inputs, or (None, its failure record) when the drawn plant is not physical."""
    try:
        return prepare(study.scenario, method, conditions, sweep, plant_keys(study), store=False, run=run), None
    except NonPhysicalPlant as exc:  # recorded as a failed run at t = 0, with its conditions
        nan = float("nan")
        return None, {
            **dict.fromkeys(METRIC_KEYS, nan),
            "diverged": True,
            "t_diverged": 0.0,
            "failure": f"the drawn plant is not physical: {exc}",
        }


def simulate_run(study: Study, method, conditions: dict[str, float], sweep: dict[str, float], run: int = 0):
    """One method on one run's conditions (and sweep point): its metrics (NaN if failed) and failure record.

    ``run`` (the run index) seeds the sensor errors of a scenario with sensors, with the scenario's seed."""
    inp, failed = _prepare_run(study, method, conditions, sweep, run)
    if inp is None:
        return failed
    out, _ = simulate(method, inp, study.scenario.vehicle)
    return outcome(out, missing=float("nan"), inp=inp)


def simulate_items(study: Study, items: list[tuple], engine: str, min_runs: int = 1) -> list[dict[str, Any]]:
    """Several runs [(method, conditions, sweep point, run)] of a study: each one's result as
    :func:`simulate_run` gives it, in order; on the engine ``engine`` says (see :func:`runner.simulate_many`:
    blocks of fewer than ``min_runs`` runs go on the scalar engine)."""
    prepared = [_prepare_run(study, method, c, sweep, run) for method, c, sweep, run in items]
    ready = [k for k, (inp, _) in enumerate(prepared) if inp is not None]
    vehicle = study.scenario.vehicle
    outs = simulate_many([(items[k][0], prepared[k][0], vehicle) for k in ready], engine, min_runs)
    results = [failed for _, failed in prepared]
    for k, out in zip(ready, outs, strict=True):
        results[k] = outcome(out, missing=float("nan"), inp=prepared[k][0])
    return results


def simulate_runs(study: Study, method, draws: dict[int, dict[str, float]], sweep: dict[str, float], engine: str):
    """One method on several runs ({run: conditions}): {run: result}, each as :func:`simulate_run` gives it.

    With ``engine`` 'lanes' every run the lanes engine supports goes on lanes (:mod:`auvbench.sim.lanes`), the
    others on the scalar engine; 'auto' does so when at least lanes.MIN_RUNS runs can share lanes; 'scalar'
    never. Which engine ran a run depends only on the study, never on the machine or the executor."""
    items = [(method, conditions, sweep, run) for run, conditions in draws.items()]
    results = simulate_items(study, items, engine, lanes.MIN_RUNS if engine == "auto" else 1)
    return dict(zip(draws, results, strict=True))


def run_task(task: Task) -> list[dict[str, Any]]:
    """Every method on runs [first, last) of one sweep point: one row per (run, method)."""
    sweep = dict(task.values)
    draws = {run: draw_conditions(task.study, run) for run in range(task.first, task.last)}
    results = {m.name: simulate_runs(task.study, m, draws, sweep, task.engine) for m in task.study.methods}
    return [
        {"point": task.point, "run": run, "method": m.name, **sweep, **conditions, **results[m.name][run]}
        for run, conditions in draws.items()
        for m in task.study.methods
    ]


# -------------------------------------------------------------------------------------------- planning


def sweep_points(grid: dict[str, tuple[float, float, int]]) -> list[tuple[tuple[str, float], ...]]:
    """Every point of the cartesian grid of the sweep (one empty point without a sweep)."""
    if not grid:
        return [()]
    axes = [[(name, float(v)) for v in np.linspace(lo, hi, n)] for name, (lo, hi, n) in grid.items()]
    return [tuple(p) for p in itertools.product(*axes)]


def chunk_draws(study: Study, engine: str) -> int:
    """Draws per chunk: the study's ``chunk_size``; on lanes, one of WIDTH or more is rounded down to a multiple
    of WIDTH, so that each method's runs of a chunk fill whole blocks (the default 10 would make a block of 8
    and one of 2 padded to 8: 62 % of the lanes doing work). A smaller one is kept: fine checkpoints were
    asked for. A run's result does not depend on its chunk."""
    if engine == "scalar" or study.chunk_size < lanes.WIDTH:
        return study.chunk_size
    return study.chunk_size // lanes.WIDTH * lanes.WIDTH


def plan(study: Study, grid: dict[str, tuple[float, float, int]], engine: str = "scalar") -> list[Task]:
    tasks = []
    size = chunk_draws(study, engine)
    for p, values in enumerate(sweep_points(grid)):
        for first in range(0, study.runs, size):
            tasks.append(Task(study, p, values, first, min(study.runs, first + size), engine))
    return tasks


def effective_engine(study: Study, engine: str) -> str:
    """The engine a study's runs take under ``engine``: 'scalar' where none of them can go on lanes (sampled
    control, the vehicle's actuators, a 6-DOF plant, waypoints, only python laws: lanes.unsupported), so that
    such a study has one folder whatever --engine says; else ``engine``."""
    if engine == "scalar" or study.scenario.control_every:
        return "scalar"
    if sim_engine.not_ideal(build_problem(study.scenario)) or not any(map(lanes.method_supported, study.methods)):
        return "scalar"
    return engine


def study_folder(out: Path, study: Study, kind: str, grid, engine: str = "scalar") -> Path:
    """``<out>/studies/<study>/<kind>-<hash>``: the hash covers the resolved study, seed, runs and grid, and
    the engine unless it is the scalar one (the lanes engine's numbers differ in the last digits)."""
    extra = {} if engine == "scalar" else {"engine": engine}
    h = config_hash({**study.resolved, "kind": kind, "grid": {k: list(v) for k, v in grid.items()}, **extra})
    return Path(out) / "studies" / study.name / f"{kind}-{h[:12]}"


# ------------------------------------------------------------------------------------------- executing


def _chunk_path(folder: Path, task: Task) -> Path:
    return folder / "chunks" / f"{task.key}.csv"


#: The first line of a chunk file: its format, row count and the sha256 of the CSV text after this line. The
#: format changes when the rows gain or lose columns (2: the fixed-target times), so that a chunk written by an
#: older auvbench is recomputed rather than read with missing columns.
CHUNK_FORMAT = 2
_CHUNK_HEADER = "#auvbench-chunk format={format} rows={rows} sha256={digest}\n"


def _write_chunk(folder: Path, task: Task, rows: list[dict[str, Any]]) -> None:
    import pandas as pd

    body = pd.DataFrame(rows).to_csv(index=False, float_format="%.17g")
    digest = hashlib.sha256(body.encode()).hexdigest()
    atomic_write_text(
        _chunk_path(folder, task), _CHUNK_HEADER.format(format=CHUNK_FORMAT, rows=len(rows), digest=digest) + body
    )


def _chunk_body(path: Path, task: Task) -> tuple[str | None, str]:
    """The CSV text of a finished chunk, or None and why it cannot be used (missing or damaged)."""
    if not path.exists():
        return None, "missing"
    try:
        text = read_text(path, "RESULT_MB", ResultsError)
    except ResultsError as exc:
        return None, str(exc).removeprefix(f"{path}: ")
    head, _, body = text.partition("\n")
    m = re.fullmatch(r"#auvbench-chunk (?:format=(\d+) )?rows=(\d+) sha256=([0-9a-f]{64})", head)
    if not m:
        return None, "no checksum line"
    if m.group(1) != str(CHUNK_FORMAT):
        return None, f"written by an older auvbench (chunk format {m.group(1) or 1}, now {CHUNK_FORMAT})"
    if hashlib.sha256(body.encode()).hexdigest() != m.group(3):
        return None, "checksum mismatch"
    want = (task.last - task.first) * len(task.study.methods)
    if int(m.group(2)) != want or body.count("\n") != want + 1:
        return None, f"{m.group(2)} rows, expected {want}"
    return body, ""


def run_chunks(tasks: list[Task], folder, execution: Execution, progress=None) -> dict:
    """Run every task whose chunk is not on disk yet, or is damaged (recomputed); returns counts, the damaged
    chunks with the reason, and the executor used. ``folder`` is the study's folder, or a function giving the
    folder of each task (a suite runs the tasks of all its families in one pool)."""
    folder_of = folder if callable(folder) else (lambda _t: folder)
    for f in {folder_of(t) for t in tasks}:
        remove_stale_temporaries(f / "chunks")
    damaged = []
    todo = []
    for t in tasks:
        path = _chunk_path(folder_of(t), t)
        if path.is_symlink() or path.exists() and not path.is_file():
            kind = "a link" if path.is_symlink() else "a folder" if path.is_dir() else "not a regular file"
            raise ResultsError(f"{path}: expected a chunk file, got {kind}; remove it to recompute the chunk")
    for t in tasks:
        path = _chunk_path(folder_of(t), t)
        if not path.exists():
            todo.append(t)
            continue
        body, why = _chunk_body(path, t)
        if body is None:
            damaged.append((f"{t.study.name}/{t.key}" if callable(folder) else t.key, why))
            path.unlink(missing_ok=True)
            todo.append(t)

    def sims(ts):
        return sum((t.last - t.first) * len(t.study.methods) for t in ts)

    computed = sims(todo)
    counts = {
        "chunks": len(tasks),
        "resumed_from": len(tasks) - len(todo),
        "simulations_computed": computed,
        "damaged": damaged,
    }
    if progress is not None:
        progress.update(sims(tasks) - computed)
    if not todo:
        return {**counts, "executor": "none (all chunks on disk)"}
    processes = batch.needs_processes(m for t in tasks for m in t.study.methods)
    for task, rows in batch.map_unordered(
        run_task, todo, execution, processes, key=lambda t: f"auvbench-{folder_of(t).name}-{t.key}"
    ):
        _write_chunk(folder_of(task), task, rows)
        if progress is not None:
            progress.update(len(rows))
    return {**counts, "executor": batch.describe(execution.jobs, processes, execution.scheduler)}


def read_chunks(folder: Path, tasks: list[Task]):
    """Every chunk of the study, in (point, run, method) order, as one DataFrame."""
    import pandas as pd

    frames = []
    for t in tasks:
        body, why = _chunk_body(_chunk_path(folder, t), t)
        if body is None:
            raise ResultsError(f"{_chunk_path(folder, t)}: {why}; rerun the study's command to recompute it")
        frames.append(
            pd.read_csv(
                io.StringIO(body),
                keep_default_na=False,
                na_values=["nan", "NaN", ""],
                dtype={"failure": str, "method": str},
            )
        )
    df = pd.concat(frames, ignore_index=True)
    order = {m.name: i for i, m in enumerate(tasks[0].study.methods)}
    df["_m"] = df["method"].map(order)
    df = df.sort_values(["point", "run", "_m"], kind="stable").drop(columns="_m").reset_index(drop=True)
    df["failure"] = df["failure"].fillna("").astype(str)
    return df


# ------------------------------------------------------------------------------------------- summaries


def summary_table(df, study: Study):
    """Per (sweep point,) method and metric: the statistics of auvbench.studies.stats.summarize."""
    import pandas as pd

    from auvbench.studies.stats import summarize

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

    from auvbench.studies.stats import paired

    rows = []
    for point, g in df.groupby("point", sort=False):
        ref = g[g["method"] == study.reference].set_index("run")
        for other in (m.name for m in study.methods if m.name != study.reference):
            oth = g[g["method"] == other].set_index("run").reindex(ref.index)
            for metric in STUDY_METRICS:
                comparison = paired(ref[metric].to_numpy(), oth[metric].to_numpy())
                rows.append(
                    {"point": point, "reference": study.reference, "other": other, "metric": metric, **comparison}
                )
    return pd.DataFrame(rows)


def write_runs_table(folder: Path, df) -> Path:
    """The per-run table: Parquet if pyarrow is installed, else CSV."""
    try:
        import pyarrow  # noqa: F401

        buf = io.BytesIO()
        df.to_parquet(buf, index=False)
        path = folder / "runs.parquet"
        atomic_write_bytes(path, buf.getvalue())
    except ImportError:
        path = folder / "runs.csv"
        atomic_write_text(path, df.to_csv(index=False, float_format="%.17g"))
    return path


@dataclass(frozen=True)
class StudyResult:
    """A finished study: its record (study.json), the per-run table and its summaries."""

    record: dict[str, Any]
    runs: Any  # DataFrame, one row per (point, run, method)
    summary: Any
    paired: Any
    study: Study
    kind: str
    grid: dict[str, tuple[float, float, int]]

    @property
    def folder(self) -> Path:
        return Path(self.record["folder"])


def run_study(
    study: Study,
    out: Path,
    kind: str,
    grid: dict[str, tuple[float, float, int]],
    execution: Execution = ONE_WORKER,
) -> StudyResult:
    """Plan, execute (resuming), collect and summarise one study; writes its data files."""
    from tqdm import tqdm

    engine = effective_engine(study, execution.engine)
    folder = study_folder(out, study, kind, grid, engine)
    tasks = plan(study, grid, engine)
    progress_bar = execution.progress_bar
    total = sum(t.last - t.first for t in tasks) * len(study.methods)
    start = time.perf_counter()
    with tqdm(total=total, desc=f"{study.name} ({kind})", unit="run", disable=None if progress_bar else True) as bar:
        info = run_chunks(tasks, folder, execution, bar)
    return collect_study(study, folder, tasks, kind, grid, info, time.perf_counter() - start)


def collect_study(study: Study, folder: Path, tasks: list[Task], kind: str, grid, info: dict, wall: float):
    """Read a study's finished chunks; write its runs table, summary.csv, paired.csv and study.json."""
    df = read_chunks(folder, tasks)
    runs_path = write_runs_table(folder, df)
    summary = summary_table(df, study)
    pairs = paired_table(df, study)
    atomic_write_text(folder / "summary.csv", summary.to_csv(index=False, float_format="%.6g"))
    atomic_write_text(folder / "paired.csv", pairs.to_csv(index=False, float_format="%.6g"))
    points = sweep_points(grid)
    computed = info["simulations_computed"]
    record = {
        "study": study.name,
        "kind": kind,
        "folder": str(folder),
        "runs": study.runs,
        "seed": study.seed,
        "methods": [m.name for m in study.methods],
        "reference": study.reference,
        "grid": {k: list(v) for k, v in grid.items()},
        "points": [dict(p) for p in points],
        "simulations": sum(t.last - t.first for t in tasks) * len(study.methods),
        "chunks": info["chunks"],
        "chunks_resumed": info["resumed_from"],
        "chunks_damaged": [{"chunk": k, "why": w} for k, w in info["damaged"]],
        "executor": info["executor"],
        "engine": tasks[0].engine if tasks else "scalar",
        "wall_time_s": wall,
        "simulations_per_s": (computed / wall) if computed > 0 and wall > 0 else None,
        "runs_table": runs_path.name,
        "config": study.resolved,
        "cores": os.cpu_count(),
    }
    write_json(folder / "study.json", record)
    return StudyResult(record, df, summary, pairs, study, kind, grid)
