"""MSS's LOS observer (GNC/LOSobserver.m): its recursion, its continuous limit, its rate."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from auvbench.core.angles import wrap
from auvbench.model.guidance.los_observer import los_observer, los_observer_time_constant

K_F = 0.5


def mss_los_observer(angle, rate, command, h, K_f):
    """MSS's LOSobserver.m, line by line."""
    T_f = 1.0 / (K_f + 2.0 * math.sqrt(K_f) + 1.0)
    angle_k = angle
    xi = angle_k - rate
    angle = angle_k + h * (rate + K_f * wrap(command - angle_k))
    PHI = math.exp(-h / T_f)
    xi = PHI * xi + (1.0 - PHI) * angle_k
    return angle, angle - xi


def test_the_time_constant_by_hand_and_the_observer_is_critically_damped():
    T_f = los_observer_time_constant(K_F)
    assert T_f == pytest.approx(1.0 / (0.5 + 2.0 * math.sqrt(0.5) + 1.0)) and T_f == pytest.approx(0.343146, abs=1e-6)
    # continuous limit: s^2 + (K_f + 1/T_f - 1) s + K_f/T_f, a double root for this T_f, whatever K_f
    for K in (0.1, 0.5, 2.0):
        T = los_observer_time_constant(K)
        b, c = K + 1.0 / T - 1.0, K / T
        assert b * b - 4.0 * c == pytest.approx(0.0, abs=1e-12)


def test_forward_euler_on_the_sampled_rates_is_mss_recursion_exactly():
    h = 0.05
    ours = mss = (0.3, 0.0)
    for k in range(400):
        cmd = 1.0 if k < 100 else -2.5 + 0.01 * k  # a step, then a ramp through the wrap at -pi
        d_chi, d_omega, _ = los_observer(ours[0], ours[1], cmd, K_F, h, False)
        ours = (ours[0] + h * d_chi, ours[1] + h * d_omega)
        mss = mss_los_observer(mss[0], mss[1], cmd, h, K_F)
        assert ours[0] == pytest.approx(mss[0], rel=1e-12, abs=1e-12)
        assert ours[1] == pytest.approx(mss[1], rel=1e-10, abs=1e-12)


def test_on_a_ramp_the_derivative_rate_is_the_ramp_and_mss_rate_is_T_f_times_it():
    a = 0.02  # rad/s, a steady turn

    def rhs(t, x):
        d_chi, d_omega, _ = los_observer(x[0], x[1], a * t, K_F, 0.0, False)
        return [d_chi, d_omega]

    sol = solve_ivp(rhs, (0.0, 60.0), [0.0, 0.0], rtol=1e-11, atol=1e-13)
    chi, omega = sol.y[:, -1]
    _, _, derivative = los_observer(chi, omega, a * 60.0, K_F, 0.0, False)
    _, _, mss = los_observer(chi, omega, a * 60.0, K_F, 0.0, True)
    assert derivative == pytest.approx(a, rel=1e-6)  # the estimate's own rate: the turn rate
    assert mss == pytest.approx(a * los_observer_time_constant(K_F), rel=1e-6)  # MSS's: 0.34 of it
    # and the estimate lags the command by a constant: 1 - G(s) = s (s + 1/T_f - 1)/den(s) for the transfer
    # function G of command to estimate, so the ramp's lag is (1/T_f - 1)/(K_f/T_f) a = (1 - T_f) a / K_f
    T = los_observer_time_constant(K_F)
    assert a * 60.0 - chi == pytest.approx((1.0 - T) * a / K_F, rel=1e-6)


def test_a_constant_command_is_reached_with_no_rate_left():
    x = np.array([0.0, 0.0])
    h = 0.01
    for _ in range(6000):
        d_chi, d_omega, _ = los_observer(x[0], x[1], 0.7, K_F, h, True)
        x += h * np.array([d_chi, d_omega])
    assert x[0] == pytest.approx(0.7, abs=1e-9) and abs(x[1]) < 1e-9
