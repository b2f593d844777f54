"""Running many (scenario, method) pairs on several cores, with results identical to a serial run.

Each run is deterministic and independent, so the executor changes only the wall time. With the compiled
engine the runs go to threads (the compiled loop releases the GIL, and threads share the compiled code);
interpreted (AUVBENCH_JIT=0) they go to processes, since plain Python holds the GIL.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Executor, ProcessPoolExecutor, ThreadPoolExecutor, as_completed
from pathlib import Path
from typing import Any

from auvbench import jit
from auvbench.config import Method, Scenario


def default_jobs() -> int:
    """All the cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def executor(jobs: int) -> Executor:
    """A thread pool for the compiled engine, a process pool for the interpreted one."""
    if jit.ENABLED:
        return ThreadPoolExecutor(max_workers=jobs)
    return ProcessPoolExecutor(max_workers=jobs)


def run_and_write(scenario: Scenario, method: Method, out: Path, extra: dict[str, Any] | None = None):
    """Simulate one pair and write its results folder; returns (metrics, manifest)."""
    from auvbench.results import write_run
    from auvbench.runner import run

    result = run(scenario, method)
    if extra:
        result.manifest.update(extra)
    write_run(out, result)
    return result.metrics, result.manifest


def execute(
    pairs: Iterable[tuple[Scenario, Method]],
    out: Path,
    jobs: int,
    extra: Callable[[Scenario, Method], dict[str, Any]] | None = None,
) -> Iterator[tuple[Scenario, Method, dict[str, Any], dict[str, Any]]]:
    """Run and write every pair on ``jobs`` workers; yields (scenario, method, metrics, manifest) as they end."""
    pairs = list(pairs)
    if jobs <= 1 or len(pairs) <= 1:
        for sc, me in pairs:
            yield (sc, me, *run_and_write(sc, me, out, extra(sc, me) if extra else None))
        return
    with executor(min(jobs, len(pairs))) as pool:
        futures = {
            pool.submit(run_and_write, sc, me, out, extra(sc, me) if extra else None): (sc, me) for sc, me in pairs
        }
        for fut in as_completed(futures):
            sc, me = futures[fut]
            yield (sc, me, *fut.result())
