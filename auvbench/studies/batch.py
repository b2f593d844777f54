"""The one executor policy: how many independent pieces of work run at once, and where.

Every result is deterministic and independent of the others, so the executor changes only the wall time,
never a bit of a result. The policy:

- serial with one job;
- threads when every piece is compiled (the compiled loop releases the GIL, and threads share its code);
- processes when a piece runs interpreted (AUVBENCH_JIT=0, or a user's Python law), since plain Python
  holds the GIL; a worker process ends when the main process does, however it ends;
- a Dask distributed cluster when a scheduler address is given, reached within a connect timeout.

An interruption (Ctrl-C) cancels the work not started; what finished is kept.
"""

from __future__ import annotations

import os
import re
import socket
import threading
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Executor, ProcessPoolExecutor, ThreadPoolExecutor, as_completed
from pathlib import Path
from typing import Any

from auvbench.core import jit
from auvbench.core.errors import AuvbenchError, UsageError
from auvbench.studies.execution import Execution


class ExecutorError(AuvbenchError):
    """The executor itself failed (a Dask scheduler lost mid-study): a fault, exit 1; finished work is kept."""

    exit_code = 1


def default_jobs() -> int:
    """All the cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def needs_processes(methods: Iterable[Any] = ()) -> bool:
    """Whether the work runs interpreted somewhere (then threads would queue on the GIL)."""
    return not jit.ENABLED or any(m.controller == "python" for m in methods)


def _die_with_parent() -> None:
    """In a worker process: be killed when the process that started it dies (Linux PR_SET_PDEATHSIG)."""
    import ctypes
    import signal

    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # 1 = PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def local_executor(jobs: int, processes: bool) -> Executor:
    """A pool of ``jobs`` threads, or of processes (forked where the platform allows, so workers start warm;
    each dies with the main process)."""
    if not processes:
        return ThreadPoolExecutor(max_workers=jobs)
    import multiprocessing as mp

    ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else None
    return ProcessPoolExecutor(max_workers=jobs, mp_context=ctx, initializer=_die_with_parent)


def describe(jobs: int, processes: bool, scheduler: str | None = None) -> str:
    """The executor as study records name it."""
    if scheduler:
        return f"dask {scheduler}"
    if jobs <= 1:
        return "serial"
    return f"local {'process pool' if processes else 'threads'}, {jobs} workers"


# ------------------------------------------------------------------------------------ Dask

_ADDRESS = re.compile(r"(tcp|tls)://(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9.-]+):(\d{1,5})")


def check_scheduler_address(address: str) -> tuple[str, int]:
    """(host, port) of a scheduler address of the form tcp://HOST:PORT (or tls://), else one line."""
    m = _ADDRESS.fullmatch(address)
    if not m or not 0 < int(m.group(3)) < 65536:
        raise UsageError(f"--scheduler {address}: expected tcp://HOST:PORT (or tls://HOST:PORT), port 1-65535")
    return m.group(2).strip("[]"), int(m.group(3))


def _quiet_dask() -> None:
    """Dask logs its own tracebacks when a connection breaks; the one line of ExecutorError says it instead."""
    import logging

    names = [n for n in logging.root.manager.loggerDict if n.startswith(("distributed", "tornado", "asyncio"))]
    for name in {"distributed", "tornado", "asyncio", *names}:
        logger = logging.getLogger(name)
        logger.setLevel(logging.CRITICAL + 1)
        for handler in logger.handlers:
            handler.setLevel(logging.CRITICAL + 1)


def probe_scheduler(address: str, timeout: float) -> None:
    """One line unless something accepts TCP connections at the scheduler address (checked before any work)."""
    host, port = check_scheduler_address(address)
    try:
        socket.create_connection((host, port), timeout=timeout).close()
    except OSError as exc:
        raise UsageError(f"{address}: cannot connect to the scheduler ({exc.strerror or exc})") from None


