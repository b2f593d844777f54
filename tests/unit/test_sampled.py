"""Sampled control (issue 24): one discretisation for every first-order law, checked against the exact
recursion and against the continuous signal it stands for, and the order of a control period in the engine."""

import math

import numpy as np
import pytest

from auvbench.config import load_method, load_scenario
from auvbench.core.layout import STATES
from auvbench.model.control.discrete import zoh_gain
from auvbench.model.control.dynamic import ndo_estimate, ndo_rate
from auvbench.model.control.kinematic import filter_rate
from auvbench.runs.runner import run

T, T_F = 0.1, 0.05  # 10 Hz control, docs/model.md §6's filter time constant


def test_zoh_gain_is_the_exact_recursion_and_its_continuous_limit():
    a = 1.0 / T_F
    assert zoh_gain(a, 0.0) == a  # continuous control: the law's own gain, bit for bit
    assert 1.0 - T * zoh_gain(a, T) == pytest.approx(math.exp(-a * T), rel=1e-15)
    assert zoh_gain(a, 1e-9) == pytest.approx(a * (1.0 - a * 1e-9 / 2.0), rel=1e-12)  # a (1 - aT/2 + ...)
    assert zoh_gain(0.0, T) == 0.0
    assert (a * T / (1.0 - math.exp(-a * T))) == pytest.approx(2.313, abs=5e-4)  # the bias the issue measured


def filter_run(c, T_s=T):
    """The command filter as the sampled engine runs it on the samples c_k: the derivative it reports and its
    states (xi_0 = c_0, xi += T xi')."""
    xi, held, states = c[0], [], []
    for ck in c:
        states.append(xi)
        d = filter_rate(ck - xi, T_F, T_s)
        held.append(d)
        xi += T_s * d
    return np.array(held), np.array(states)


def test_the_filter_reports_the_slope_of_its_own_exact_recursion():
    t = np.arange(400) * T
    c = 0.3 * np.sin(0.7 * t) + 0.05 * t
    held, xi = filter_run(c)
    beta = math.exp(-T / T_F)
    np.testing.assert_allclose(xi[1:], beta * xi[:-1] + (1.0 - beta) * c[:-1], rtol=0, atol=1e-12)  # exact ZOH
    np.testing.assert_allclose(held[:-1], np.diff(xi) / T, rtol=0, atol=1e-9)  # slope of the recursion


def test_a_ramp_through_the_filter_gives_the_ramp_s_slope():
    slope = 0.02  # rad/s
    held, _ = filter_run(slope * np.arange(200) * T)
    assert held[-1] == pytest.approx(slope, rel=1e-9)  # the continuous formula (c - xi)/T_f held 2.313 slope


def test_a_slow_sinusoid_keeps_its_derivative_s_gain():
    omega, amp = 0.5, 0.2  # rad/s, well below the filter's 1/T_f = 20 rad/s
    t = np.arange(2000) * T
    held, _ = filter_run(amp * np.sin(omega * t))
    tail = slice(200, None)  # after the start-up transient
    basis = np.column_stack([np.sin(omega * t[tail]), np.cos(omega * t[tail])])
    coef, *_ = np.linalg.lstsq(basis, held[tail], rcond=None)
    assert math.hypot(*coef) == pytest.approx(amp * omega, rel=0.01)


