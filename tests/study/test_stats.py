"""Statistics of studies against hand-computed values."""

import math

import numpy as np
import pytest

from auvbench.studies.stats import cvar, p95, paired, summarize, wilson


def test_cvar_is_the_mean_of_the_worst_five_percent():
    assert cvar(np.arange(1.0, 21.0)) == 20.0  # ceil(0.05 * 20) = 1 worst value
    assert cvar(np.arange(1.0, 41.0)) == 39.5  # the worst 2 of 40
    assert cvar(np.arange(1.0, 201.0)) == pytest.approx(np.mean(np.arange(191.0, 201.0)))  # worst 10 of 200
    assert cvar([3.0, 1.0, 2.0]) == 3.0


def test_p95_linear_interpolation():
    assert p95(np.arange(1.0, 21.0)) == pytest.approx(19.05)  # 1 + 0.95 * 19


def test_summary_on_a_small_array():
    s = summarize([1.0, 2.0, 3.0, 4.0, 100.0], [False, False, False, False, True], seed=1)
    assert s["n"] == 5 and s["n_ok"] == 4 and s["failure_rate"] == 0.2
    assert s["mean"] == 2.5 and s["median"] == 2.5
    assert s["std"] == pytest.approx(math.sqrt(5.0 / 3.0))  # sample std of 1, 2, 3, 4
    assert s["cvar95"] == 4.0 and s["p95"] == pytest.approx(3.85)
    assert s["mean_ci_low"] <= 2.5 <= s["mean_ci_high"]
    assert s["failure_rate_ci_low"] < 0.2 < s["failure_rate_ci_high"]


def test_bootstrap_is_reproducible_and_handles_constant_data():
    a = summarize(np.linspace(0, 1, 50), np.zeros(50, bool), seed=3)
    b = summarize(np.linspace(0, 1, 50), np.zeros(50, bool), seed=3)
    assert a == b
    c = summarize(np.full(10, 0.5), np.zeros(10, bool))
    assert c["mean_ci_low"] == c["mean_ci_high"] == 0.5


def test_wilson_interval_by_hand():
    lo, hi = wilson(0, 200)
    assert lo == 0.0 and hi == pytest.approx(1.959963984540054**2 / (200 + 1.959963984540054**2))
    lo, hi = wilson(10, 100)
    assert (lo, hi) == pytest.approx((0.0552, 0.1744), abs=1e-4)  # the textbook value for 10/100


def test_paired_win_rate_and_wilcoxon():
    r = paired([1.0, 2.0, 3.0, 4.0, 5.0], [2.0, 3.0, 4.0, 5.0, 1.0])
    assert r["n_pairs"] == 5 and r["win_rate"] == 0.8 and r["median_difference"] == -1.0
    assert r["wilcoxon_p"] == pytest.approx(0.75)  # exact two-sided test, signed ranks (1, 1, 1, 1, 4)
    r = paired([1.0, math.nan, 2.0], [1.0, 3.0, 1.0])
    assert r["n_pairs"] == 2 and r["win_rate"] == 0.25  # a tie counts one half; the failed pair is dropped
