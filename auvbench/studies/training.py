"""Training a policy controller (:mod:`auvbench.model.control.policy`) by evolution strategies on a study's
training draws, with the budget counted as `auvbench tune` counts it, and a held-out evaluation.

The search is OpenAI-ES (Salimans et al. 2017, "Evolution strategies as a scalable alternative to
reinforcement learning"), written here on numpy: per generation, ``POPULATION / 2`` Gaussian directions of
the flat weights, each evaluated both ways (antithetic pairs) at ``SIGMA``, their objectives turned into
centred ranks, the resulting gradient estimate taken by Adam. Chosen over CMA-ES (the ``cma`` package) because
its cost per generation is linear in the number of weights (a few hundred here, where CMA-ES adapts a full
covariance matrix), it needs no new dependency, and a generation is one batch of independent rollouts, as
a `tune` generation is. The network's mean is evaluated too at each generation (the training curve); the
policy kept is the mean with the best training objective.

The objective is the study's (`objective:` of the study file, as `auvbench tune` minimises it: the mean over
the training draws of the listed metrics, with its divergence and torque penalties) with two additions that
the tuned laws do not need. A failed draw costs its divergence penalty again times the share of the duration
it did not survive (a network that starts from its seeded weights fails every draw, and the constant
penalty alone would leave the search nothing to rank). And a progress term, since the paper's laws hold the
surge speed u_d and a network need not: ``PROGRESS_WEIGHT`` x the shortfall of the path length the virtual
target covered (to the end, or to the failure) against u_d x the duration (:func:`progress`); without it a
vehicle that stays where it starts has no path error (the virtual target of eq. 15 waits for it).

Every evaluation is cached on disk after each generation (keyed by the sha256 of the weights); the search is
deterministic given its seed, so rerunning the same command replays the cached generations and goes on
where an interrupted one stopped.
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from auvbench.config import Method, Study, config_hash, load_method, write_method_file
from auvbench.core.io import atomic_write_text, write_json
from auvbench.core.layout import ix
from auvbench.model.control.policy import write_weights
from auvbench.model.paths import sample_path
from auvbench.model.registry import BACKSTEPPING_DEFAULTS
from auvbench.runs.runner import NonPhysicalPlant, outcome, prepare
from auvbench.studies.execution import Execution
from auvbench.studies.study import draw_conditions, plant_keys
from auvbench.studies.tuning import CachedMap, _record, heldout_study, heldout_table, objective_value

POPULATION = 16  # directions x 2 per generation, as tune's population (the mean is evaluated besides)
SIGMA = 0.05  # the search's noise on each weight
LEARNING_RATE = 0.02  # Adam's step
PROGRESS_WEIGHT = 10.0  # objective units (m of RMSE) per unit of progress shortfall
#: The simulations per law of the committed tunings (Makefile: make tune): the equal-budget mark of the curve
#: and of the report's finding.
TUNE_BUDGET = 1024
CRUISE = BACKSTEPPING_DEFAULTS["u_d"]  # m/s: the surge speed the paper's laws hold
#: The objective's definition, in every checkpoint's key (a cache of another objective is not replayed).
OBJECTIVE = "study objective + graded failure + progress (1)"


def progress(study: Study, s0: float, s1: float, seconds: float) -> float:
    """The path length from s0 to s1 (the virtual target's travel) over u_d x ``seconds``."""
    sc = study.scenario
    if not (math.isfinite(s0) and math.isfinite(s1)) or seconds <= 0.0:
        return 0.0
    pts = sample_path(sc.path_type, sc.path_params, np.linspace(s0, s1, 400))
    length = float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1))) * (1.0 if s1 >= s0 else -1.0)
    return length / (CRUISE * seconds)


