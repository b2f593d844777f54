"""The command-line interface: thin typer commands over auvbench.api (with :mod:`auvbench.cli.base`, the
shared group and options, :mod:`auvbench.cli.suite` and :mod:`auvbench.cli.factors`, the suite and factors
commands, the only modules importing typer).

A user's mistake (bad YAML, unknown name, missing results) is one line on stderr and exit code 2; a run
that fails (diverges) is reported, the other runs go on, and the command exits with 1 at the end. Every
:class:`~auvbench.core.errors.AuvbenchError` is caught in one place, the command group's ``invoke``. Heavy
modules are imported inside the commands so that `--help` and `list` answer at once.
"""

from __future__ import annotations

import functools
import os
import sys
from pathlib import Path
from typing import Annotated

import typer

from auvbench.cli import factors as cli_factors
from auvbench.cli import suite as cli_suite
from auvbench.cli import train as cli_train
from auvbench.cli.base import (
    INTERRUPTED,
    EngineOption,
    JobsOption,
    MethodsOption,
    OutOption,
    SchedulerOption,
    SeedOption,
    TimeoutOption,
    _at_least,
    _destination,
    _engine,
    _jobs,
    _reading,
    app,
    check_heldout,
    echo_pool,
    execution,
    study_engine,
)
from auvbench.core.errors import UsageError


@app.command()
def run(
    cases: Annotated[list[str], typer.Argument(help="Scenario names or paths; 'all' means case1 and case2.")],
    method: MethodsOption = ["all"],  # noqa: B006 - typer reads the default
    out: OutOption = Path("results"),
    set_: Annotated[
        list[str], typer.Option("--set", help="Override a parameter: NAME.KEY=VALUE (NAME: a case or method).")
    ] = [],  # noqa: B006
    jobs: Annotated[int | None, typer.Option("--jobs", "-j", help="Parallel runs (default: all cores).")] = None,
    figures: Annotated[bool, typer.Option("--figures", help="Also draw the figures of each case (PNG).")] = False,
) -> None:
    """Simulate every (case, method) pair and write results/<case>/<method>/."""
    from auvbench import api

    n_jobs = _jobs(jobs)
    scenarios, methods, overrides = api.resolve_runs(cases, method, set_)  # everything validated: nothing written
    _destination(out, [f"{sc.name}/{m.name}" for sc in scenarios for m in methods], scenarios=scenarios)

    from tqdm import tqdm

    from auvbench.studies.batch import run_pairs

    def provenance(scenario, meth):
        if not overrides:
            return None
        return {"overrides": {k: overrides.get(k, {}) for k in (scenario.name, meth.name)}}

    failed = []
    pairs = [(s, m) for s in scenarios for m in methods]
    done: dict[tuple[str, str], str] = {}
    shown = 0
    with tqdm(total=len(pairs), desc="runs", unit="run", disable=None) as bar:
        for scenario, meth, m, manifest in run_pairs(pairs, out, n_jobs, provenance):
            bar.update()
            name = f"{scenario.name}/{meth.name}"
            if m["diverged"]:
                failed.append(name)
                done[scenario.name, meth.name] = f"{name}: FAILED at t = {m['t_diverged']:.2f} s: {m['failure']}"
            else:
                done[scenario.name, meth.name] = (
                    f"{name}: y_e MAE {m['y_e_mae']:.4f} RMSE {m['y_e_rmse']:.4f}, "
                    f"z_e MAE {m['z_e_mae']:.4f} RMSE {m['z_e_rmse']:.4f} m ({manifest['wall_time_s']:.2f} s)"
                )
            while shown < len(pairs) and (pairs[shown][0].name, pairs[shown][1].name) in done:  # in case, method order
                tqdm.write(done[pairs[shown][0].name, pairs[shown][1].name])
                shown += 1
    typer.echo(f"wrote {len(pairs)} run(s) under {out}/")
    if figures:
        from auvbench.report.cases import plot_cases

        drawn = plot_cases(out, [s.name for s in scenarios], [m.name for m in methods])
        typer.echo(f"drew {len(drawn)} figure file(s) under {out}/<case>/figures/")
    if failed:
        typer.echo(f"{len(failed)} run(s) failed: {', '.join(sorted(failed))}", err=True)
        raise typer.Exit(1)


