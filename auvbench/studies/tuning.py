"""Equal-budget tuning on training draws, held-out evaluation, and calibration to the published tables.

Both searches are scipy's ``differential_evolution`` over a method's declared search space (log-scaled
gains are searched in log10), with a population of fixed size, a fixed seed, no polishing and
``updating='deferred'``, so one generation is one batch of independent evaluations that runs on all cores.
Every evaluation is cached on disk after each generation; rerunning the same command replays the
deterministic search from the cache, so an interrupted search resumes where it stopped.

Budgets are counted in simulations: a tuning evaluation runs the study's training draws (``runs`` of the
study); a calibration evaluation runs case 1 and case 2. With population P and draws R, a budget B gives
``B // (P R)`` generations: every method spends exactly the same number of simulations.

This module returns data and writes data files (tuned method files, checkpoints, summary.json,
calibration.json); the report layer writes their markdown.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from auvbench._version import __version__
from auvbench.config import Method, Scenario, Study, config_hash, load_method, write_method_file
from auvbench.core.io import atomic_write_text, write_json
from auvbench.core.jsonfile import read_json
from auvbench.model import paper
from auvbench.runs.runner import outcome, prepare, simulate_many
from auvbench.studies import batch
from auvbench.studies.execution import Execution
from auvbench.studies.study import draw_conditions, effective_engine, simulate_items

POPULATION = 16
#: The tuning cache: the point's exact hex floats -> its objective (inf when it failed).
CACHE_SCHEMA = {"type": "object", "additionalProperties": {"type": "number"}}
CALIBRATION_PENALTY = 25.0  # added to the calibration objective per failed case (a log-ratio of e^5)


def decode(method: Method, x) -> dict[str, float]:
    """Search-space vector -> {parameter: value} (log-scaled entries are log10 in x)."""
    out = {}
    for xi, (name, sp) in zip(x, method.search.items(), strict=True):
        out[name] = float(10.0**xi) if sp["scale"] == "log" else float(xi)
    return out


def search_bounds(method: Method) -> list[tuple[float, float]]:
    return [
        (math.log10(sp["bounds"][0]), math.log10(sp["bounds"][1])) if sp["scale"] == "log" else tuple(sp["bounds"])
        for sp in method.search.values()
    ]


def _record(result: dict[str, Any]) -> dict[str, Any]:
    """{'diverged': True} for a failed run, else {'diverged': False, **metrics}."""
    if result["diverged"]:
        return {"diverged": True}
    return {"diverged": False, **{k: v for k, v in result.items() if k not in ("diverged", "t_diverged", "failure")}}


def objective_value(records: list[dict[str, Any]], objective: dict[str, Any], limits: dict[str, float] | None):
    """Mean over draws of sum(objective metrics), plus penalties (see config.schema.ObjectiveSpec).

    A failed draw contributes `divergence_penalty` instead of its metrics; a surviving draw adds
    `torque_penalty` x the sum over X, M, N of max(0, peak / limit - 1) when the vehicle declares limits.
    """
    total = 0.0
    for rec in records:
        if rec["diverged"]:
            total += objective["divergence_penalty"]
            continue
        total += sum(rec[m] for m in objective["metrics"])
        if limits:
            excess = sum(max(0.0, rec[f"peak_{ch}"] / limits[ch] - 1.0) for ch in ("X", "M", "N"))
            total += objective["torque_penalty"] * excess
    return total / len(records)


def search_engine(engine: str) -> str:
    """The engine of a search: 'auto' is 'lanes', since a generation always holds at least POPULATION runs of
    one method (see lanes.MIN_RUNS); so a value never depends on how a generation is split between workers."""
    return "lanes" if engine == "auto" else engine


@dataclass(frozen=True)
class TuningObjective:
    """f(x) for one method on the training draws of a study (picklable, for process pools).

    :meth:`many` evaluates several points at once (their runs together, so that the lanes engine fills its
    blocks); each value is the one ``f(x)`` gives alone."""

    study: Study
    method: Method
    engine: str = "scalar"  # lanes.ENGINES

    def __call__(self, x) -> float:
        return self.many([x])[0]

    def many(self, xs) -> list[float]:
        draws = [(i, draw_conditions(self.study, i)) for i in range(self.study.runs)]
        methods = [self.method.with_params(decode(self.method, x)) for x in xs]
        items = [(m, conditions, {}, i) for m in methods for i, conditions in draws]
        recs = [_record(r) for r in simulate_items(self.study, items, search_engine(self.engine))]
        limits = self.study.scenario.resolved["vehicle"].get("actuator_limits")
        n = len(draws)
        return [objective_value(recs[k * n : (k + 1) * n], self.study.objective, limits) for k in range(len(xs))]


def log_ratio_loss(ours: dict[str, dict[str, float]], method: str) -> float:
    """Sum over the 8 published cells of log(ours / paper)^2 (a failed case costs CALIBRATION_PENALTY)."""
    loss = 0.0
    for case, rec in ours.items():
        if rec["diverged"]:
            loss += CALIBRATION_PENALTY
            continue
        for key in paper.INDICATOR_KEYS:
            loss += math.log(max(rec[key], 1e-12) / paper.paper_value(case, method, key)) ** 2
    return loss


def nominal_runs(scenarios, methods: list[Method], engine: str = "scalar") -> list[dict[str, dict[str, Any]]]:
    """Each method's unperturbed run on each scenario: per method {scenario: its metrics with 'diverged'}."""
    runs = [(m, prepare(sc, m, store=False), sc.vehicle) for m in methods for sc in scenarios]
    recs = [_record(outcome(out)) for out in simulate_many(runs, search_engine(engine))]
    n = len(scenarios)
    return [{sc.name: recs[k * n + j] for j, sc in enumerate(scenarios)} for k in range(len(methods))]


