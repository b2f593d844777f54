"""`auvbench train`: train a policy controller's network by evolution strategies on a study's training draws."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from auvbench.cli.base import JobsOption, OutOption, _at_least, _destination, _jobs, check_heldout
from auvbench.core.errors import UsageError


def train(
    method: Annotated[str, typer.Argument(help="A policy method (controller.type: policy): a name or a path.")],
    study: Annotated[str, typer.Option("--study", help="The study whose draws are the training set.")],
    budget: Annotated[int, typer.Option("--budget", help="Simulations to spend (counted as `tune` counts them).")],
    seed: Annotated[int, typer.Option("--seed", help="Seed of the search.")] = 0,
    heldout: Annotated[int, typer.Option("--heldout", help="Held-out draws to judge the policy on.")] = 200,
    heldout_seed: Annotated[int | None, typer.Option("--heldout-seed", help="Default: the study seed + 1000.")] = None,
    out: OutOption = Path("results"),
    against: Annotated[
        str | None,
        typer.Option("--against", help="More methods (names or paths, comma-separated) for the held-out study."),
    ] = None,
    jobs: JobsOption = None,
) -> None:
    """Train a policy's weights (OpenAI-ES) on the study's training draws; judge it beside the study's methods
    on held-out draws. Rerunning the same command resumes an interrupted search."""
    from auvbench import api
    from auvbench.config import load_method, load_study
    from auvbench.config.method import incompatibility
    from auvbench.core import limits
    from auvbench.studies.training import generations_of

    _at_least(budget, 1, "--budget")
    _at_least(seed, 0, "--seed")
    check_heldout(heldout, heldout_seed)
    n_jobs = _jobs(jobs)
    limits.check("SIMULATIONS", budget + heldout * (1 + 4), "--budget and --heldout")
    st = load_study(study)
    m = load_method(method)
    others = [load_method(r.strip()) for r in against.split(",") if r.strip()] if against else []
    if others and heldout == 0:
        raise UsageError("--against: the methods join the held-out study; expected --heldout of at least 2")
    taken = {x.name for x in (*st.methods, m)}
    for o in others:
        if o.name in taken:
            raise UsageError(f"--against: method '{o.name}' is already in the held-out study")
        taken.add(o.name)
        why = incompatibility(st.scenario, o)
        if why:
            raise UsageError(f"--against: {why}")
    if m.policy is None:
        raise UsageError(f"{m.name}: controller.type is '{m.controller}'; `train` trains a 'policy' controller")
    why = incompatibility(st.scenario, m)
    if why:
        raise UsageError(why)
    h_seed = st.seed + 1000 if heldout_seed is None else heldout_seed
    if heldout > 0 and h_seed == st.seed:
        raise UsageError(f"--heldout-seed: expected a seed other than the training seed {st.seed}")

    def whole() -> None:
        try:
            generations_of(budget, st.runs)
        except ValueError as exc:
            raise UsageError(f"--budget: {exc}") from None

    _destination(out, ["learned", f"studies/{st.name}"], scenarios=[st.scenario], then=whole)
    summary = api.train(st, m, budget, seed, out, n_jobs, heldout, h_seed, others)
    t, s0 = summary["training"], summary["initial"]
    typer.echo(
        f"{m.name}: training objective {s0['objective']:.4f} -> {t['objective']:.4f} "
        f"(progress shortfall {t['shortfall']:.3f}; {summary['simulations']} simulations) -> {summary['file']}"
    )
    if "heldout" in summary:
        typer.echo(f"held-out study ({heldout} draws): {summary['heldout_folder']}")
