"""Aggregate statistics across runs and scenario families, as benchmarks of neighbouring fields report them.

Definitions (errors: lower is better; a failed run has an infinite error):

- interquartile mean (IQM): the mean of the middle 50 % of the values, scipy.stats.trim_mean(x, 0.25)
  (Agarwal et al., "Deep RL at the edge of the statistical precipice", NeurIPS 2021 — rliable);
- stratified bootstrap: resample the runs of each stratum (a scenario family) with replacement, separately,
  and recompute the statistic on the union; the 95 % interval is the 2.5 and 97.5 percentiles (rliable);
- probability of improvement of A over B on paired draws: P(A beats B) = mean over draws of
  1[a < b] + 1/2 1[a = b] (both failed: a tie); over a suite, every family weighs the same (the mean over
  families of the per-family means, as rliable averages over tasks: equal_family_weights);
- performance profile of a method at tau: the fraction of draws on which its error is within tau times the
  best method's error on that draw (Dolan and More, Math. Program. 2002);
- normalised score of an error e in a family: max(1 - e / w, -1), w the largest mean error of the family's
  baseline methods over their finished runs (1: zero error, 0: as bad as the worst baseline on average,
  -1: twice as bad or worse, and every failed run), so that every statistic of the scores stays finite;
- fixed-target ECDF (COCO, Hansen et al. 2021): the fraction of (run, target) pairs reached by time t;
- score distribution of a method at tau (rliable's performance profile of scores): the fraction of its runs
  whose normalised score exceeds tau, with a stratified-bootstrap band.

The suite's scoreboard (auvbench.studies.scoreboard) is built on these; this module holds the definitions, tested
against hand-computed values in tests/unit/test_aggregate.py. rliable itself is not a dependency: its
definitions are a few lines of numpy/scipy, and rliable 1.2.0 installs ten more packages (arch, statsmodels,
seaborn, ...) whose bootstrap module then fails at import with pandas 3 (arch 7.2.0: a TypeError in
deprecate_kwarg; checked 2026-12-15). Checked against rliable.metrics on 200 random (runs x tasks) matrices:
our IQM of the pooled scores equals aggregate_iqm exactly. rliable's probability of improvement compares every
run of X with every run of Y (unpaired, Mann-Whitney); ours compares the two methods on the same draw, as the
suite's draws are paired.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

TAUS = np.linspace(1.0, 10.0, 91)  # the performance profile's grid


def iqm(values, axis: int = -1):
    """Interquartile mean: the mean of the values between the 25th and 75th percentiles (trimmed 25 % each
    side, scipy.stats.trim_mean), along ``axis``; NaN for no values."""
    from scipy.stats import trim_mean

    x = np.asarray(values, dtype=float)
    if x.size == 0:
        return float("nan")
    out = trim_mean(x, 0.25, axis=axis)
    return float(out) if np.ndim(out) == 0 else out


def _mean(x, axis: int = -1):
    return np.mean(x, axis=axis)


def _median(x, axis: int = -1):
    return np.median(x, axis=axis)


#: The location statistics the scoreboard reports, each of the form statistic(x, axis).
LOCATIONS = {"mean": _mean, "median": _median, "iqm": iqm}


def stratified_bootstrap_ci(
    strata: Sequence[np.ndarray],
    statistic: Callable[..., Any],
    reps: int = 2000,
    seed: int = 0,
    level: float = 0.95,
) -> tuple[float, float, float]:
    """(statistic of the union, low, high): the percentile interval of ``statistic(x, axis)`` over ``reps``
    stratified bootstrap resamples (each stratum resampled with replacement to its own size; the resamples
    are drawn together as one (reps, n) array, stratum by stratum in the given order, from ``seed``)."""
    groups = [np.asarray(g, dtype=float) for g in strata if len(g)]
    if not groups:
        return float("nan"), float("nan"), float("nan")
    point = float(statistic(np.concatenate(groups)[None, :], axis=1)[0])
    draws = np.asarray(statistic(_resamples(groups, reps, seed), axis=1), dtype=float)
    low, high = np.percentile(draws, _tails(level))
    return point, float(low), float(high)


def _resamples(groups: list[np.ndarray], reps: int, seed: int) -> np.ndarray:
    """(reps, n): ``reps`` stratified bootstrap resamples of the union of ``groups``, each group resampled with
    replacement to its own size, drawn together group by group in the given order from ``seed``."""
    rng = np.random.default_rng(seed)
    return np.concatenate([g[rng.integers(0, g.size, (reps, g.size))] for g in groups], axis=1)


def _tails(level: float) -> list[float]:
    """The percentiles of a two-sided percentile interval at ``level``."""
    tail = 100.0 * (1.0 - level) / 2.0
    return [tail, 100.0 - tail]


def equal_family_weights(sizes: Sequence[int]) -> np.ndarray:
    """Weights that give each stratum the same total weight (1 / (n_f F) per value), in stratum order."""
    sizes = [s for s in sizes if s]
    return np.concatenate([np.full(s, 1.0 / (s * len(sizes))) for s in sizes]) if sizes else np.zeros(0)


def wins(a, b) -> np.ndarray:
    """Per paired draw: 1 where error a < b, 1/2 where equal (both failed included), 0 where a > b."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return np.where(a < b, 1.0, np.where(a == b, 0.5, 0.0))


