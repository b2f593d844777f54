"""Piecewise schedules (eqs 38-40)."""

import math

import pytest

from auvbench import environment as env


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


def test_switch_times_and_unknown_channel():
    assert env.switch_times({"current.u": _table_schedule()}) == [100.0, 200.0]
    with pytest.raises(ValueError):
        env.pack({"current.x": env.constant(1.0)})


def _table_schedule():
    return (env.Piece(0.0, ()), env.Piece(100.0, ()), env.Piece(200.0, ()))
