"""Guidance laws: eqs (11), (12), (16), LOS and ILOS of docs/model.md §3."""

import math

import pytest

from auvbench.model.guidance.alos import alos_adaptation, alos_desired_angles, alos_error_angles, lookahead_distance
from auvbench.model.guidance.ilos import ilos_desired_angles, ilos_equivalent_angle, ilos_integral_rates
from auvbench.model.guidance.los import los_desired_angles, plain_error_angles


def test_lookahead_eq12_bounds_and_zero_curvature():
    l = 1.71
    assert lookahead_distance(l, 1.0, 0.0, 0.2) == pytest.approx(2.5 * l)
    assert lookahead_distance(l, 1.0, 0.2, 0.2) == pytest.approx(1.5 * l)
    assert lookahead_distance(l, 1.0, -0.1, 0.2) == pytest.approx(2.0 * l)  # |c| is used
    assert lookahead_distance(l, 5.0, 0.1, 0.2) == pytest.approx(1.5 * l)  # saturated
    assert lookahead_distance(l, 1.0, 0.3, 0.0) == pytest.approx(2.5 * l)  # c_max = 0: no adaptation


def test_alos_desired_angles_eq11():
    theta_d, psi_d = alos_desired_angles(0.1, 0.5, 2.0, 1.0, 4.0, 3.0, 0.02, -0.03)
    assert theta_d == pytest.approx(0.1 + math.atan(1.0 / 4.0) + 0.02)
    assert psi_d == pytest.approx(0.5 - math.atan(2.0 / 3.0) + 0.03)


def test_alos_adaptation_eq16():
    a_dot, b_dot = alos_adaptation(2.0, 1.0, 4.0, 3.0, 0.2, 0.5, 0.25)
    assert a_dot == pytest.approx(0.5 * 1.0 * 4.0 / math.sqrt(17.0))
    assert b_dot == pytest.approx(0.25 * 2.0 * 3.0 * math.cos(0.2) / math.sqrt(13.0))


def test_alos_adaptation_is_a_correctly_signed_integral_action():
    # a vehicle below the path (z_e > 0) raises alpha_hat, which raises theta_d: it pitches up and climbs
    a_dot, b_dot = alos_adaptation(1.0, 1.0, 4.0, 4.0, 0.0, 0.5, 0.5)
    assert a_dot > 0 and b_dot > 0
    t0, p0 = alos_desired_angles(0.0, 0.0, 1.0, 1.0, 4.0, 4.0, 0.0, 0.0)
    t1, p1 = alos_desired_angles(0.0, 0.0, 1.0, 1.0, 4.0, 4.0, 0.01, 0.01)
    assert t1 > t0 and p1 < p0  # and to starboard of it (y_e > 0) it turns to port


def test_alos_error_angles_wrap_yaw():
    theta_e, psi_e = alos_error_angles(0.1, 3.1, 0.0, -3.1, 0.02, 0.1)
    assert theta_e == pytest.approx(0.08)
    assert psi_e == pytest.approx(3.1 + 0.1 + 3.1 - 2 * math.pi)


def test_los_desired_angles():
    assert los_desired_angles(0.1, 0.5, 2.0, -1.0, 4.0) == pytest.approx((0.1 + math.atan(-0.25), 0.5 - math.atan(0.5)))
    assert plain_error_angles(0.3, 1.0, 0.1, 0.4) == pytest.approx((0.2, 0.6))


def test_ilos_desired_angles_and_rates():
    theta_d, psi_d = ilos_desired_angles(0.1, 0.5, 2.0, 1.0, 3.0, -1.0, 4.0, 0.3, 0.5)
    assert theta_d == pytest.approx(0.1 + math.atan((1.0 - 0.5) / 4.0))
    assert psi_d == pytest.approx(0.5 - math.atan((2.0 + 0.9) / 4.0))
    yi_dot, zi_dot = ilos_integral_rates(2.0, 1.0, 3.0, -1.0, 4.0, 0.3, 0.5)
    assert yi_dot == pytest.approx(4.0 * 2.0 / (2.9**2 + 16.0))
    assert zi_dot == pytest.approx(4.0 * 1.0 / (0.5**2 + 16.0))
    assert ilos_equivalent_angle(2.0, 0.3, 4.0) == pytest.approx(math.atan(0.15))


def test_projection_keeps_the_alos_estimates_inside_their_bound():
    from auvbench.model.guidance.alos import projection

    assert projection(0.1, 0.5, 0.2) == 0.5  # inside: eq (16) unchanged
    assert projection(0.2, 0.5, 0.2) == 0.0  # at the bound, pushing out: stopped
    assert projection(0.2, -0.5, 0.2) == -0.5  # at the bound, coming back: free
    assert projection(-0.25, -0.1, 0.2) == 0.0 and projection(-0.25, 0.1, 0.2) == 0.1
    assert projection(5.0, 1.0, float("inf")) == 1.0  # off by default
