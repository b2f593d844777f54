"""`auvbench factors`: what breaks which method, each realism factor of a scenario switched on alone."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from auvbench.cli.base import JobsOption, MethodsOption, OutOption, _destination, _jobs


def factors(
    cases: Annotated[list[str], typer.Argument(help="Realistic scenario names or paths (realistic-case2, ...).")],
    method: MethodsOption = ["all"],  # noqa: B006 - typer reads the default
    out: OutOption = Path("results"),
    jobs: JobsOption = None,
) -> None:
    """Run the ideal case, each realism factor (actuators, sampling, navigation) alone, each pair and all three,
    the fins' limits, lags and side forces one at a time, and other sampling rates, for every method; write
    results/factors/<scenario>/ (factors.md, factors.csv, factors.json, factors.png)."""
    from tqdm import tqdm

    from auvbench import api
    from auvbench.studies.factors import configurations

    n_jobs = _jobs(jobs)
    plan = api.factors_plan(cases, method)  # everything validated: nothing written
    _destination(out, [f"factors/{sc.name}" for sc, _ in plan])
    total = sum(len(configurations(sc)) * len(meths) for sc, meths in plan)
    with tqdm(total=total, desc="factors", unit="run", disable=None) as bar:
        folders = api.factors(plan, out, n_jobs, bar.update)
    for folder in folders:
        typer.echo(f"wrote {folder}/ (factors.md, factors.csv, factors.json, factors.png)")
