"""The public Python API: load, run, compare, study. The CLI is a thin layer over these functions.

>>> from auvbench import api
>>> sc = api.load_scenario("case2")                 # a bundled name, a path, or a mapping
>>> res = api.run(sc, api.load_method("ndo-absc"))
>>> res.metrics["y_e_rmse"], res.to_pandas().shape
>>> fig = api.plot(res, "errors")                   # any of auvbench.report.figures.FIGURES
>>> results = api.run_many(sc, ["alos-bs", "ndo-absc", "my/law.yaml"], jobs=2)
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.config import Method, Scenario, Study, Suite, load_method, load_scenario, load_study
from auvbench.core.errors import ConfigError, UsageError
from auvbench.model.paper import PAPER_CASES, PAPER_METHODS
from auvbench.runs.results import RunResult
from auvbench.studies.execution import Execution

__all__ = [
    "Method",
    "RunResult",
    "Scenario",
    "Study",
    "load_method",
    "load_scenario",
    "load_study",
    "plot",
    "run",
    "run_many",
    "write",
]


def _scenario(s: Scenario | str | Path | dict) -> Scenario:
    return s if isinstance(s, Scenario) else load_scenario(s)


def _method(m: Method | str | Path | dict) -> Method:
    return m if isinstance(m, Method) else load_method(m)


def run(scenario: Scenario | str | Path | dict, method: Method | str | Path | dict) -> RunResult:
    """Simulate one (scenario, method) pair; nothing is written (see :func:`write`)."""
    from auvbench.runs.runner import run as run_one

    return run_one(_scenario(scenario), _method(method))


def run_many(scenario, methods, jobs: int | None = None) -> list[RunResult]:
    """Run several methods (or (scenario, method) pairs) on all cores; results in the order given.

    ``scenario`` may be one scenario for every method, or None with ``methods`` a list of pairs.
    """
    from concurrent.futures import ThreadPoolExecutor

    from auvbench.studies.batch import default_jobs

    pairs = list(methods) if scenario is None else [(scenario, m) for m in methods]
    resolved = [(_scenario(s), _method(m)) for s, m in pairs]
    with ThreadPoolExecutor(jobs or default_jobs()) as pool:
        return list(pool.map(lambda p: run(*p), resolved))


def write(result: RunResult, out: str | Path = "results") -> Path:
    """Write a result's folder (trajectory.csv, metrics.json, manifest.json) as `auvbench run` does."""
    from auvbench.runs.results import write_run

    return write_run(Path(out), result)


def plot(result: RunResult, kind: str = "errors", ctx: dict[str, Any] | None = None):
    """One figure (a key of auvbench.report.figures.FIGURES) of one run, as a matplotlib Figure."""
    from auvbench.report import figures

    if kind not in figures.DRAW:
        raise ValueError(f"unknown figure {kind!r}; known: {', '.join(figures.DRAW)}")
    return figures.DRAW[kind]({result.method: result.to_pandas()}, result.scenario, ctx)


# ------------------------------------------------------------------------------ what the commands do


def warm_up(notify=None, scenarios=None, lanes: bool = False) -> bool:
    """Compile the loops the runs of ``scenarios`` need (default: every loop), and with ``lanes`` the lanes
    engine, those whose on-disk cache is empty, before the first timed run; ``notify`` says so first.

    Two or more are compiled side by side, each in a process of its own (:func:`_side_by_side`): on two
    cores the first study's compile takes its longest loop's time, not their sum. Returns whether it
    compiled. Afterwards every run's wall time is its own, without the compile.
    """
    from auvbench.core import jit
    from auvbench.runs.runner import build_problem
    from auvbench.sim import engine
    from auvbench.sim import lanes as lanes_engine

    if scenarios is None:  # continuous control on an ideal and on a fin vehicle, and sampled control
        scenarios = [load_scenario(name) for name in ("case2", "realistic-case2")]
    need = [] if not lanes or lanes_engine.is_compiled() else [LANES]
    for sc in scenarios:
        need += [loop for loop in engine.loops_of(build_problem(sc), sc.control_every) if loop not in need]
    need = [name for name in need if name == LANES or not jit.loop_is_compiled(name)]
    if need and notify is not None:
        what = ", ".join("the lanes engine" if n == LANES else f"the engine's {n}" for n in need)
        notify(f"compiling {what}{' side by side' if len(need) > 1 else ''}, once per install or upgrade "
               f"({'about half a minute' if LANES in need else 'under a minute'} on two cores) ...")  # fmt: skip
    _side_by_side(need)
    if lanes:
        warm_up_lanes()  # loads what was compiled (and is the one place the lanes engine is compiled in-process)
    return bool(need)