@app.command()
def table(
    out: OutOption = Path("results"),
    format: Annotated[str, typer.Option("--format", "-f", help="markdown, csv or latex.")] = "markdown",
    paper: Annotated[bool, typer.Option("--paper", help="Show the paper's values and our deviation.")] = False,
) -> None:
    """Print the MAE/RMSE table of the stored results (layout of Tables 2-3) and write results/table.*."""
    from auvbench.config.labels import register_folder
    from auvbench.report.tables import FORMATS, metrics_table, render, window_note, write_tables

    if format not in FORMATS:
        raise UsageError(f"--format: expected one of {', '.join(FORMATS)}, got {format!r}")
    _reading(out, [f"table.{ext}" for ext in ("md", "csv", "tex")])
    register_folder(out)  # the methods' labels, from the runs and method files under `out`
    df = metrics_table(out, paper=paper, paper_cases=paper)
    typer.echo(render(df, format, window_note(out, set(df["case"]))), nl=False)
    written = write_tables(out, paper=paper)
    if paper and format == "markdown":
        from auvbench.config.labels import short_label
        from auvbench.report.claims import orderings

        rows = orderings(out)
        if rows:
            typer.echo("\nPaper's claim 'the proposed method (IV) is best', per cell (rankings best first):")
            for row in rows:
                verdict = "holds" if row["proposed_best"] else "does not hold"
                same = "same ranking as the paper" if row["same_ranking"] else "ranking differs"
                ours = " < ".join(short_label(m) for m in row["ours"])
                theirs = " < ".join(short_label(m) for m in row["paper"])
                typer.echo(f"  {row['case']} {row['indicator']}: {verdict}; {same} (ours {ours}; paper {theirs})")
    typer.echo(f"\nwrote {', '.join(str(p) for p in written.values())}", err=True)


@app.command()
def plot(
    cases: Annotated[list[str], typer.Argument(help="Case names under the results folder; 'all' means every one.")],
    method: Annotated[
        list[str], typer.Option("--method", "-m", help="'all' (every stored method) or names; repeat or use commas.")
    ] = ["all"],  # noqa: B006
    out: OutOption = Path("results"),
    format: Annotated[
        list[str], typer.Option("--format", "-f", help="png (print resolution), pdf or svg; repeatable.")
    ] = ["png"],  # noqa: B006
) -> None:
    """Draw the paper's figures of each case from stored results into results/<case>/figures/."""
    from auvbench import api
    from auvbench.report.figures import FORMATS

    formats = api.split_names(format)
    bad = [f for f in formats if f not in FORMATS]
    if bad:
        raise UsageError(f"--format: expected png, pdf or svg, got {bad[0]!r}")
    chosen, wanted = api.select_stored(out, cases, method)
    _reading(out, [f"{case}/figures" for case in chosen])
    from auvbench.report.cases import plot_cases

    for path in plot_cases(out, chosen, wanted, formats):
        typer.echo(f"wrote {path}")


@app.command()
def report(out: OutOption = Path("results")) -> None:
    """Write results/report.md and a self-contained results/report.html from the stored results."""
    from auvbench.report.document import size_note, write_report

    _reading(out, ["report.md", "report.html"])
    for path in write_report(out):
        typer.echo(f"wrote {path} ({size_note(path)})")


def _study_command(study_ref, n, seed, out, jobs, scheduler, timeout, kind, params=None, engine="scalar"):
    from auvbench import api

    ex = execution(jobs, scheduler, timeout, engine)
    _at_least(n, 1, "--n")
    _at_least(seed, 0, "--seed")
    study, grid = api.load_study_for(study_ref, n, seed, kind, params, scheduler)
    if scheduler is not None:
        from auvbench.studies.batch import probe_scheduler

        probe_scheduler(scheduler, ex.connect_timeout)  # a wrong address is told before the engine compiles
    _destination(out, [f"studies/{study.name}"], engine=study_engine([study], ex.engine), scenarios=[study.scenario])
    result = api.study(study, out, kind, grid, ex)
    record = result.record
    echo_pool(record, f"{record['simulations']} simulations")
    typer.echo(f"wrote {record['folder']}/ (summary.md, summary.csv, paired.csv, {record['runs_table']}, figures/)")
    failed = result.runs[result.runs["diverged"].astype(bool)]
    if len(failed):
        by_method = ", ".join(f"{m} {k}" for m, k in failed.groupby("method", sort=False).size().items())
        typer.echo(f"{len(failed)} simulation(s) failed ({by_method}), recorded with their conditions", err=True)
    if len(failed) == len(result.runs):
        typer.echo("error: every simulation of the study failed: its results say nothing about the methods", err=True)
        raise typer.Exit(1)


