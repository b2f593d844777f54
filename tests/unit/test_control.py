"""Kinematic control (eq 15), filters (docs/model.md §4), NDO and dynamic control (eqs 19-35)."""

import math

import pytest

from auvbench.model.control import SGN_SIGN, SGN_TANH
from auvbench.model.control.dynamic import adaptive_bound_rate, backstepping_input, ndo_estimate, ndo_rate, smooth_sign
from auvbench.model.control.kinematic import filter_rate, relative_speed, virtual_rates, virtual_target_speed


def test_relative_speed():
    assert relative_speed(1.2, -0.3, 0.4) == pytest.approx(math.sqrt(1.44 + 0.09 + 0.16))


def test_virtual_target_speed_eq15():
    assert virtual_target_speed(1.0, 2.0, 1.8, 0.2, -0.1, 0.5) == pytest.approx(
        1.8 * math.cos(0.2) * math.cos(-0.1) + 1.0
    )


def test_virtual_rates_eq15():
    q_d, r_d = virtual_rates(2.0, 4.0, 0.1, 0.05, -0.02, 0.01, 0.03)
    assert q_d == pytest.approx(-2.0 * 0.05 + 0.01)
    assert r_d == pytest.approx(math.cos(0.1) * (4.0 * 0.02 + 0.03))


def test_filter_rate_is_the_derivative_estimate():
    assert filter_rate(0.01, 0.05, 0.0) == pytest.approx(0.2)


def test_smooth_sign_variants():
    assert smooth_sign(0.05, SGN_TANH, 0.05) == pytest.approx(math.tanh(1.0))
    assert smooth_sign(-1.0, SGN_TANH, 0.05) == pytest.approx(-1.0)
    assert [smooth_sign(x, SGN_SIGN, 0.05) for x in (-0.1, 0.0, 1e-9)] == [-1.0, 0.0, 1.0]


def test_ndo_estimate_and_rate_eq22():
    assert ndo_estimate(-1.0, 5.0, 0.3) == pytest.approx(0.5)
    assert ndo_rate(-1.0, 5.0, 0.3, 2.0, 1.0, 3.0) == pytest.approx(5.0 - 5.0 * (1.5 + 1.0))


def test_ndo_error_decays_as_exp_minus_h_t_for_a_constant_disturbance():
    """Eq (19): with x' = (f + tau)/m + d and d constant, d - tau_hat = (d - tau_hat(0)) e^(-h t)."""
    h, m, d, f, tau = 5.0, 34.61, 0.3, -2.0, 4.0
    x, z = 0.15, -5.0 * 0.15  # z(0) = -p(x(0)): tau_hat(0) = 0
    dt, T = 1e-4, 1.0
    n = round(T / dt)
    for _ in range(n):
        xdot = (f + tau) / m + d
        zdot = ndo_rate(z, h, x, f, tau, m)
        x, z = x + dt * xdot, z + dt * zdot
    e = d - ndo_estimate(z, h, x)
    # forward Euler maps e to (1 - h dt) e exactly, and (1 - h dt)^n -> e^(-h T) with error ~ n (h dt)^2 / 2
    assert e == pytest.approx(d * (1.0 - h * dt) ** n, rel=1e-9)
    assert e == pytest.approx(d * math.exp(-h * T), rel=2e-3)


def test_backstepping_input_closes_the_loop_eq24():
    """With the law of eq (24) the surge error obeys u_e' = -k u_e - delta sgn(u_e) + (tau_d - tau_hat)."""
    m, f, delta, sgn_e, tau_hat, k, e = 34.61, -12.0, 0.1, 0.8, 0.2, 1.0, 0.5
    X = backstepping_input(m, f, delta, sgn_e, tau_hat, 0.0, k, e)
    tau_d = 0.25
    u_e_dot = (f + X) / m + tau_d
    assert u_e_dot == pytest.approx(-k * e - delta * sgn_e + (tau_d - tau_hat))


def test_backstepping_input_tracks_the_reference_derivative_eq29():
    m, f, ref_dot = 8.42, 1.0, 0.3
    M = backstepping_input(m, f, 0.0, 0.0, 0.0, ref_dot, 1.0, 0.0)
    assert (f + M) / m == pytest.approx(ref_dot)  # q' = q_d' when q_e = 0 and there is no disturbance


def test_adaptive_bound_rate():
    assert adaptive_bound_rate(0.01, -2.0) == pytest.approx(0.02)