@dataclass(frozen=True)
class CalibrationObjective:
    """f(x) for one method: how far its 8 metrics (cases 1 and 2) are from the paper's (:meth:`many`: as
    :class:`TuningObjective`)."""

    scenarios: tuple[Scenario, ...]
    method: Method
    paper_name: str
    engine: str = "scalar"

    def __call__(self, x) -> float:
        return self.many([x])[0]

    def many(self, xs) -> list[float]:
        methods = [self.method.with_params(decode(self.method, x)) for x in xs]
        return [log_ratio_loss(ours, self.paper_name) for ours in nominal_runs(self.scenarios, methods, self.engine)]


class CachedMap:
    """The `workers` of differential_evolution: evaluates a generation on a pool, caching every value.

    The cache (x as exact hex floats -> value) is saved atomically after each generation, so rerunning the
    deterministic search replays cached generations instantly. ``objective`` is the function the search
    minimises: scipy calls the map with a wrapper of its own around it, which hides :meth:`many` (and the engine),
    so the map evaluates ``objective`` itself — on lanes, a worker's share of a generation at once.
    """

    def __init__(self, path: Path, jobs: int, processes: bool, bar=None, sims_per_eval: int = 1, objective=None):
        self.path, self.jobs, self.processes, self.bar, self.sims_per_eval = path, jobs, processes, bar, sims_per_eval
        self.objective = objective
        self.cache: dict[str, float] = {}
        if path.exists():
            self.cache = read_json(path, CACHE_SCHEMA, "tuning cache", allow_nan=True)
        self.evaluations = 0
        self.best = math.inf
        self._pool = None

    @staticmethod
    def key(x) -> str:
        return ",".join(float(v).hex() for v in x)

    def __call__(self, func, iterable):
        func = func if self.objective is None else self.objective
        xs = [np.asarray(x, dtype=float) for x in iterable]
        missing = [x for x in xs if self.key(x) not in self.cache]
        if missing:
            if self._pool is None and self.jobs > 1:
                self._pool = batch.local_executor(self.jobs, self.processes)
            if getattr(func, "engine", "scalar") == "scalar":
                values = batch.map_ordered(func, missing, self.jobs, self.processes, self._pool)
            else:  # one share of the points per worker, each evaluated at once (lanes fill their blocks)
                shares = [s for s in np.array_split(np.arange(len(missing)), self.jobs) if len(s)]
                parts = [[missing[k] for k in share] for share in shares]
                values = [v for part in batch.map_ordered(func.many, parts, self.jobs, self.processes, self._pool)
                          for v in part]  # fmt: skip
            for x, v in zip(missing, values, strict=True):
                self.cache[self.key(x)] = float(v)
            atomic_write_text(self.path, json.dumps(self.cache))
        out = [self.cache[self.key(x)] for x in xs]
        self.evaluations += len(xs)
        self.best = min(self.best, *out)
        if self.bar is not None:
            self.bar.update(len(xs) * self.sims_per_eval)
            self.bar.set_postfix_str(f"best {self.best:.4g}")
        return out

    def close(self):
        if self._pool is not None:
            self._pool.shutdown()