LANES = "lanes"  # warm_up's name for the lanes engine beside the scalar engine's loops

#: A scenario whose runs need each compiled loop of the engine (auvbench.sim.engine: loops_of).
LOOP_SCENARIOS = {
    "simulate_ideal_loop": "case2",
    "simulate_closed_loop": "realistic-case2",
    "simulate_sampled_loop": "realistic-case2",
}

_HELPER = (
    "import os, sys, threading, time\n"
    "def _orphaned(parent=os.getppid()):  # a helper does not outlive the command that started it\n"
    "    while os.getppid() == parent: time.sleep(0.5)\n"
    "    os._exit(1)\n"
    "threading.Thread(target=_orphaned, daemon=True).start()\n"
    "from auvbench import api\n"
    "api.compile_one(sys.argv[1])\n"
)


def compile_one(name: str) -> None:
    """Compile (or load) one of :func:`warm_up`'s loops: a scalar engine's loop or :data:`LANES`."""
    if name == LANES:
        warm_up_lanes()
    else:
        warm_up_loop(name)


def _side_by_side(names: list[str]) -> None:
    """Compile ``names`` at once: the first in this process, each other one in a helper process; then load
    them all here (a helper that failed leaves its loop to be compiled here, so nothing depends on helpers)."""
    import subprocess
    import sys

    helpers = [
        subprocess.Popen([sys.executable, "-c", _HELPER, name], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for name in names[1:]
    ]
    try:
        if names:
            compile_one(names[0])
    finally:
        for proc in helpers:
            proc.wait()
    for name in names[1:]:
        compile_one(name)


def warm_up_loop(name: str) -> bool:
    """Compile the one loop ``name`` of :data:`LOOP_SCENARIOS` if its on-disk cache is empty, without running
    (or compiling) any other — each loop can compile in a process of its own, side by side. Returns whether
    it compiled."""
    from auvbench.core import jit
    from auvbench.runs.runner import prepare
    from auvbench.sim import engine

    if jit.loop_is_compiled(name):
        return False
    with jit.compile_lock(name):  # another process compiling it: wait for its cache
        if jit.loop_is_compiled(name):
            return False
        inp = prepare(load_scenario(LOOP_SCENARIOS[name]), load_method("ndo-absc"), initialise=False)
        inp = inp._replace(n_steps=1, every=1, n_window=0)
        engine.simulate(inp._replace(control_every=0) if name == engine.CLOSED_LOOP else inp)
    return True


def warm_up_lanes(notify=None) -> bool:
    """Compile the lanes engine before a study that uses it, if its on-disk cache is empty (``notify`` says
    so first; no scalar loop is needed for it); returns whether it compiled."""
    from auvbench.core import jit
    from auvbench.runs.runner import prepare
    from auvbench.sim import lanes

    if lanes.is_compiled():
        return False
    if notify is not None:
        notify("compiling the lanes engine, once per install or upgrade (about half a minute on two cores) ...")
    with jit.compile_lock(LANES):  # another process compiling it: wait for its cache
        if lanes.is_compiled():
            return False
        sc = load_scenario("case2", {"duration": 0.01, "output_interval": 0.01})
        lanes.simulate_lanes([prepare(sc, load_method("ndo-absc"), initialise=False)])
    return True


def split_names(values: list[str]) -> list[str]:
    """Names given repeated or comma-separated, in order, without blanks."""
    out = []
    for v in values:
        out.extend(p.strip() for p in v.split(",") if p.strip())
    return out


def expand(refs: list[str], every: tuple[str, ...], what: str = "name") -> list[str]:
    """Names with 'all' replaced by ``every``, each kept once, in order; selecting nothing is a mistake."""
    names = list(dict.fromkeys(n for ref in split_names(refs) for n in (every if ref == "all" else (ref,))))
    if not names:
        raise UsageError(f"no {what} selected (got {', '.join(repr(r) for r in refs) or 'nothing'})")
    return names


def parse_sets(sets: list[str], targets: list[str]) -> dict[str, dict[str, object]]:
    """`--set name.key.sub=value` -> {name: {"key.sub": value}}; name is a selected case or method."""
    from auvbench.core.io import parse_yaml_value

    out: dict[str, dict[str, object]] = {}
    for item in sets:
        if "=" not in item or "." not in item.split("=", 1)[0]:
            raise UsageError(f"--set {item}: expected NAME.KEY=VALUE, e.g. ndo-absc.guidance.k_alpha=1.0")
        lhs, rhs = item.split("=", 1)
        name, key = lhs.split(".", 1)
        if name not in targets:
            raise UsageError(f"--set {item}: '{name}' is not a selected case or method ({', '.join(targets)})")
        out.setdefault(name, {})[key] = parse_yaml_value(rhs)
    return out


def resolve_runs(cases: list[str], methods: list[str], sets: list[str]):
    """Every scenario and method of `auvbench run`, validated (a user law built once) before any run.

    Returns (scenarios, methods, overrides by name).
    """
    from auvbench.model.plugins import check_methods

    case_refs = expand(cases, PAPER_CASES, "case")
    method_refs = expand(methods, PAPER_METHODS, "method")
    overrides = parse_sets(sets, [Path(r).stem for r in case_refs + method_refs])
    scenarios = [load_scenario(r, overrides.get(Path(r).stem)) for r in case_refs]
    meths = [load_method(r, overrides.get(Path(r).stem)) for r in method_refs]
    from auvbench.config.method import incompatibility

    for sc in scenarios:
        for m in meths:
            why = incompatibility(sc, m)
            if why:
                raise ConfigError(why)
        check_methods(meths, sc.vehicle)
    return scenarios, meths, overrides


def select_stored(out: Path, cases: list[str], methods: list[str]) -> tuple[list[str], list[str] | None]:
    """The stored cases (and methods; None = every stored one) that `auvbench plot` draws."""
    from auvbench.core.errors import ResultsError
    from auvbench.runs.results import stored_runs

    stored = stored_runs(out)
    names = expand(cases, ("all",), "case")
    chosen = sorted(stored) if "all" in names else names
    missing = [c for c in chosen if c not in stored]
    if missing or not chosen:
        known = ", ".join(sorted(stored)) or "none"
        raise ResultsError(f"{out}: no stored runs for case '{(missing or ['all'])[0]}' (stored: {known})")
    wanted = split_names(methods)
    wanted = None if "all" in wanted else wanted
    for case in chosen:
        absent = [m for m in wanted or [] if m not in stored[case]]
        if absent:
            raise ResultsError(
                f"{out}/{case}: no stored run of method '{absent[0]}' (stored: {', '.join(stored[case])})"
            )
    return chosen, wanted


def _check_scheduler(scheduler) -> None:
    if scheduler:
        from auvbench.studies.batch import check_scheduler_address

        check_scheduler_address(scheduler)
        try:
            import dask.distributed  # noqa: F401
        except ImportError:
            raise UsageError("--scheduler needs dask: pip install 'auvbench[dask]'") from None


def load_suite_for(ref: str, methods: list[str], n: int | None, seed: int | None, scheduler):
    """A suite for the given method names or paths ('all': the paper's four), checked before any run."""
    from auvbench.config import load_suite
    from auvbench.model.plugins import check_methods

    chosen = [load_method(r) for r in expand(methods, PAPER_METHODS, "method")]
    suite = load_suite(ref, chosen, runs=n, seed=seed)
    for fam in suite.families:
        check_methods(fam.study.methods, fam.study.scenario.vehicle)
    _check_scheduler(scheduler)
    return suite


def suite(suite: Suite, out: Path, execution: Execution | None = None):
    """Run a suite and write its scoreboard (json, csv, md) and figures under <out>/suites/<suite>/.
    ``execution``: how the runs are carried out (default: one worker, the scalar engine)."""
    from auvbench.report.suite import write_suite_report
    from auvbench.studies.suite import run_suite

    result = run_suite(suite, out, execution or Execution())
    write_suite_report(result.folder, result.board)
    return result


def load_study_for(ref: str, n: int | None, seed: int | None, kind: str, params: list[str] | None, scheduler):
    """A study and its sweep grid, checked before any run (bounds, user laws built, dask importable)."""
    from auvbench.config import parse_sweep
    from auvbench.config.study import check_grid
    from auvbench.model.plugins import check_methods

    study = load_study(ref, runs=n, seed=seed)
    grid: dict = {}
    if kind == "sweep":
        grid = dict(parse_sweep(p) for p in params) if params else dict(study.sweep)
        if not grid:
            raise UsageError(f"{study.name}: no sweep: give --param NAME=LO:HI:N or a `sweep:` section")
        check_grid(study, grid, "--param" if params else f"{Path(study.source).name}: sweep")
    check_methods(study.methods, study.scenario.vehicle)
    _check_scheduler(scheduler)
    return study, grid


def study(
    study: Study,
    out: Path,
    kind: str,
    grid,
    execution: Execution | None = None,
):
    """Run a Monte Carlo study or sweep and write everything a reader needs (data, figures, summary.md).
    ``execution``: how the runs are carried out (default: one worker, the scalar engine)."""
    from auvbench.report.studies import write_study_report
    from auvbench.studies.study import run_study

    result = run_study(study, out, kind, grid, execution or Execution())
    write_study_report(result)
    return result


def tune(
    study: Study,
    methods: list[Method],
    budget: int,
    seed: int,
    out: Path,
    jobs: int,
    heldout: int,
    heldout_seed: int,
    engine: str = "scalar",
) -> dict[str, Any]:
    """Equal-budget tuning, held-out evaluation, and their summary.md."""
    from auvbench.core.io import atomic_write_text
    from auvbench.report.studies import write_study_report
    from auvbench.report.tuning import tuning_markdown
    from auvbench.studies.tuning import tune_all

    summary = tune_all(study, methods, budget, seed, out, jobs, heldout, heldout_seed, engine)
    if summary["heldout_result"] is not None:
        write_study_report(summary["heldout_result"])
    atomic_write_text(Path(out) / "tuned" / "summary.md", tuning_markdown(summary))
    return summary


def train(
    study: Study,
    method: Method,
    budget: int,
    seed: int,
    out: Path,
    jobs: int,
    heldout: int,
    heldout_seed: int,
    against: list[Method] | None = None,
) -> dict[str, Any]:
    """Train a policy, write its curve figure and (with held-out draws) the held-out study's report; the
    ``against`` methods (tuned laws, say) are judged on the held-out draws beside the study's own."""
    from auvbench.core.io import atomic_write_text
    from auvbench.report.figures.training import write_training_curve
    from auvbench.report.learned import learned_markdown
    from auvbench.report.studies import write_study_report
    from auvbench.studies.training import train as train_policy

    summary = train_policy(study, method, budget, seed, out, jobs, heldout, heldout_seed, against or [])
    if summary["heldout_result"] is not None:
        write_study_report(summary["heldout_result"])
    folder = Path(out) / "learned"
    summary["figures"] = [str(p) for p in write_training_curve(summary, summary["curve_rows"], folder)]
    atomic_write_text(folder / f"{Path(summary['file']).stem}-summary.md", learned_markdown(summary))
    return summary


def calibrate(
    methods: list[Method],
    scenarios: tuple[Scenario, ...],
    budget: int,
    seed: int,
    out: Path,
    jobs: int,
    engine: str = "scalar",
) -> dict[str, Any]:
    """Calibration to the paper's tables, and calibration.md."""
    from auvbench.core.io import atomic_write_text
    from auvbench.report.tuning import calibration_markdown
    from auvbench.studies.tuning import calibrate_all

    summary = calibrate_all(methods, scenarios, budget, seed, out, jobs, engine)
    atomic_write_text(Path(out) / "calibration.md", calibration_markdown(summary))
    return summary


def factors_plan(cases: list[str], methods: list[str]) -> list[tuple[Scenario, list[Method]]]:
    """Every scenario and method of `auvbench factors`, validated before any run: each scenario has the three
    realism factors, and each method can run each of its configurations."""
    from auvbench.config.method import incompatibility
    from auvbench.core.errors import ConfigError
    from auvbench.studies.factors import configurations, variant

    scenarios, meths, _ = resolve_runs(cases, methods, [])
    plan = []
    for sc in scenarios:
        for conf in configurations(sc):
            sc_conf = variant(sc, conf)
            for m in meths:
                why = incompatibility(sc_conf, m)
                if why:
                    raise ConfigError(f"factors: {conf.name}: {why}")
        plan.append((sc, meths))
    return plan


def factors(plan: list[tuple[Scenario, list[Method]]], out: str | Path = "results", jobs: int = 1, progress=None):
    """Run the attribution of every planned scenario (auvbench.studies.factors) and write its table and figure under
    <out>/factors/<scenario>/; returns the folders."""
    from auvbench.report.figures import fig_factors, plt, save
    from auvbench.studies.factors import run_factors, write_factors

    folders = []
    for sc, meths in plan:
        rows = run_factors(sc, meths, jobs, progress)
        folder = write_factors(Path(out), sc, rows)
        fig = fig_factors(rows, sc.name)
        try:
            save(fig, folder / "factors", ("png",))
        finally:
            plt.close(fig)
        folders.append(folder)
    return folders