def probability_of_improvement(a, b) -> float:
    """P(A beats B) on paired draws (see the module's definition)."""
    w = wins(a, b)
    return float(w.mean()) if w.size else float("nan")


def performance_profile(errors, taus=TAUS) -> np.ndarray:
    """(n_methods, n_taus): per method, the fraction of draws (rows of ``errors``, one column per method) on
    which its error is within tau times the best error of that draw. A draw whose best error is 0 counts a
    method within every tau only if its own error is 0; a draw on which every method failed counts for none."""
    e = np.asarray(errors, dtype=float)
    best = e.min(axis=1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):  # inf / inf on draws where every method failed
        ratio = np.where(best > 0.0, e / np.where(best > 0.0, best, 1.0), np.where(e == 0.0, 1.0, np.inf))
    ratio = np.where(np.isfinite(best), ratio, np.inf)
    return np.array([[float(np.mean(ratio[:, j] <= t)) for t in taus] for j in range(e.shape[1])])


#: The floor of a normalised score: twice the worst baseline's mean error, or a failed run.
SCORE_FLOOR = -1.0


def normalised_scores(errors, worst_baseline_mean: float) -> np.ndarray:
    """max(1 - e / w, SCORE_FLOOR) per run (w: the family's largest mean error among the baselines); a failed
    run (e = inf) scores the floor."""
    e = np.asarray(errors, dtype=float)
    if not worst_baseline_mean > 0.0:
        raise ValueError(f"normalised_scores: the worst baseline mean must be > 0, got {worst_baseline_mean}")
    return np.maximum(1.0 - e / worst_baseline_mean, SCORE_FLOOR)


#: The thresholds of a score distribution: the whole range of a normalised score.
SCORE_TAUS = np.linspace(SCORE_FLOOR, 1.0, 41)


def score_distribution(
    strata: Sequence[np.ndarray], taus=SCORE_TAUS, reps: int = 2000, seed: int = 0, level: float = 0.95
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(fraction, low, high), each one value per tau: the fraction of the pooled runs whose normalised score
    exceeds tau, and the percentile band of that fraction over ``reps`` stratified bootstrap resamples (each
    stratum resampled to its own size, as stratified_bootstrap_ci does)."""
    taus = np.asarray(taus, dtype=float)
    groups = [np.asarray(g, dtype=float) for g in strata if len(g)]
    if not groups:
        return (np.full(taus.size, np.nan),) * 3
    fraction = np.mean(np.concatenate(groups)[:, None] > taus, axis=0)
    samples = _resamples(groups, reps, seed)
    per_rep = np.stack([np.mean(samples > t, axis=1) for t in taus], axis=1)  # (reps, taus)
    low, high = np.percentile(per_rep, _tails(level), axis=0)
    return fraction, low, high


def reached_fraction(times, grid) -> np.ndarray:
    """The ECDF of fixed-target times (COCO): per t of ``grid``, the fraction of the (run, target) pairs whose
    time is <= t (a target never reached has time inf and never counts)."""
    t = np.sort(np.asarray(times, dtype=float).ravel())
    if t.size == 0:
        return np.full(len(grid), np.nan)
    return np.searchsorted(t, np.asarray(grid, dtype=float), side="right") / t.size
