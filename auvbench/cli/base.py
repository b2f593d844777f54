"""The command line's shared parts: the command group that turns every mistake into one line and its exit
code, the typer app, the common options and their checks. Commands live in :mod:`auvbench.cli.main` and
:mod:`auvbench.cli.suite`."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer
from typer.core import TyperGroup

from auvbench.core.errors import AuvbenchError, UsageError

INTERRUPTED = 130  # the shell's code for a process ended by Ctrl-C


class _Commands(TyperGroup):
    """The command group: every AuvbenchError, and every mistake on the command line that click finds (an
    option that is not a number, an unknown option), becomes one line on stderr and its exit code."""

    def invoke(self, ctx):
        try:
            from auvbench.core.limits import check_environment

            check_environment()
            return super().invoke(ctx)
        except AuvbenchError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(exc.exit_code) from None
        finally:
            from auvbench.core.io import confine

            confine(None)

    def main(self, *args, standalone_mode: bool = True, **kwargs):
        if not standalone_mode:
            return super().main(*args, standalone_mode=False, **kwargs)
        try:
            code = super().main(*args, standalone_mode=False, **kwargs)
        except typer.exceptions.TyperException as exc:  # click's errors (typer carries its own click)
            if type(exc).__name__ == "NoArgsIsHelpError":
                exc.show()
            else:
                message = exc.format_message() if hasattr(exc, "format_message") else str(exc)
                typer.echo(f"error: {' '.join(message.split())}", err=True)
            sys.exit(getattr(exc, "exit_code", 2))
        except typer.Abort:
            typer.echo("error: interrupted", err=True)
            sys.exit(INTERRUPTED)
        if code == INTERRUPTED:
            typer.echo("error: interrupted", err=True)
        sys.exit(code if isinstance(code, int) else 0)


app = typer.Typer(
    cls=_Commands,
    add_completion=False,
    no_args_is_help=True,
    help="auvbench: reproduce and extend the 3D path-following comparison of NDO-ABSC, ALOS+BS, LOS+NDOBS "
    "and ILOS+NDOBS for an underactuated AUV.",
)

OutOption = Annotated[Path, typer.Option("--out", "-o", help="Results folder (read and written).")]
JobsOption = Annotated[int | None, typer.Option("--jobs", "-j", help="Local workers (default: all cores).")]
#: The methods a command runs (its default is ["all"]).
MethodsOption = Annotated[
    list[str], typer.Option("--method", "-m", help="'all' (the paper's four), names or paths; repeat or use commas.")
]
SeedOption = Annotated[int | None, typer.Option("--seed", help="Seed (default: the study's).")]
SchedulerOption = Annotated[
    str | None,
    typer.Option(
        "--scheduler",
        envvar="AUVBENCH_SCHEDULER",
        help="A Dask scheduler (tcp://HOST:PORT) to send the chunks to; default: local processes.",
    ),
]
EngineOption = Annotated[
    str,
    typer.Option(
        "--engine",
        help="auto (the default): 8 runs of a method side by side on the lanes engine where it can run them "
        "(ideal actuators, continuous control, the 5-DOF plant, no waypoints; chunks of >= 4 such runs; tune and "
        "calibrate: always, a generation holds 16 points; about 2x the runs/s after a one-time compile of "
        "~1.5 min; metrics equal to the scalar engine's to ~1e-13); lanes: every such run on lanes; scalar: one "
        "run at a time, the reference engine.",
    ),
]
TimeoutOption = Annotated[
    float, typer.Option("--connect-timeout", help="Seconds to reach the Dask scheduler before giving up.")
]


def _at_least(value, low, option: str, kind: str = "an integer"):
    """An option's value, refused in one line below its lower bound (None passes: the default applies)."""
    if value is not None and not value >= low:
        raise UsageError(f"{option}: expected {kind} >= {low}, got {value}")
    return value


def _positive(value: float, option: str) -> float:
    if not value > 0:
        raise UsageError(f"{option}: expected a number of seconds > 0, got {value}")
    return value


