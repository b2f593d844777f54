"""Piecewise schedules (eqs 38-40)."""

import math

import numpy as np
import pytest

from auvbench.model import environment as env


def _table():
    return env.pack(
        {
            "current.u": (
                env.Piece(0.0, (env.Term("sin", 0.2, 0.3),)),
                env.Piece(100.0, (env.Term("cos", 0.3, 0.5),)),
                env.Piece(200.0, (env.Term("cos", 0.15, 0.1), env.Term("const", 0.05))),
            ),
            "disturbance.q": env.constant(0.4),
        }
    )


def test_eq39_u_piecewise():
    tab = _table()
    assert env.schedule_value(tab, env.CUR_U, 50.0, 50.0) == pytest.approx(0.2 * math.sin(15.0))
    assert env.schedule_value(tab, env.CUR_U, 150.0, 150.0) == pytest.approx(0.3 * math.cos(75.0))
    assert env.schedule_value(tab, env.CUR_U, 250.0, 250.0) == pytest.approx(0.15 * math.cos(25.0) + 0.05)


def test_piece_chosen_by_t_piece_so_a_step_ending_on_a_switch_keeps_its_piece():
    tab = _table()
    # the last stage of the step [99.99, 100] is evaluated at t = 100 with the step's midpoint
    assert env.schedule_value(tab, env.CUR_U, 100.0, 99.995) == pytest.approx(0.2 * math.sin(30.0))
    assert env.schedule_value(tab, env.CUR_U, 100.0, 100.005) == pytest.approx(0.3 * math.cos(50.0))


def test_missing_channels_are_zero_and_constants_hold():
    tab = _table()
    assert env.schedule_value(tab, env.DIST_R, 12.0, 12.0) == 0.0
    assert env.schedule_value(tab, env.DIST_Q, 12.0, 12.0) == 0.4


def test_phase_is_added_inside_the_sinusoid():
    tab = env.pack({"thrust.X": (env.Piece(0.0, (env.Term("sin", 2.0, 0.5, 0.25),)),)})
    assert env.schedule_value(tab, env.THR_X, 3.0, 3.0) == pytest.approx(2.0 * math.sin(1.75))


def test_unknown_channel():
    with pytest.raises(ValueError):
        env.pack({"current.x": env.constant(1.0)})


def test_gauss_markov_series_matches_its_analytic_statistics():
    tau, step = 10.0, 0.1
    s = env.gauss_markov_series(tau, math.inf, seed=3, step=step, duration=100_000.0)
    # stationary variance 1; about duration / (2 tau) = 5,000 independent samples -> 2 % standard error
    assert np.var(s) == pytest.approx(1.0, rel=0.06)
    assert abs(np.mean(s)) < 0.05
    lag = round(tau / step)
    rho = np.corrcoef(s[:-lag], s[lag:])[0, 1]
    assert rho == pytest.approx(math.exp(-1.0), abs=0.03)  # autocorrelation e^(-|dt|/tau)


def test_gauss_markov_is_bounded_reproducible_and_interpolated():
    term = env.Term("gauss-markov", 0.2, tau=5.0, bound=0.25, seed=11, step=0.5)
    tab = env.pack({"current.u": (env.Piece(0.0, (term,)),)}, duration=200.0)
    values = [env.schedule_value(tab, env.CUR_U, t, t) for t in np.arange(0.0, 200.0, 0.25)]
    assert max(abs(v) for v in values) <= 0.25 + 1e-15
    series = 0.2 * env.gauss_markov_series(5.0, 0.25 / 0.2, 11, 0.5, 200.0)
    assert env.schedule_value(tab, env.CUR_U, 10.0, 10.0) == pytest.approx(series[20])
    assert env.schedule_value(tab, env.CUR_U, 10.25, 10.25) == pytest.approx(0.5 * (series[20] + series[21]))
    again = env.pack({"current.u": (env.Piece(0.0, (term,)),)}, duration=200.0)
    assert np.array_equal(again.samples, tab.samples)
    other = env.pack({"current.u": (env.Piece(0.0, (env.Term("gauss-markov", 0.2, tau=5.0, seed=12),)),)}, 200.0)
    assert not np.array_equal(other.samples, tab.samples)
