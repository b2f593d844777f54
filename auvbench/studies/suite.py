"""Run a suite: every family's study through one pool of chunks (paired, resumable, any executor), then the
scoreboard.

``<out>/suites/<suite>/`` holds the families' study folders (``studies/<family>/suite-<hash>/``: chunks,
runs table, summary.csv, paired.csv, study.json), ``scoreboard.json`` and ``scoreboard.csv`` (deterministic:
no times, no machine facts) and ``suite.json`` (the run's record: wall time, executor, resumed chunks, cores).
The report layer writes scoreboard.md and the figures from scoreboard.json.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from auvbench.config import Suite
from auvbench.core.io import atomic_write_text, write_json
from auvbench.studies import scoreboard
from auvbench.studies.execution import ONE_WORKER, Execution
from auvbench.studies.study import collect_study, effective_engine, plan, run_chunks, study_folder

KIND = "suite"  # the kind of the families' study folders


def suite_folder(out: Path, suite: Suite) -> Path:
    return Path(out) / "suites" / suite.name


@dataclass(frozen=True)
class SuiteResult:
    board: dict[str, Any]  # the scoreboard (non-finite numbers as floats)
    record: dict[str, Any]  # suite.json
    folder: Path


def run_suite(
    suite: Suite,
    out: Path,
    execution: Execution = ONE_WORKER,
) -> SuiteResult:
    """Every family's runs (one pool, resuming), each family's study files, then scoreboard.json/.csv."""
    from tqdm import tqdm

    folder = suite_folder(out, suite)
    engine = {f.name: effective_engine(f.study, execution.engine) for f in suite.families}
    folders = {f.name: study_folder(folder, f.study, KIND, {}, engine[f.name]) for f in suite.families}
    tasks = {f.name: plan(f.study, {}, engine[f.name]) for f in suite.families}
    every = [t for f in suite.families for t in tasks[f.name]]
    total = sum((t.last - t.first) * len(t.study.methods) for t in every)
    start = time.perf_counter()
    bar_off = None if execution.progress_bar else True
    with tqdm(total=total, desc=f"suite {suite.name}", unit="run", disable=bar_off) as bar:
        info = run_chunks(every, lambda t: folders[t.study.name], execution, bar)
    wall = time.perf_counter() - start
    families_runs = []
    for fam in suite.families:
        res = collect_study(fam.study, folders[fam.name], tasks[fam.name], KIND, {}, info, wall)
        families_runs.append((fam, res.runs))
    board = scoreboard.build(suite, families_runs)
    write_json(folder / "scoreboard.json", scoreboard.to_json_data(board))
    frame = scoreboard.rows_frame(board)
    atomic_write_text(folder / "scoreboard.csv", frame.to_csv(index=False, float_format="%.6g"))
    computed = info["simulations_computed"]
    record = {
        "suite": suite.name,
        "suite_hash": suite.hash,
        "folder": str(folder),
        "methods": [m.name for m in suite.methods],
        "families": {f.name: str(folders[f.name]) for f in suite.families},
        "simulations": total,
        "chunks": info["chunks"],
        "chunks_resumed": info["resumed_from"],
        "chunks_damaged": [{"chunk": k, "why": w} for k, w in info["damaged"]],
        "simulations_computed": computed,
        "executor": info["executor"],
        "engine": execution.engine if any(e != "scalar" for e in engine.values()) else "scalar",
        "wall_time_s": wall,
        "simulations_per_s": (computed / wall) if computed > 0 and wall > 0 else None,
        "cores": os.cpu_count(),
    }
    write_json(folder / "suite.json", record)
    return SuiteResult(board, record, folder)
