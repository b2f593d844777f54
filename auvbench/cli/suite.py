"""`auvbench suite`: place laws among the four across a suite of scenario families, or compare two scoreboards."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from auvbench.cli.base import (
    EngineOption,
    JobsOption,
    OutOption,
    SchedulerOption,
    TimeoutOption,
    _at_least,
    _destination,
    echo_pool,
    execution,
    study_engine,
)
from auvbench.core.errors import UsageError


def suite(
    name: Annotated[
        str | None, typer.Argument(help="A suite name (scenarios/suites/: standard, quick) or a path.")
    ] = None,
    method: Annotated[
        list[str],
        typer.Option(
            "--method",
            "-m",
            help="'all' (the paper's four), names or paths; repeat or use commas. The baselines always run.",
        ),
    ] = ["all"],  # noqa: B006 - typer reads the default
    n: Annotated[int | None, typer.Option("--n", help="Runs per family and method (default: the suite's).")] = None,
    seed: Annotated[int | None, typer.Option("--seed", help="Seed of the suite (default: the suite's).")] = None,
    out: OutOption = Path("results"),
    jobs: JobsOption = None,
    scheduler: SchedulerOption = None,
    connect_timeout: TimeoutOption = 10.0,
    engine: EngineOption = "auto",
    compare: Annotated[
        tuple[Path, Path] | None,
        typer.Option(
            "--compare", help="Two scoreboard.json files (or their folders): which differences are significant."
        ),
    ] = None,
    show_all: Annotated[
        bool, typer.Option("--all", help="With --compare: list the differences within noise too.")
    ] = False,
) -> None:
    """Every method on the same draws of every family of a suite; write results/suites/<suite>/ (scoreboard.md,
    .csv, .json and the figures aggregates.png, profiles.png, ecdf.png, poi.png)."""
    if compare is not None:
        if name is not None:
            raise UsageError("give a suite to run or --compare A.json B.json, not both")
        _compare(*compare, show_all)
        return
    if name is None:
        raise UsageError("expected a suite (standard, quick or a path), or --compare A.json B.json")
    from auvbench import api
    from auvbench.report.suite import FIGURES as SUITE_FIGURES
    from auvbench.report.suite import headline

    ex = execution(jobs, scheduler, connect_timeout, engine)
    _at_least(n, 1, "--n")
    _at_least(seed, 0, "--seed")
    chosen = api.load_suite_for(name, api.split_names(method), n, seed, scheduler)
    if scheduler is not None:
        from auvbench.studies.batch import probe_scheduler

        probe_scheduler(scheduler, ex.connect_timeout)
    warm = study_engine([f.study for f in chosen.families], ex.engine)
    _destination(out, [f"suites/{chosen.name}"], engine=warm, scenarios=[f.study.scenario for f in chosen.families])
    result = api.suite(chosen, out, ex)
    rec = result.record
    echo_pool(rec, f"{rec['simulations']} simulations over {len(chosen.families)} families")
    for fam in chosen.families:
        for _, why in fam.excluded:
            typer.echo(f"not run on {fam.name}: {why}", err=True)
    typer.echo("\n".join(headline(result.board)[:-2]))
    typer.echo(
        f"wrote {result.folder}/ (scoreboard.md, scoreboard.csv, scoreboard.json, "
        f"{', '.join(f'{n}.png' for n in SUITE_FIGURES)})"
    )


def _compare(a: Path, b: Path, show_all: bool) -> None:
    from auvbench.report.suite import comparison_text
    from auvbench.studies.scoreboard import compare, read_scoreboard

    typer.echo(comparison_text(compare(read_scoreboard(a), read_scoreboard(b)), show_all))