def generations_of(budget: int, sims_per_eval: int) -> int:
    """How many whole generations a budget of simulations buys (at least one, else a one-line error)."""
    generations = budget // (POPULATION * sims_per_eval)
    if generations < 1:
        raise ValueError(f"budget {budget} is below one generation ({POPULATION * sims_per_eval} simulations)")
    return generations


def run_search(
    func, method: Method, budget: int, sims_per_eval: int, seed: int, checkpoint: Path, jobs: int, desc: str
) -> dict[str, Any]:
    """differential_evolution within `budget` simulations; returns the best values and the exact counts."""
    from scipy.optimize import differential_evolution
    from scipy.stats import qmc
    from tqdm import tqdm

    bounds = search_bounds(method)
    generations = generations_of(budget, sims_per_eval)
    checkpoint.parent.mkdir(parents=True, exist_ok=True)
    lo, hi = np.array([b[0] for b in bounds]), np.array([b[1] for b in bounds])
    init = qmc.scale(qmc.LatinHypercube(d=len(bounds), seed=seed).random(POPULATION), lo, hi)
    used = generations * POPULATION * sims_per_eval
    with tqdm(total=used, desc=desc, unit="sim", disable=None) as bar:
        mapper = CachedMap(checkpoint, jobs, batch.needs_processes([method]), bar, sims_per_eval, func)
        try:
            res = differential_evolution(
                func,
                bounds,
                init=init,
                maxiter=generations - 1,
                seed=seed,
                polish=False,
                updating="deferred",
                workers=mapper,
                tol=0.0,
                atol=0.0,
            )
        finally:
            mapper.close()
    values = decode(method, res.x)
    at_bound = [
        name
        for (name, _), xi, (b0, b1) in zip(method.search.items(), res.x, bounds, strict=True)
        if min(xi - b0, b1 - xi) <= 0.01 * (b1 - b0)
    ]
    return {
        "values": values,
        "objective": float(res.fun),
        "simulations": mapper.evaluations * sims_per_eval,
        "evaluations": mapper.evaluations,
        "generations": generations,
        "population": POPULATION,
        "budget": budget,
        "seed": seed,
        "at_bound": at_bound,
    }


def _encode(method: Method) -> np.ndarray:
    """The method's current gains as a search-space vector (first key of each entry)."""
    x = []
    for sp in method.search.values():
        section, param = sp["keys"][0].split(".", 1)
        if section == "controller" and param.startswith("params."):
            v = method.controller_params["params"][param.split(".", 1)[1]]
        else:
            v = (method.guidance_params if section == "guidance" else method.controller_params)[param]
        x.append(math.log10(v) if sp["scale"] == "log" else v)
    return np.array(x)


def _checkpoint(folder: Path, method: Method, engine: str, on, budget: int, seed: int) -> Path:
    """A search's cache file: keyed by what it searches on, and by its engine when that is not the scalar one."""
    engine = search_engine(engine)
    key = config_hash(on, method.resolved, budget, seed, *(() if engine == "scalar" else (engine,)))[:12]
    return folder / "checkpoints" / f"{method.name}-{key}.json"