@app.command()
def montecarlo(
    study: Annotated[str, typer.Argument(help="A study name (scenarios/studies/) or a path.")],
    n: Annotated[int | None, typer.Option("--n", help="Runs per method (default: the study's).")] = None,
    seed: SeedOption = None,
    out: OutOption = Path("results"),
    jobs: JobsOption = None,
    scheduler: SchedulerOption = None,
    connect_timeout: TimeoutOption = 10.0,
    engine: EngineOption = "auto",
) -> None:
    """Run every method on the same N random conditions; write per-run metrics, a summary and figures."""
    _study_command(study, n, seed, out, jobs, scheduler, connect_timeout, "montecarlo", engine=engine)


@app.command()
def sweep(
    study: Annotated[str, typer.Argument(help="A study name (scenarios/studies/) or a path.")],
    param: Annotated[
        list[str], typer.Option("--param", "-p", help="NAME=LO:HI:N, e.g. current.scale=0.5:2.0:7; repeat for a grid.")
    ] = [],  # noqa: B006
    n: Annotated[int | None, typer.Option("--n", help="Runs per point and method (default: the study's).")] = None,
    seed: SeedOption = None,
    out: OutOption = Path("results"),
    jobs: JobsOption = None,
    scheduler: SchedulerOption = None,
    connect_timeout: TimeoutOption = 10.0,
    engine: EngineOption = "auto",
) -> None:
    """Metrics against swept parameters, one line per method (a band where the study draws conditions)."""
    _study_command(study, n, seed, out, jobs, scheduler, connect_timeout, "sweep", param, engine)


def _methods_arg(refs: list[str], overrides=None):
    from auvbench import api
    from auvbench.config import load_method
    from auvbench.model.paper import PAPER_METHODS

    return [load_method(r, overrides) for r in api.expand(refs, PAPER_METHODS, "method")]


def _searchable(methods) -> None:
    for m in methods:
        if not m.search:
            raise UsageError(f"{m.name}: its method file declares no search space (a `search:` section)")


@app.command()
def tune(
    methods: Annotated[list[str], typer.Argument(help="Method names or paths; 'all' means the paper's four.")],
    study: Annotated[str, typer.Option("--study", help="The study whose draws are the training set.")],
    budget: Annotated[int, typer.Option("--budget", help="Simulations per method (the same for all).")],
    seed: Annotated[int, typer.Option("--seed", help="Seed of the search.")] = 0,
    train: Annotated[int | None, typer.Option("--train", help="Training draws (default: the study's runs).")] = None,
    heldout: Annotated[int, typer.Option("--heldout", help="Held-out draws to judge the tuned gains on.")] = 200,
    heldout_seed: Annotated[int | None, typer.Option("--heldout-seed", help="Default: the study seed + 1000.")] = None,
    out: OutOption = Path("results"),
    jobs: JobsOption = None,
    engine: EngineOption = "auto",
) -> None:
    """Tune each method with the same simulation budget on training draws; judge it on held-out draws."""
    from auvbench import api
    from auvbench.config import load_study
    from auvbench.core import limits
    from auvbench.model.plugins import check_methods

    _at_least(budget, 1, "--budget")
    _at_least(seed, 0, "--seed")
    _at_least(train, 1, "--train")
    check_heldout(heldout, heldout_seed)
    n_jobs = _jobs(jobs)
    engine = _engine(engine)
    st = load_study(study, runs=train)
    meths = _methods_arg(methods)
    limits.check("SIMULATIONS", budget * len(meths) + heldout * 2 * len(meths), "--budget and --heldout")
    _searchable(meths)
    check_methods(meths, st.scenario.vehicle)
    h_seed = st.seed + 1000 if heldout_seed is None else heldout_seed
    whole = functools.partial(_whole_generation, budget, st.runs)  # before any compile
    warm = study_engine([st], engine)
    _destination(out, ["tuned", f"studies/{st.name}"], engine=warm, scenarios=[st.scenario], then=whole)
    try:
        summary = api.tune(st, meths, budget, seed, out, n_jobs, heldout, h_seed, engine)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    for r in summary["tuned"]:
        typer.echo(
            f"{r['method']}: objective {r['default_objective']:.4f} -> {r['objective']:.4f} "
            f"({r['simulations']} simulations) -> {r['file']}"
        )
    typer.echo(f"wrote {out}/tuned/summary.md")


def _whole_generation(budget: int, sims_per_eval: int) -> None:
    """--budget buys at least one generation of the search (a one-line error otherwise)."""
    from auvbench.studies.tuning import generations_of

    try:
        generations_of(budget, sims_per_eval)
    except ValueError as exc:
        raise UsageError(str(exc)) from None


