"""Anti-windup of the ALOS estimates (issue 24): sigma-modification, conditional integration, the adaptation
sweep, each against its definition and in the engine."""

import math

import numpy as np
import pytest

from auvbench.config import load_method, load_scenario
from auvbench.model.guidance import GUIDANCE, guidance_record, guide
from auvbench.model.guidance.alos import conditional_integration, leakage
from auvbench.runs.runner import prepare, run


def test_leakage_is_sigma_modification():
    assert leakage(0.3, 0.02, 0.1) == pytest.approx(0.02 - 0.03)
    assert leakage(0.3, 0.02, 0.0) == 0.02  # off: eq. (16) as printed, bit for bit


def test_leakage_bounds_an_estimate_under_a_persistent_error():
    """alpha' = c - sigma alpha from 0 settles at c/sigma (exact solution (c/sigma)(1 - e^(-sigma t)))."""
    c, sigma, dt = 0.05, 0.1, 0.01
    a = 0.0
    for _ in range(10000):  # 100 s of forward Euler
        a += dt * leakage(a, c, sigma)
    assert a == pytest.approx(c / sigma * (1 - (1 - sigma * dt) ** 10000), rel=1e-12)
    assert a == pytest.approx(c / sigma * (1 - math.exp(-sigma * 100)), rel=1e-3)


def test_conditional_integration_freezes_only_when_on_and_saturated():
    assert conditional_integration(0.4, 1.0, 1.0) == 0.0
    assert conditional_integration(0.4, 0.0, 1.0) == 0.4
    assert conditional_integration(0.4, 1.0, 0.0) == 0.4


def test_the_alos_law_applies_its_leakage():
    alos = GUIDANCE["alos"].spec
    plain = guidance_record("alos", alos(type="alos"), 1.71)
    leaky = guidance_record("alos", alos(type="alos", leakage=0.2), 1.71)
    args = (0.05, 0.2, 0.0, 0.1, 0.01, 0.02, 0.197, 0.197, 1.5, -0.8)
    a_hat, b_hat = 0.3, -0.2
    *_, a0, b0, _, _ = guide(plain, *args, a_hat, b_hat, 0.0, 0.0)
    *_, a1, b1, _, _ = guide(leaky, *args, a_hat, b_hat, 0.0, 0.0)
    assert a1 == pytest.approx(a0 - 0.2 * a_hat) and b1 == pytest.approx(b0 - 0.2 * b_hat)


def test_conditional_integration_in_the_engine_holds_the_estimates_while_the_fins_saturate():
    scenario = load_scenario("realistic-case2", {"duration": 30.0, "output_interval": 0.1})
    df = run(scenario, load_method("ndo-absc-conditional")).to_pandas()  # a row per 10 Hz sample
    for est, flag in (("alpha_hat", "sat_stern"), ("beta_hat", "sat_rudder")):
        step = np.diff(df[est].to_numpy())
        frozen = df[flag].to_numpy()[:-1] == 1.0
        assert frozen.any() and (~frozen).any(), flag
        assert np.all(step[frozen] == 0.0), est  # no update after a sample whose input saturated
        assert np.any(step[~frozen] != 0.0), est


def test_an_unsaturated_run_is_unchanged_by_conditional_integration():
    """Ideal actuators without thrust limits never saturate: the remedy is then the paper's law, bit for bit."""
    sc = load_scenario("case2", {"duration": 50.0})
    a, b = run(sc, load_method("ndo-absc")).metrics, run(sc, load_method("ndo-absc-conditional")).metrics
    assert all(a[k] == b[k] for k in ("y_e_rmse", "z_e_rmse", "y_e_mae", "z_e_mae"))


def test_the_adaptation_sweep_scales_only_the_alos_gains():
    sc = load_scenario("case2")
    iv, ii = load_method("ndo-absc"), load_method("los-ndobs")
    base, scaled = prepare(sc, iv).method.guidance, prepare(sc, iv, sweep={"guidance.adaptation_scale": 0.2}).method
    assert scaled.guidance.k_alpha == pytest.approx(0.2 * base.k_alpha)
    assert scaled.guidance.k_beta == pytest.approx(0.2 * base.k_beta)
    assert scaled.guidance._replace(k_alpha=base.k_alpha, k_beta=base.k_beta) == base
    swept, plain = prepare(sc, ii, sweep={"guidance.adaptation_scale": 0.2}).method, prepare(sc, ii).method
    assert swept._replace(policy=None) == plain._replace(policy=None)  # (the policy record holds arrays)
