"""The one executor policy: how many independent pieces of work run at once, and where.

Every result is deterministic and independent of the others, so the executor changes only the wall time,
never a bit of a result. The policy:

- serial with one job;
- threads when every piece is compiled (the compiled loop releases the GIL, and threads share its code);
- processes when a piece runs interpreted (AUVBENCH_JIT=0, or a user's Python law), since plain Python
  holds the GIL;
- a Dask distributed cluster when a scheduler address is given.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Executor, ProcessPoolExecutor, ThreadPoolExecutor, as_completed
from pathlib import Path
from typing import Any

from auvbench import jit


def default_jobs() -> int:
    """All the cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def needs_processes(methods: Iterable[Any] = ()) -> bool:
    """Whether the work runs interpreted somewhere (then threads would queue on the GIL)."""
    return not jit.ENABLED or any(m.controller == "python" for m in methods)


def local_executor(jobs: int, processes: bool) -> Executor:
    """A pool of ``jobs`` threads, or of processes (forked where the platform allows, so workers start warm)."""
    if not processes:
        return ThreadPoolExecutor(max_workers=jobs)
    import multiprocessing as mp

    ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else None
    return ProcessPoolExecutor(max_workers=jobs, mp_context=ctx)


def describe(jobs: int, processes: bool, scheduler: str | None = None) -> str:
    """The executor as study records name it."""
    if scheduler:
        return f"dask {scheduler}"
    if jobs <= 1:
        return "serial"
    return f"local {'process pool' if processes else 'threads'}, {jobs} workers"


def map_unordered(
    fn: Callable, items: list, jobs: int, processes: bool, scheduler: str | None = None, key=None
) -> Iterator[tuple[Any, Any]]:
    """(item, fn(item)) for every item, as each finishes, on the executor the policy picks.

    ``key(item)`` names a Dask task (so that a rerun does not collide with a finished one).
    """
    if scheduler:
        from dask.distributed import Client
        from dask.distributed import as_completed as dask_completed

        with Client(scheduler, timeout="10s") as client:
            futures = {client.submit(fn, it, pure=False, key=key(it) if key else None): it for it in items}
            for fut in dask_completed(futures):
                yield futures[fut], fut.result()
        return
    if jobs <= 1 or len(items) <= 1:
        for it in items:
            yield it, fn(it)
        return
    with local_executor(min(jobs, len(items)), processes) as pool:
        futures = {pool.submit(fn, it): it for it in items}
        for fut in as_completed(futures):
            yield futures[fut], fut.result()


def map_ordered(fn: Callable, items: list, jobs: int, processes: bool, pool: Executor | None = None) -> list:
    """[fn(item) for item in items] on ``pool`` (or a new pool of ``jobs``), results in the order given."""
    if pool is None and jobs <= 1:
        return [fn(it) for it in items]
    if pool is not None:
        return list(pool.map(fn, items))
    with local_executor(jobs, processes) as own:
        return list(own.map(fn, items))


def _run_and_write(item: tuple) -> tuple[dict[str, Any], dict[str, Any]]:
    """Simulate one (scenario, method) pair and write its results folder; returns (metrics, manifest)."""
    from auvbench.results import write_run
    from auvbench.runner import run

    scenario, method, out, provenance = item
    result = run(scenario, method)
    if provenance:
        result.manifest.update(provenance)
    write_run(out, result)
    return result.metrics, result.manifest


def run_pairs(
    pairs: list[tuple], out: Path, jobs: int, provenance: Callable[[Any, Any], dict[str, Any] | None] | None = None
) -> Iterator[tuple[Any, Any, dict[str, Any], dict[str, Any]]]:
    """Run and write every (scenario, method) pair; yields (scenario, method, metrics, manifest) as they end.

    ``provenance(scenario, method)`` may add entries to a run's manifest (e.g. the `--set` overrides).
    """
    items = [(sc, me, Path(out), provenance(sc, me) if provenance else None) for sc, me in pairs]
    processes = needs_processes(me for _, me in pairs)
    for (sc, me, _, _), (metrics, manifest) in map_unordered(_run_and_write, items, jobs, processes):
        yield sc, me, metrics, manifest
