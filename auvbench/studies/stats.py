"""Statistics of Monte Carlo metrics: summaries with bootstrap confidence intervals, paired comparisons.

Definitions (so the numbers can be checked by hand):

- p95: the 95th percentile with linear interpolation (numpy's default);
- CVaR95: the mean of the worst ceil(5 % of n) values (the largest errors);
- confidence intervals: 95 % bootstrap (scipy.stats.bootstrap, BCa, 2,000 resamples, fixed seed; the
  percentile method where BCa is undefined, e.g. for constant data); for the failure rate, the Wilson
  score interval, which stays meaningful at 0 failures;
- win rate of the reference against another method: the share of paired runs where the reference's metric
  is smaller (ties count one half); the p-value is scipy.stats.wilcoxon's two-sided signed-rank test.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

N_RESAMPLES = 2000
Z95 = 1.959963984540054


def cvar(values, alpha: float = 0.95, axis: int = -1):
    """Mean of the worst ceil((1 - alpha) n) values along axis (the conditional value at risk)."""
    v = np.sort(np.asarray(values, dtype=float), axis=axis)
    n = v.shape[axis]
    k = max(1, math.ceil((1.0 - alpha) * n - 1e-12))
    return np.take(v, np.arange(n - k, n), axis=axis).mean(axis=axis)


def p95(values, axis: int = -1):
    return np.percentile(values, 95.0, axis=axis)


STATISTICS = {
    "mean": lambda v, axis=-1: np.mean(v, axis=axis),
    "median": lambda v, axis=-1: np.median(v, axis=axis),
    "p95": p95,
    "cvar95": cvar,
}


def bootstrap_ci(values, statistic, seed: int = 0) -> tuple[float, float]:
    """95 % bootstrap interval of a statistic of one sample (BCa, else percentile)."""
    from scipy.stats import bootstrap

    v = np.asarray(values, dtype=float)
    if v.size < 2:
        return (math.nan, math.nan)
    for method in ("BCa", "percentile"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = bootstrap(
                (v,),
                statistic,
                n_resamples=N_RESAMPLES,
                confidence_level=0.95,
                method=method,
                vectorized=True,
                axis=-1,
                rng=np.random.default_rng(seed),
            )
        lo, hi = float(res.confidence_interval.low), float(res.confidence_interval.high)
        if math.isfinite(lo) and math.isfinite(hi):
            return lo, hi
    return (math.nan, math.nan)


def wilson(failures: int, n: int) -> tuple[float, float]:
    """95 % Wilson score interval of a proportion failures / n."""
    if n == 0:
        return (math.nan, math.nan)
    p = failures / n
    denom = 1.0 + Z95**2 / n
    centre = (p + Z95**2 / (2 * n)) / denom
    half = Z95 * math.sqrt(p * (1 - p) / n + Z95**2 / (4 * n * n)) / denom
    # at 0 (or n) failures the bound is exactly 0 (or 1); the formula leaves round-off there
    low = 0.0 if failures == 0 else max(0.0, centre - half)
    high = 1.0 if failures == n else min(1.0, centre + half)
    return (low, high)


def summarize(values, failed, seed: int = 0) -> dict[str, float]:
    """Mean, std, median, p95, CVaR95 (with CIs) of the values of the runs that did not fail, and the
    failure rate (with its Wilson interval) over all runs."""
    values = np.asarray(values, dtype=float)
    failed = np.asarray(failed, dtype=bool)
    ok = values[~failed]
    out: dict[str, float] = {"n": int(values.size), "n_ok": int(ok.size)}
    out["failure_rate"] = float(failed.mean()) if failed.size else math.nan
    out["failure_rate_ci_low"], out["failure_rate_ci_high"] = wilson(int(failed.sum()), int(failed.size))
    out["std"] = float(np.std(ok, ddof=1)) if ok.size > 1 else math.nan
    for name, fn in STATISTICS.items():
        out[name] = float(fn(ok)) if ok.size else math.nan
        out[f"{name}_ci_low"], out[f"{name}_ci_high"] = bootstrap_ci(ok, fn, seed) if ok.size else (math.nan,) * 2
    return out


def paired(reference, other) -> dict[str, float]:
    """Win rate of the reference (smaller is better) and the Wilcoxon signed-rank p-value over paired runs."""
    from scipy.stats import wilcoxon

    ref, oth = np.asarray(reference, dtype=float), np.asarray(other, dtype=float)
    ok = np.isfinite(ref) & np.isfinite(oth)
    ref, oth = ref[ok], oth[ok]
    out = {"n_pairs": int(ref.size)}
    if ref.size == 0:
        return {**out, "win_rate": math.nan, "median_difference": math.nan, "wilcoxon_p": math.nan}
    out["win_rate"] = float(np.mean((ref < oth) + 0.5 * (ref == oth)))
    out["median_difference"] = float(np.median(ref - oth))
    if np.all(ref == oth) or ref.size < 2:
        out["wilcoxon_p"] = math.nan
    else:
        out["wilcoxon_p"] = float(wilcoxon(ref, oth).pvalue)
    return out