@app.command()
def calibrate(
    methods: Annotated[list[str], typer.Argument(help="Method names or paths; 'all' means the paper's four.")],
    to: Annotated[str, typer.Option("--to", help="What to calibrate to: 'paper' (Tables 2-3).")] = "paper",
    budget: Annotated[int, typer.Option("--budget", help="Simulations per method.")] = 1600,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the search.")] = 0,
    frame: Annotated[str | None, typer.Option("--frame", help="Variant frame: standard or paper-eq8.")] = None,
    window_start: Annotated[float | None, typer.Option("--window-start", help="Metrics window start (s).")] = None,
    cases: Annotated[str, typer.Option("--cases", help="The two scenarios, comma-separated.")] = "case1,case2",
    out: OutOption = Path("results"),
    jobs: JobsOption = None,
    engine: EngineOption = "auto",
) -> None:
    """Gains that bring each method's 8 metrics closest to the paper's Tables 2-3 (a fidelity probe)."""
    from auvbench import api
    from auvbench.config import load_scenario
    from auvbench.core import limits
    from auvbench.model.paper import PAPER_CASES, PAPER_METHODS

    if to != "paper":
        raise UsageError(f"--to: expected 'paper', got {to!r}")
    _at_least(budget, 1, "--budget")
    _at_least(seed, 0, "--seed")
    n_jobs = _jobs(jobs)
    engine = _engine(engine)
    meths = _methods_arg(methods, {"variants.frame": frame} if frame else None)
    limits.check("SIMULATIONS", budget * len(meths), "--budget")
    for m in meths:
        if m.name not in PAPER_METHODS:
            raise UsageError(f"{m.name}: only the paper's methods have published values ({', '.join(PAPER_METHODS)})")
    _searchable(meths)
    sc_over = {"metrics": {"window_start": window_start}} if window_start is not None else None
    scenarios = tuple(load_scenario(c, sc_over) for c in api.split_names([cases]))
    if sorted(sc.name for sc in scenarios) != sorted(PAPER_CASES):
        names = ", ".join(sc.name for sc in scenarios) or "none"
        raise UsageError(f"--cases: expected the paper's two cases (scenarios named case1 and case2), got {names}")
    whole = functools.partial(_whole_generation, budget, len(scenarios))
    _destination(
        out, ["calibrated", "calibration.json", "calibration.md"], engine=engine, scenarios=scenarios, then=whole
    )
    try:
        s = api.calibrate(meths, scenarios, budget, seed, out, n_jobs, engine)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    w = s["within"]
    typer.echo(f"{s['n_cells']} cells: {w['10%']} within 10 %, {w['15%']} within 15 %, {w['25%']} within 25 %")
    typer.echo(f"wrote {out}/calibration.md, {out}/calibration.json, {out}/calibrated/*.yaml")


app.command()(cli_suite.suite)
app.command()(cli_factors.factors)
app.command()(cli_train.train)


@app.command("list")
def list_() -> None:
    """Show the bundled scenarios, methods, vehicles, studies and suites, one line each."""
    from auvbench.config import bundled_names, describe
    from auvbench.model.plugins import entry_point_methods

    kinds = ("scenarios", ""), ("methods", "methods"), ("vehicles", "vehicles"), ("studies", "studies")
    for title, kind in (*kinds, ("suites", "suites")):
        typer.echo(f"{title}:")
        names = bundled_names(kind)
        if kind == "methods":
            names += [n for n in sorted(entry_point_methods()) if n not in names]
        width = max(len(n) for n in names)
        for name in names:
            typer.echo(f"  {name:<{width}}  {describe(name, kind)}")


@app.command()
def schema(
    out: Annotated[Path, typer.Option("--out", "-o", help="Folder for the JSON Schema files.")] = Path("."),
) -> None:
    """Write JSON Schemas of the scenario, method, vehicle, study and suite files (for editors that check YAML)
    and of the suite's scoreboard.json."""
    import json

    from auvbench.config.schema import json_schema
    from auvbench.core.io import atomic_write_text
    from auvbench.studies.scoreboard import json_schema as scoreboard_schema

    _destination(out, warm=False)
    for kind, sch in {**json_schema(), "scoreboard": scoreboard_schema()}.items():
        path = out / f"auvbench-{kind}.schema.json"
        atomic_write_text(path, json.dumps(sch, indent=2) + "\n")
        typer.echo(f"wrote {path}")


def main() -> None:
    """The console script: on Ctrl-C, end at once with 130 (every file is written atomically, so nothing is
    left half-written; a simulation still running in a thread is abandoned, not waited for)."""
    try:
        app()
    except SystemExit as exc:
        if exc.code == INTERRUPTED:
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(INTERRUPTED)
        raise


if __name__ == "__main__":
    main()