def tune(
    study: Study, method: Method, budget: int, seed: int, out: Path, jobs: int, engine: str = "scalar"
) -> dict[str, Any]:
    """Tune one method on the study's training draws; writes <out>/tuned/<method>.yaml."""
    if not method.search:
        raise ValueError(f"{method.name}: its method file declares no search space")
    engine = effective_engine(study, engine)  # scalar where no run of the study can go on lanes
    folder = Path(out) / "tuned"
    checkpoint = _checkpoint(folder, method, engine, study.resolved, budget, seed)
    func = TuningObjective(study, method, engine)
    found = run_search(func, method, budget, study.runs, seed, checkpoint, jobs, f"tune {method.name}")
    default = func(_encode(method))
    tuned = method.with_params(found["values"])
    provenance = {
        "made_by": "auvbench tune",
        "tuned_from": method.name,
        "study": study.name,
        "study_hash": config_hash(study.resolved),
        "training_draws": study.runs,
        "training_seed": study.seed,
        "search_seed": seed,
        "engine": search_engine(engine),
        "budget": budget,
        "simulations": found["simulations"],
        "objective": study.objective,
        "objective_value": found["objective"],
        "default_objective_value": default,
        "gains_at_bounds": found["at_bound"],
        "auvbench_version": __version__,
    }
    description = f"{method.description} -- tuned by auvbench tune on {study.name}"
    name, label = f"{method.name}-tuned", f"{method.label}, tuned"
    path = write_method_file(tuned, folder / f"{method.name}.yaml", name, provenance, description, label)
    return {**found, "method": method.name, "file": str(path), "default_objective": default, "provenance": provenance}


def calibrate(
    method: Method,
    scenarios: tuple[Scenario, ...],
    budget: int,
    seed: int,
    out: Path,
    jobs: int,
    paper_name: str | None = None,
    engine: str = "scalar",
) -> dict[str, Any]:
    """Gains bringing a method's 8 metrics closest to the paper's; writes <out>/calibrated/<method>.yaml."""
    paper_name = paper_name or method.name
    folder = Path(out) / "calibrated"
    checkpoint = _checkpoint(folder, method, engine, [s.resolved for s in scenarios], budget, seed)
    func = CalibrationObjective(tuple(scenarios), method, paper_name, engine)
    found = run_search(func, method, budget, len(scenarios), seed, checkpoint, jobs, f"calibrate {method.name}")
    calibrated = method.with_params(found["values"])
    cells = nominal_runs(scenarios, [calibrated], engine)[0]
    provenance = {
        "made_by": "auvbench calibrate --to paper",
        "calibrated_from": method.name,
        "engine": search_engine(engine),
        "budget": budget,
        "simulations": found["simulations"],
        "search_seed": seed,
        "loss": found["objective"],
        "scenarios": [s.name for s in scenarios],
        "gains_at_bounds": found["at_bound"],
        "auvbench_version": __version__,
    }
    description = f"{method.description} -- calibrated to the paper's Tables 2-3"
    name, label = f"{method.name}-calibrated", f"{method.label}, calibrated"
    path = write_method_file(calibrated, folder / f"{method.name}.yaml", name, provenance, description, label)
    return {**found, "method": method.name, "paper_name": paper_name, "file": str(path), "cells": cells}


# ---------------------------------------------------------------------------------------- orchestration

RANK_METRICS = ("y_e_mae", "y_e_rmse", "z_e_mae", "z_e_rmse")


def heldout_study(study: Study, methods: list[Method], tuned: list[Method], runs: int, seed: int) -> Study:
    """The study that judges default and tuned gains on draws the search never saw."""
    everyone = (*methods, *tuned)
    resolved = {
        **study.resolved,
        "methods": [m.resolved for m in everyone],
        "runs": runs,
        "seed": seed,
        "reference": tuned[-1].name,
    }
    return replace(study, methods=everyone, runs=runs, seed=seed, reference=tuned[-1].name, resolved=resolved)


def tune_all(
    study: Study,
    methods: list[Method],
    budget: int,
    seed: int,
    out: Path,
    jobs: int,
    heldout_runs: int,
    heldout_seed: int,
    engine: str = "scalar",
) -> dict[str, Any]:
    """Tune every method with the same budget, then judge default and tuned gains on held-out draws (the
    searches and the held-out study on ``engine``).

    Writes <out>/tuned/summary.json; returns it, with the held-out StudyResult under "heldout_result".
    """
    from auvbench.studies.study import run_study

    if heldout_runs > 0 and heldout_seed == study.seed:
        raise ValueError("the held-out seed must differ from the training seed")
    generations_of(budget, study.runs)
    engine = effective_engine(study, engine)
    records = [tune(study, m, budget, seed, out, jobs, engine) for m in methods]
    summary: dict[str, Any] = {
        "study": study.name, "budget": budget, "seed": seed, "engine": search_engine(engine), "tuned": records
    }  # fmt: skip
    result = None
    if heldout_runs > 0:
        tuned = [load_method(r["file"]) for r in records]
        evaluation = heldout_study(study, methods, tuned, heldout_runs, heldout_seed)
        result = run_study(evaluation, out, "heldout", {}, Execution(jobs=jobs, engine=engine))
        summary["heldout"] = heldout_table(result.runs, evaluation, [m.name for m in methods], [m.name for m in tuned])
        summary["heldout_folder"] = result.record["folder"]
    write_json(Path(out) / "tuned" / "summary.json", summary)
    return {**summary, "heldout_result": result}


