"""Feasibility: the tightest turn of a path, the steady turn that holds it, and the fins' authority."""

import math

import pytest

from auvbench.config import load_scenario
from auvbench.model.actuators import RHO, fins_model
from auvbench.model.actuators.fins import fin_forces
from auvbench.model.feasibility import fin_authority, steady_turn, tightest_turn
from auvbench.model.vehicle import kinetics


@pytest.fixture(scope="module")
def realistic():
    return load_scenario("realistic-case2")


def test_the_s_curve_is_tightest_at_its_crests(realistic):
    # y = A sin(pi s / P): at a crest y' = 0 and kappa = |y''| = A (pi / P)^2
    a, p = realistic.path_params["amplitude"], realistic.path_params["half_period"]
    kappa, r = tightest_turn(realistic.path_type, realistic.path_params, realistic.s_range, 1.8)
    assert kappa == pytest.approx(a * (math.pi / p) ** 2, rel=1e-6)
    assert r == pytest.approx(kappa * 1.8)


def test_a_straight_line_asks_for_no_turn():
    params = {"x0": 0.0, "y0": 0.0, "z0": 0.0, "heading": 0.3, "dive": 0.1}
    kappa, r = tightest_turn("line", params, [0.0, 100.0], 1.8, n=101)
    assert kappa == 0.0 and r == 0.0


@pytest.mark.parametrize("with_fins", [False, True])
def test_the_steady_turn_is_an_equilibrium_of_eq_4_and_odd_in_r(realistic, with_fins):
    veh = realistic.vehicle
    fins = fins_model(realistic.actuators) if with_fins else None
    v, n_moment, delta = steady_turn(veh, 1.8, 0.3, fins)
    y_force = fin_forces(fins, 0.0, delta, 1.8, v, 0.0)[1] if with_fins else 0.0
    acc = kinetics(veh, 0.0, 1.8, v, 0.0, 0.0, 0.3, 0.0, y_force, 0.0, 0.0, n_moment, 0, 0, 0, 0, 0)
    assert acc[1] == pytest.approx(0.0, abs=1e-9) and acc[4] == pytest.approx(0.0, abs=1e-9)
    v2, n2, d2 = steady_turn(veh, 1.8, -0.3, fins)
    assert (v2, n2) == pytest.approx((-v, -n_moment), rel=1e-6)
    assert v < 0.0 < n_moment  # a turn to starboard drifts the hull to port and takes a positive moment
    assert math.isnan(delta) != with_fins


def test_without_sideslip_the_turn_would_cost_the_yaw_damping_alone(realistic):
    veh = realistic.vehicle
    r = 0.3
    _, n_free, _ = steady_turn(veh, 1.8, r)
    damping_only = -(veh.N_r + veh.N_rr * r) * r
    assert 0.0 < n_free < damping_only  # the Munk moment of the sideslip helps the turn


def test_fin_authority_is_the_lift_at_full_deflection_times_the_arm(realistic):
    fins = fins_model(realistic.actuators)
    spec = realistic.actuators["rudder"]
    lift = 0.5 * RHO * spec["area"] * spec["lift_slope"] * 1.8**2 * math.radians(spec["max_deg"])
    n_max, m_max = fin_authority(fins, 1.8)
    assert n_max == pytest.approx(lift * abs(spec["x"]), rel=1e-12)
    assert m_max == pytest.approx(n_max)  # Table 1's vehicle: identical fin pairs
    assert fin_authority(fins, 0.9)[0] == pytest.approx(n_max / 4.0)  # lift goes with U^2