@dataclass(frozen=True)
class PolicyObjective:
    """f(weights) of one policy method on the training draws of a study (picklable, for process pools)."""

    study: Study
    method: Method
    engine: str = "scalar"  # a policy runs under sampled control: the scalar engine

    def __call__(self, x) -> float:
        return self.evaluate(x)["objective"]

    def evaluate(self, x) -> dict[str, float]:
        """The objective of weights x, with its two parts: the study's objective and the mean shortfall."""
        from auvbench.sim import engine

        st, method = self.study, self.method.with_policy(x)
        records, shortfall, early = [], 0.0, 0.0
        limits = st.scenario.resolved["vehicle"].get("actuator_limits")
        for k in range(st.runs):
            try:
                inp = prepare(st.scenario, method, draw_conditions(st, k), None, plant_keys(st), store=False, run=k)
            except NonPhysicalPlant:
                records.append({"diverged": True})
                shortfall, early = shortfall + 1.0, early + 1.0
                continue
            out = engine.simulate(inp)
            result = outcome(out, missing=math.nan, inp=inp)
            records.append(_record(result))
            s0, s1 = float(out.states[0, ix.s]), float(out.states[out.n_stored - 1, ix.s])
            shortfall += max(0.0, 1.0 - progress(st, s0, s1, st.scenario.duration))
            if result["diverged"]:
                early += 1.0 - result["t_diverged"] / st.scenario.duration
        study_value = objective_value(records, st.objective, limits)
        mean_shortfall = shortfall / st.runs
        return {
            "objective": study_value + PROGRESS_WEIGHT * mean_shortfall,
            "study": study_value,
            "shortfall": mean_shortfall,
        }


class WeightsCache(CachedMap):
    """The tuning cache keyed by the sha256 of the weights (a few hundred of them per point)."""

    @staticmethod
    def key(x) -> str:
        return hashlib.sha256(np.ascontiguousarray(x, dtype=np.float64).tobytes()).hexdigest()[:24]


def generations_of(budget: int, runs: int) -> int:
    """Whole generations a budget of simulations buys: (POPULATION + 1) x runs each (at least one)."""
    per = (POPULATION + 1) * runs
    if budget // per < 1:
        raise ValueError(
            f"budget {budget} is below one generation ({per} simulations: {POPULATION + 1} x {runs} draws)"
        )
    return budget // per


def centred_ranks(f: np.ndarray) -> np.ndarray:
    """Ranks of f scaled to [-0.5, 0.5] (ties broken by position): the fitness shaping of OpenAI-ES."""
    ranks = np.empty(len(f))
    ranks[np.argsort(f, kind="stable")] = np.arange(len(f))
    return ranks / (len(f) - 1) - 0.5


def search(func: PolicyObjective, theta0: np.ndarray, budget: int, seed: int, checkpoint: Path, jobs: int, desc: str):
    """OpenAI-ES from ``theta0`` within ``budget`` simulations (module docstring); the best mean and the curve."""
    from tqdm import tqdm

    runs = func.study.runs
    generations = generations_of(budget, runs)
    rng = np.random.default_rng(seed)
    theta = np.array(theta0, dtype=np.float64)
    m, v = np.zeros_like(theta), np.zeros_like(theta)
    b1, b2, half = 0.9, 0.999, POPULATION // 2
    curve, best, best_value = [], theta.copy(), math.inf
    checkpoint.parent.mkdir(parents=True, exist_ok=True)
    with tqdm(total=generations * (POPULATION + 1) * runs, desc=desc, unit="sim", disable=None) as bar:
        mapper = WeightsCache(checkpoint, jobs, True, bar, runs, func)
        try:
            for g in range(generations):
                eps = rng.standard_normal((half, theta.size))
                points = [*(theta + SIGMA * eps), *(theta - SIGMA * eps), theta.copy()]
                f = np.array(mapper(func, points))
                f_pop = np.where(np.isfinite(f[:-1]), f[:-1], np.inf)
                if f[-1] < best_value:
                    best, best_value = theta.copy(), float(f[-1])
                curve.append({"generation": g, "simulations": (g + 1) * (POPULATION + 1) * runs,
                              "mean": float(f[-1]), "best_direction": float(f_pop.min())})  # fmt: skip
                r = centred_ranks(f_pop)
                grad = (r[:half] - r[half:]) @ eps / (POPULATION * SIGMA)  # d objective / d theta, estimated
                m = b1 * m + (1 - b1) * grad
                v = b2 * v + (1 - b2) * grad**2
                theta = theta - LEARNING_RATE * (m / (1 - b1 ** (g + 1))) / (np.sqrt(v / (1 - b2 ** (g + 1))) + 1e-8)
        finally:
            mapper.close()
    return {
        "weights": best,
        "objective": best_value,
        "curve": curve,
        "generations": generations,
        "population": POPULATION,
        "simulations": mapper.evaluations * runs,
        "budget": budget,
        "seed": seed,
    }