def _finite_or_none(stats: dict[str, Any]) -> dict[str, Any]:
    """A summary with its undefined values (NaN: every draw failed) as None, for JSON."""
    return {k: None if isinstance(v, float) and not math.isfinite(v) else v for k, v in stats.items()}


def heldout_table(df, study: Study, defaults: list[str], tuned: list[str]) -> dict[str, Any]:
    """Default vs tuned on the held-out draws: mean [CI] per metric, failure rate, peak |N|, rankings."""
    from auvbench.studies.stats import summarize

    rows = {}
    for name in (*defaults, *tuned):
        g = df[df["method"] == name]
        failed = g["diverged"].astype(bool).to_numpy()
        rows[name] = {
            m: _finite_or_none(summarize(g[m].to_numpy(), failed, seed=study.seed)) for m in (*RANK_METRICS, "peak_N")
        }

    def mean(name: str, metric: str) -> float:  # a method that failed every draw ranks last
        value = rows[name][metric]["mean"]
        return math.inf if value is None else value

    rank = {}
    for metric in RANK_METRICS:
        rank[metric] = {
            "default": sorted(defaults, key=lambda n: mean(n, metric)),
            "tuned": sorted(tuned, key=lambda n: mean(n, metric)),
        }
    return {"runs": study.runs, "seed": study.seed, "stats": rows, "rankings": rank}


def calibrate_all(
    methods: list[Method],
    scenarios: tuple[Scenario, ...],
    budget: int,
    seed: int,
    out: Path,
    jobs: int,
    engine: str = "scalar",
) -> dict[str, Any]:
    """Calibrate each method to the paper; report cells, tolerances, orderings, bounds and peak torques."""
    generations_of(budget, len(scenarios))
    records = [calibrate(m, scenarios, budget, seed, out, jobs, engine=engine) for m in methods]
    cells = []
    for r in records:
        for case, rec in r["cells"].items():
            for key, label in paper.INDICATORS:
                ref = paper.paper_value(case, r["paper_name"], key)
                ours = None if rec["diverged"] else rec[key]
                rel = None if ours is None or ref is None else ours / ref - 1.0
                cells.append(
                    {
                        "method": r["method"],
                        "case": case,
                        "indicator": label,
                        "key": key,
                        "ours": ours,
                        "paper": ref,
                        "rel_error": rel,
                    }
                )
    rels = [abs(c["rel_error"]) for c in cells if c["rel_error"] is not None]
    within = {f"{int(t * 100)}%": sum(v <= t for v in rels) for t in (0.10, 0.15, 0.25)}
    by_paper_name = {r["paper_name"]: r for r in records}
    ranked = {}
    if set(paper.PAPER_METHODS) <= set(by_paper_name):
        for case in paper.PAPER_CASES:
            recs = {m: by_paper_name[m]["cells"].get(case) for m in paper.PAPER_METHODS}
            if all(rec is not None and not rec["diverged"] for rec in recs.values()):
                ranked[case] = recs
    orderings = [
        {
            "case": row["case"],
            "indicator": row["indicator"],
            "ours": row["ours"],
            "paper": row["paper"],
            "holds": row["same_ranking"],
        }
        for row in paper.compare_rankings(ranked)
    ]
    summary = {
        "budget": budget,
        "seed": seed,
        "engine": search_engine(engine),
        "scenarios": [s.name for s in scenarios],
        "records": records,
        "cells": cells,
        "n_cells": len(cells),
        "within": within,
        "orderings": orderings,
    }
    write_json(Path(out) / "calibration.json", summary)
    return summary