def connect(address: str, timeout: float):
    """A dask.distributed Client, or one line within ``timeout`` seconds: a refused port at once (a plain TCP
    probe first), a scheduler that accepts and never answers when the timeout ends."""
    from dask.distributed import Client

    _quiet_dask()
    probe_scheduler(address, timeout)
    box: dict[str, Any] = {}

    def make():
        try:
            box["client"] = Client(address, timeout=f"{timeout}s")
        except BaseException as exc:  # noqa: BLE001 - reported below, in one line
            box["error"] = exc

    thread = threading.Thread(target=make, daemon=True, name="auvbench-dask-connect")
    thread.start()
    thread.join(timeout + 5.0)
    if "client" in box:
        return box["client"]
    why = box.get("error")
    if why is None:
        raise UsageError(f"{address}: the scheduler accepted the connection but did not answer within {timeout:g} s")
    raise UsageError(f"{address}: cannot use the scheduler ({type(why).__name__}: {why})")


def _dask_results(fn, items, key, scheduler, timeout):
    from dask.distributed import as_completed as dask_completed

    client = connect(scheduler, timeout)
    try:
        futures = {client.submit(fn, it, pure=False, key=key(it) if key else None): it for it in items}
        for fut in dask_completed(futures):
            try:
                result = fut.result()
            except AuvbenchError:
                raise
            except (OSError, TimeoutError) as exc:
                raise ExecutorError(_lost(scheduler, exc)) from None
            except Exception as exc:  # noqa: BLE001 - a distributed error (lost worker or scheduler)
                if type(exc).__module__.startswith(("distributed", "asyncio", "concurrent", "tornado")):
                    raise ExecutorError(_lost(scheduler, exc)) from None
                raise
            yield futures[fut], result
    finally:
        try:
            client.close(timeout=2)
        except Exception:  # noqa: BLE001, S110 - a lost scheduler cannot be closed cleanly
            pass


def _lost(scheduler: str, exc: BaseException) -> str:
    why = " ".join(str(exc).split())[:120]
    return (
        f"dask {scheduler}: lost the scheduler ({type(exc).__name__}: {why}); the finished chunks are "
        "kept: run the same command again to resume"
    )


# ------------------------------------------------------------------------------------ mapping


def map_unordered(
    fn: Callable, items: list, execution: Execution, processes: bool, key=None
) -> Iterator[tuple[Any, Any]]:
    """(item, fn(item)) for every item, as each finishes, on the executor the policy picks for ``execution``.

    ``key(item)`` names a Dask task (so that a rerun does not collide with a finished one).
    """
    jobs = execution.jobs
    if execution.scheduler:
        yield from _dask_results(fn, items, key, execution.scheduler, execution.connect_timeout)
        return
    if jobs <= 1 or len(items) <= 1:
        for it in items:
            yield it, fn(it)
        return
    pool = local_executor(min(jobs, len(items)), processes)
    try:
        futures = {pool.submit(fn, it): it for it in items}
        for fut in as_completed(futures):
            yield futures[fut], fut.result()
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)  # an interruption: stop what has not started
        raise
    pool.shutdown(wait=True)


def map_ordered(fn: Callable, items: list, jobs: int, processes: bool, pool: Executor | None = None) -> list:
    """[fn(item) for item in items] on ``pool`` (or a new pool of ``jobs``), results in the order given."""
    if pool is None and jobs <= 1:
        return [fn(it) for it in items]
    own = pool is None
    pool = pool or local_executor(jobs, processes)
    try:
        return list(pool.map(fn, items))
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    finally:
        if own:
            pool.shutdown(wait=False)


def _run_and_write(item: tuple) -> tuple[dict[str, Any], dict[str, Any]]:
    """Simulate one (scenario, method) pair and write its results folder; returns (metrics, manifest)."""
    from auvbench.runs.results import write_run
    from auvbench.runs.runner import run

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
    for (sc, me, _, _), (metrics, manifest) in map_unordered(_run_and_write, items, Execution(jobs=jobs), processes):
        yield sc, me, metrics, manifest
