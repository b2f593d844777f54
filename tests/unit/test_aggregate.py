"""The aggregate statistics (auvbench.studies.aggregate) on hand-computed arrays, and their properties."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from auvbench.studies.aggregate import (
    LOCATIONS,
    SCORE_FLOOR,
    TAUS,
    equal_family_weights,
    iqm,
    normalised_scores,
    performance_profile,
    probability_of_improvement,
    reached_fraction,
    score_distribution,
    stratified_bootstrap_ci,
    wins,
)


def test_iqm_is_the_mean_of_the_middle_half():
    assert iqm([1, 2, 3, 4, 5, 6, 7, 8]) == pytest.approx((3 + 4 + 5 + 6) / 4)  # drops 1, 2 and 7, 8
    assert iqm([10, 0, 0, 0]) == pytest.approx(0.0)  # one outlier of four is trimmed
    assert iqm([1.0, 2.0, 3.0, 100.0, -100.0, 4.0, 5.0, 6.0]) == pytest.approx((2 + 3 + 4 + 5) / 4)
    assert math.isnan(iqm([]))
    rows = iqm(np.array([[1, 2, 3, 4, 5, 6, 7, 8], [8, 8, 8, 8, 0, 0, 0, 0]]), axis=1)
    assert rows.tolist() == pytest.approx([4.5, 4.0])  # along an axis: one IQM per row


def test_wins_and_probability_of_improvement_by_hand():
    a, b = [1.0, 2.0, 3.0, math.inf], [2.0, 2.0, 1.0, math.inf]
    assert list(wins(a, b)) == [1.0, 0.5, 0.0, 0.5]  # lower error wins; both failed: a tie
    assert probability_of_improvement(a, b) == pytest.approx(2.0 / 4)
    assert probability_of_improvement([1.0, math.inf], [math.inf, 1.0]) == pytest.approx(0.5)


@settings(max_examples=50)
@given(st.lists(st.tuples(st.floats(0, 10), st.floats(0, 10)), min_size=1, max_size=30))
def test_probability_of_improvement_is_complementary(pairs):
    a, b = np.array(pairs).T
    assert probability_of_improvement(a, b) + probability_of_improvement(b, a) == pytest.approx(1.0)


def test_performance_profile_by_hand():
    # three draws, two methods: ratios to the best are (1, 2), (1.5, 1), (1, inf: B failed)
    e = np.array([[1.0, 2.0], [3.0, 2.0], [4.0, math.inf]])
    prof = performance_profile(e, taus=[1.0, 1.5, 2.0, 10.0])
    assert prof[0].tolist() == pytest.approx([2 / 3, 1.0, 1.0, 1.0])
    assert prof[1].tolist() == pytest.approx([1 / 3, 1 / 3, 2 / 3, 2 / 3])
    both_failed = performance_profile(np.array([[math.inf, math.inf]]), taus=[10.0])
    assert both_failed.tolist() == [[0.0], [0.0]]
    assert performance_profile(np.array([[0.0, 1.0]]), taus=[10.0]).tolist() == [[1.0], [0.0]]


@settings(max_examples=50)
@given(st.lists(st.lists(st.floats(0.01, 10), min_size=3, max_size=3), min_size=1, max_size=20))
def test_profiles_are_monotone_and_some_method_is_best_on_each_draw(rows):
    prof = performance_profile(np.array(rows))
    assert np.all(np.diff(prof, axis=1) >= 0.0)
    assert prof[:, 0].sum() >= 1.0 - 1e-12  # at tau = 1 the best of each draw counts (ties count twice)
    assert TAUS[0] == 1.0 and TAUS[-1] == 10.0


def test_normalised_scores_by_hand():
    s = normalised_scores([0.0, 0.5, 1.0, 2.0, 3.0, math.inf], 1.0)
    assert s.tolist() == [1.0, 0.5, 0.0, -1.0, -1.0, -1.0]  # floored at twice the worst baseline; failed: floor
    assert SCORE_FLOOR == -1.0
    assert normalised_scores([0.5], 2.0).tolist() == [0.75]
    with pytest.raises(ValueError):
        normalised_scores([1.0], 0.0)


def test_stratified_bootstrap_keeps_each_stratum_size_and_brackets_the_point():
    a, b = np.array([1.0, 2.0, 3.0]), np.array([10.0, 20.0])
    point, low, high = stratified_bootstrap_ci([a, b], LOCATIONS["mean"], reps=500, seed=3)
    assert point == pytest.approx(np.mean([1, 2, 3, 10, 20]))
    assert low <= point <= high
    # each resample keeps 3 values of a and 2 of b: the mean can never fall below (3*1 + 2*10) / 5
    assert low >= (3 * 1.0 + 2 * 10.0) / 5 - 1e-12 and high <= (3 * 3.0 + 2 * 20.0) / 5 + 1e-12
    assert stratified_bootstrap_ci([a, b], LOCATIONS["mean"], reps=500, seed=3) == (point, low, high)  # seeded
    constant = stratified_bootstrap_ci([np.ones(4), 2 * np.ones(3)], iqm, reps=200)
    assert constant[1] == constant[2] == pytest.approx(constant[0])


def test_stratified_bootstrap_of_every_location_brackets_its_point():
    rng = np.random.default_rng(1)
    strata = [rng.normal(0.0, 1.0, 30), rng.normal(5.0, 2.0, 20)]
    for name, fn in LOCATIONS.items():
        point, low, high = stratified_bootstrap_ci(strata, fn, reps=400, seed=0)
        assert low <= point <= high, name
        assert point == pytest.approx(float(fn(np.concatenate(strata)[None, :], axis=1)[0])), name
    assert all(math.isnan(v) for v in stratified_bootstrap_ci([np.zeros(0)], LOCATIONS["mean"]))


def test_equal_family_weights_by_hand():
    w = equal_family_weights([2, 4])
    assert w.tolist() == pytest.approx([0.25, 0.25, 0.125, 0.125, 0.125, 0.125])
    # the weighted mean of the wins is the mean over families of each family's mean
    wins_ = np.array([1.0, 0.0, 1.0, 1.0, 1.0, 0.0])
    assert float(wins_ @ w) == pytest.approx((0.5 + 0.75) / 2)


def test_reached_fraction_by_hand():
    times = [[0.0, 10.0, math.inf], [5.0, math.inf, math.inf]]  # 2 runs x 3 targets
    assert reached_fraction(times, [0.0, 5.0, 9.9, 10.0, 1e9]).tolist() == pytest.approx(
        [1 / 6, 2 / 6, 2 / 6, 3 / 6, 3 / 6]
    )
    assert np.isnan(reached_fraction([], [1.0])).all()


@settings(max_examples=50)
@given(st.lists(st.one_of(st.floats(0, 300), st.just(math.inf)), min_size=1, max_size=40))
def test_reached_fraction_is_a_monotone_ecdf(times):
    grid = np.linspace(0.0, 300.0, 31)
    f = reached_fraction(times, grid)
    assert np.all(np.diff(f) >= 0.0) and 0.0 <= f[0] and f[-1] <= 1.0
    assert f[-1] == pytest.approx(np.mean(np.isfinite(times)))


def test_score_distribution_by_hand_and_its_band():
    # two families: scores (1, 0.5, -1: a failure) and (0,): above -0.5 are 3 of 4, above 0.25 two, above 0.75 one
    strata = [np.array([1.0, 0.5, SCORE_FLOOR]), np.array([0.0])]
    fraction, low, high = score_distribution(strata, taus=[-0.5, 0.25, 0.75, 1.0], reps=500, seed=3)
    assert fraction.tolist() == [0.75, 0.5, 0.25, 0.0]  # "exceeds": a perfect score is not above 1
    assert np.all(low <= fraction) and np.all(fraction <= high) and np.all((0 <= low) & (high <= 1))
    # the single-run family is resampled to itself: the fraction above -0.5 moves only by the first family
    assert low[0] >= 0.25 and high[0] <= 1.0
    same = score_distribution(strata, taus=[-0.5, 0.25, 0.75, 1.0], reps=500, seed=3)
    assert all(np.array_equal(a, b) for a, b in zip(same, (fraction, low, high), strict=True))  # seeded
    empty = score_distribution([np.zeros(0)], taus=[0.0])
    assert all(np.isnan(x).all() for x in empty)


@settings(max_examples=30)
@given(st.lists(st.lists(st.floats(-1, 1), min_size=1, max_size=8), min_size=1, max_size=4))
def test_score_distributions_fall_with_tau(strata):
    fraction, low, high = score_distribution([np.array(g) for g in strata], reps=50, seed=0)
    assert np.all(np.diff(fraction) <= 0.0) and np.all(np.diff(low) <= 1e-12) and np.all(np.diff(high) <= 1e-12)