def _checkpoint(folder: Path, method: Method, study: Study, budget: int, seed: int) -> Path:
    search = ("openai-es", POPULATION, SIGMA, LEARNING_RATE, OBJECTIVE, PROGRESS_WEIGHT)
    key = config_hash(study.resolved, method.resolved, budget, seed, *search)
    return folder / "checkpoints" / f"{method.name}-{key[:12]}.json"


def train(
    study: Study,
    method: Method,
    budget: int,
    seed: int,
    out: Path,
    jobs: int,
    heldout_runs: int,
    heldout_seed: int,
    against: list[Method] = (),
) -> dict[str, Any]:
    """Train a policy method on the study's training draws; write <out>/learned/<name>.{yaml,npz}, its curve
    and summary.json; judge it beside the study's methods (and ``against``) on held-out draws."""
    from auvbench._version import __version__
    from auvbench.studies.study import run_study

    if method.policy is None:
        raise ValueError(f"{method.name}: controller.type is '{method.controller}'; `train` trains a 'policy'")
    if heldout_runs > 0 and heldout_seed == study.seed:
        raise ValueError("the held-out seed must differ from the training seed")
    generations_of(budget, study.runs)
    folder = Path(out) / "learned"
    func = PolicyObjective(study, method)
    checkpoint = _checkpoint(folder, method, study, budget, seed)
    found = search(func, np.array(method.policy.weights), budget, seed, checkpoint, jobs, f"train {method.name}")
    name = f"{method.name}-{study.name}"
    weights = write_weights(folder / f"{name}.npz", found["weights"], method.policy.sizes)
    final = func.evaluate(found["weights"])
    start = func.evaluate(np.array(method.policy.weights))
    provenance = {
        "made_by": "auvbench train",
        "trained_from": method.name,
        "study": study.name,
        "study_hash": config_hash(study.resolved),
        "training_draws": study.runs,
        "training_seed": study.seed,
        "search": {
            "kind": "openai-es",
            "population": POPULATION,
            "sigma": SIGMA,
            "learning_rate": LEARNING_RATE,
            "seed": seed,
        },  # fmt: skip
        "budget": budget,
        "simulations": found["simulations"],
        "generations": found["generations"],
        "objective": study.objective,
        "progress_weight": PROGRESS_WEIGHT,
        "objective_value": final["objective"],
        "initial_objective_value": start["objective"],
        "weights_sha256": hashlib.sha256(np.ascontiguousarray(found["weights"])).hexdigest(),
        "auvbench_version": __version__,
    }
    trained = method.with_policy(found["weights"])
    trained = _with_weights_file(trained, weights.name)
    description = f"{method.description} -- trained by auvbench train on {study.name}"
    label = f"{method.label} ({study.scenario.name})"
    path = write_method_file(trained, folder / f"{name}.yaml", name, provenance, description, label)
    curve_path = folder / f"{name}-curve.csv"
    rows = [f"{c['generation']},{c['simulations']},{c['mean']!r},{c['best_direction']!r}\n" for c in found["curve"]]
    atomic_write_text(curve_path, "generation,simulations,mean,best_direction\n" + "".join(rows))
    summary: dict[str, Any] = {
        "study": study.name,
        "method": method.name,
        "file": str(path),
        "weights": str(weights),
        "curve": str(curve_path),
        "training": {k: final[k] for k in ("objective", "study", "shortfall")},
        "initial": {k: start[k] for k in ("objective", "study", "shortfall")},
        **{k: found[k] for k in ("generations", "population", "simulations", "budget", "seed")},
        "provenance": provenance,
    }
    result = None
    if heldout_runs > 0:
        learned = load_method(path)
        others = [*study.methods, *against]
        evaluation = heldout_study(study, others, [learned], heldout_runs, heldout_seed)
        result = run_study(evaluation, out, "heldout", {}, Execution(jobs=jobs, engine="scalar"))
        summary["heldout"] = heldout_table(result.runs, evaluation, [m.name for m in others], [learned.name])
        summary["heldout_folder"] = result.record["folder"]
    write_json(folder / f"{name}-summary.json", summary)
    return {**summary, "heldout_result": result, "curve_rows": found["curve"]}


def _with_weights_file(method: Method, filename: str) -> Method:
    """The method with its controller's `weights` naming ``filename`` (beside the method file written)."""
    from dataclasses import replace

    return replace(method, controller_spec=method.controller_spec.model_copy(update={"weights": filename}))
