"""The public Python API: load, run, compare. The CLI is a thin layer over these functions.

>>> from auvbench import api
>>> sc = api.load_scenario("case2")                 # a bundled name, a path, or a mapping
>>> res = api.run(sc, api.load_method("ndo-absc"))
>>> res.metrics["y_e_rmse"], res.to_pandas().shape
>>> fig = res.plot("errors")                        # any of auvbench.figures.FIGURES
>>> results = api.run_many(sc, ["alos-bs", "ndo-absc", "my/law.yaml"], jobs=2)
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.config import Method, Scenario, Study, load_method, load_scenario, load_study
from auvbench.runner import RunResult

__all__ = ["Method", "RunResult", "Scenario", "Study", "load_method", "load_scenario", "load_study", "run",
           "run_many", "write"]  # fmt: skip


def _scenario(s: Scenario | str | Path | dict) -> Scenario:
    return s if isinstance(s, Scenario) else load_scenario(s)


def _method(m: Method | str | Path | dict) -> Method:
    return m if isinstance(m, Method) else load_method(m)


def run(scenario: Scenario | str | Path | dict, method: Method | str | Path | dict) -> RunResult:
    """Simulate one (scenario, method) pair; nothing is written (see :func:`write`)."""
    from auvbench.runner import run as run_one

    return run_one(_scenario(scenario), _method(method))


def run_many(scenario, methods, jobs: int | None = None) -> list[RunResult]:
    """Run several methods (or (scenario, method) pairs) on all cores; results in the order given.

    ``scenario`` may be one scenario for every method, or None with ``methods`` a list of pairs.
    """
    from concurrent.futures import ThreadPoolExecutor

    from auvbench.batch import default_jobs

    pairs = list(methods) if scenario is None else [(scenario, m) for m in methods]
    resolved = [(_scenario(s), _method(m)) for s, m in pairs]
    with ThreadPoolExecutor(jobs or default_jobs()) as pool:
        return list(pool.map(lambda p: run(*p), resolved))


def write(result: RunResult, out: str | Path = "results") -> Path:
    """Write a result's folder (trajectory.csv, metrics.json, manifest.json) as `auvbench run` does."""
    from auvbench.results import write_run

    return write_run(Path(out), result)


def plot_result(result: RunResult, kind: str = "errors", ctx: dict[str, Any] | None = None):
    """One figure (a key of auvbench.figures.FIGURES) of one run, as a matplotlib Figure."""
    from auvbench import figures

    if kind not in figures.DRAW:
        raise ValueError(f"unknown figure {kind!r}; known: {', '.join(figures.DRAW)}")
    return figures.DRAW[kind]({result.method: result.to_pandas()}, result.scenario, ctx)