@pytest.mark.parametrize("h", [1.0, 5.0])
def test_the_sampled_ndo_is_unbiased_while_the_vehicle_accelerates(h):
    """x' = g + d with the input held: the NDO with its zero-order-hold gain converges as e^(-h k T) to d
    exactly; the exact hold of the continuous observer (gain h, z += (1 - e^(-hT))/h z') would keep a bias of
    (hT/(1 - e^(-hT)) - 1) x' (0.27 x' at h = 5)."""
    m, f, tau, d = 30.0, -6.0, 45.0, 0.35  # kg, N, N, m/s^2
    g = (f + tau) / m
    a = math.exp(-h * T)

    def estimates(gain, step):
        x0 = 0.4
        z = -gain * x0  # tau_hat(0) = 0
        out = []
        for k in range(60):
            x = x0 + (g + d) * k * T  # the measured state at the sample
            out.append(ndo_estimate(z, gain, x))
            z += step * ndo_rate(z, gain, x, f, tau, m)
        return np.array(out)

    k = np.arange(60)
    np.testing.assert_allclose(estimates(zoh_gain(h, T), T), d - d * a**k, rtol=0, atol=1e-12)
    bias = (h * T / (1.0 - a) - 1.0) * (g + d)
    np.testing.assert_allclose(estimates(h, (1.0 - a) / h), (d + bias) * (1.0 - a**k), rtol=1e-12, atol=1e-12)


@pytest.fixture(scope="module")
def sampled_run():
    scenario = load_scenario("case2", {"duration": 30.0, "output_interval": 0.01, "control": {"rate_hz": 10.0}})
    return run(scenario, load_method("ndo-absc")).to_pandas()


def test_a_control_period_is_sample_compute_hold_integrate(sampled_run):
    df, every = sampled_run, 10
    n = len(df) // every * every
    blocks = {c: df[c].to_numpy()[:n].reshape(-1, every) for c in df.columns}
    # the controller's discrete states are constant over each period and jump at the samples by T x their rate
    for state in STATES[STATES.index("alpha_hat") : STATES.index("delta_hat_3") + 1]:
        assert np.all(blocks[state] == blocks[state][:, :1]), state
    for state, rate in (("xi_theta", "theta_d_dot"), ("xi_psi", "psi_d_dot"), ("xi_q", "q_d_dot"), ("xi_r", "r_d_dot")):
        jump = np.diff(blocks[state][:, 0])
        np.testing.assert_allclose(jump, T * blocks[rate][:-1, 0], rtol=0, atol=1e-12, err_msg=state)
    # the commands and the measured-state signals are held
    for col in ("X_cmd", "M_cmd", "N_cmd", "theta_d", "q_d_dot", "tau_hat_r"):
        assert np.all(blocks[col] == blocks[col][:, :1]), col
    # the virtual target moves at its held speed: s is linear within a period and reaches s_{k+1} at the sample
    s = df["s"].to_numpy()[: n + 1]
    steps = np.diff(s).reshape(-1, every)
    np.testing.assert_allclose(steps, steps[:, :1] * np.ones(every), rtol=1e-12, atol=1e-15)
    assert not np.all(steps[1:, 0] == steps[:-1, 0])  # and its speed changes at the samples


@pytest.mark.parametrize("method", ["ndo-absc", "ilos-ndobs"])
def test_sampled_control_approaches_the_continuous_loop_at_first_order(method, capsys):
    """rate_hz = 1/dt, no noise, ideal actuators: the zero-order hold delays the loop by T/2, so the difference
    to continuous control is first order in T: d(T) ~ C T. The order is measured over three periods."""
    me = load_method(method)
    periods, diffs = (0.02, 0.01, 0.005), []
    for dt in periods:
        base = {"duration": 100.0, "dt": dt, "output_interval": 0.1}
        cont = run(load_scenario("case2", base), me).metrics
        samp = run(load_scenario("case2", {**base, "control": {"rate_hz": 1.0 / dt}}), me).metrics
        diffs.append(max(abs(samp[k] / cont[k] - 1) for k in ("y_e_rmse", "z_e_rmse", "y_e_mae", "z_e_mae")))
    orders = [math.log2(diffs[i] / diffs[i + 1]) for i in range(2)]
    with capsys.disabled():
        constants = [d / p for d, p in zip(diffs, periods, strict=True)]
        print(f"\n{method}: relative difference {diffs}, order {orders}, C = d/T {constants} 1/s")
    for p in orders:
        assert 0.8 < p < 1.25
    assert diffs[-1] < 0.1