def _version(value: bool) -> None:
    if value:
        from auvbench._version import __version__

        typer.echo(f"auvbench {__version__}")
        raise typer.Exit()


@app.callback()
def _main(
    version: Annotated[
        bool, typer.Option("--version", callback=_version, is_eager=True, help="Show the version and exit.")
    ] = False,
) -> None:
    pass


def _reading(out: Path, writes=()) -> None:
    """For a command that reads --out and writes beside what it reads (table, plot, report): the places it
    writes checked before any work, and every write confined to --out."""
    from auvbench.core.io import check_writes, confine

    check_writes(out, tuple(writes))
    confine(out)


def execution(jobs: int | None, scheduler: str | None, connect_timeout: float, engine: str):
    """The run options of a many-run command, each checked once, as the one record passed down
    (auvbench.studies.execution.Execution)."""
    from auvbench.studies.execution import Execution

    return Execution(
        jobs=_jobs(jobs),
        scheduler=scheduler,
        connect_timeout=_positive(connect_timeout, "--connect-timeout"),
        engine=_engine(engine),
    )


def _engine(engine: str) -> str:
    """The --engine value, checked (the names are :data:`auvbench.sim.lanes.ENGINES`, kept here without importing
    the engine, so that a wrong name is told at once)."""
    engines = ("auto", "scalar", "lanes")
    if engine not in engines:
        raise UsageError(f"--engine: expected one of {', '.join(engines)}, got {engine!r}")
    return engine


def check_heldout(heldout: int, heldout_seed: int | None) -> None:
    """--heldout is 0 or at least 2 draws (its intervals need two), within the run limit; --heldout-seed >= 0."""
    from auvbench.core import limits

    _at_least(heldout, 0, "--heldout")
    if heldout == 1:
        raise UsageError("--heldout: expected 0 or at least 2 (the held-out intervals need two draws), got 1")
    _at_least(heldout_seed, 0, "--heldout-seed")
    limits.check("RUNS", heldout, "--heldout")


def _jobs(jobs: int | None) -> int:
    from auvbench.studies.batch import default_jobs

    return _at_least(jobs, 1, "--jobs") or default_jobs()


def echo_pool(record: dict, simulations: str) -> None:
    """What a study or suite tells about its pool: the damaged chunks it recomputed (stderr), then
    '<simulations> in T s (R/s), K of C chunks were already done; <executor>'."""
    if record["chunks_damaged"]:
        damaged = ", ".join(f"{d['chunk']} ({d['why']})" for d in record["chunks_damaged"])
        typer.echo(f"recomputed {len(record['chunks_damaged'])} damaged chunk(s): {damaged}", err=True)
    rate = record["simulations_per_s"]
    typer.echo(
        f"{simulations} in {record['wall_time_s']:.1f} s"
        + (f" ({rate:.1f}/s)" if rate else "")
        + f", {record['chunks_resumed']} of {record['chunks']} chunks were already done; {record['executor']}"
        + ("" if record.get("engine", "scalar") == "scalar" else f"; engine {record['engine']}")
    )


def study_engine(studies, engine: str) -> str:
    """The engine to warm up for ``studies`` under --engine ``engine``: 'scalar' when none of their runs can
    go on lanes (sampled control), so that such a study does not pay the lanes engine's first compile."""
    from auvbench.studies.study import effective_engine

    return engine if any(effective_engine(st, engine) != "scalar" for st in studies) else "scalar"


def _destination(out: Path, writes=(), warm: bool = True, engine: str = "scalar", scenarios=None, then=None) -> None:
    """--out checked before any work (with every place under it the command writes: ``writes``, relative
    paths), every write then confined to it; then ``then()`` (the command's last check of its input, so that a
    mistake costs no compile); then the engine's loops the runs of ``scenarios`` need (None: all; and the lanes
    engine if a study uses it) compiled, once per install, before any timed run."""
    from auvbench import api
    from auvbench.core.io import check_destination

    check_destination(out, writes=tuple(writes))
    if then is not None:
        then()
    if warm:
        api.warm_up(lambda text: typer.echo(text, err=True), scenarios, lanes=engine != "scalar")
