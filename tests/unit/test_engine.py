"""The RK4 engine: tableau, order, agreement with scipy, initialisation, failures, determinism."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from auvbench.config import load_method, load_scenario
from auvbench.core import layout
from auvbench.core.layout import ix, sx
from auvbench.core.metrics import mae, rmse
from auvbench.model import environment as env
from auvbench.runs.runner import prepare, run
from auvbench.sim import engine


def _setup(case="case2", method="ndo-absc", overrides=None) -> engine.EngineInputs:
    return prepare(load_scenario(case, overrides), load_method(method))


def _simulate(inp: engine.EngineInputs, dt, n_steps, every, **problem) -> engine.EngineOutput:
    """engine.simulate on inp with another step, count, storage interval and failure limits."""
    pr = inp.problem._replace(**problem)
    return engine.simulate(inp._replace(dt=dt, n_steps=n_steps, every=every, n_window=0, problem=pr))


def test_rk4_tableau_invariants():
    A, B, C = engine.RK4_A, engine.RK4_B, engine.RK4_C
    assert B.sum() == pytest.approx(1.0)
    np.testing.assert_allclose(A.sum(axis=1), C)  # row sums equal the nodes
    assert np.all(np.triu(A) == 0.0)  # explicit
    # order conditions up to 4
    assert B @ C == pytest.approx(1 / 2)
    assert B @ C**2 == pytest.approx(1 / 3)
    assert B @ (A @ C) == pytest.approx(1 / 6)
    assert B @ C**3 == pytest.approx(1 / 4)
    assert B @ (C * (A @ C)) == pytest.approx(1 / 8)
    assert B @ (A @ C**2) == pytest.approx(1 / 12)
    assert B @ (A @ (A @ C)) == pytest.approx(1 / 24)


def _integrate_known(h, T=3.0):
    """y' = y cos(t), y(0) = 1, with the engine's stage helpers; the exact solution is e^(sin t)."""
    X = np.array([1.0])
    K = np.zeros((4, 1))
    Xs = np.zeros(1)
    t = 0.0
    for _ in range(round(T / h)):
        for i in range(4):
            engine.rk_stage_state(X, K, i, h, Xs)
            K[i, 0] = Xs[0] * math.cos(t + engine.RK4_C[i] * h)
        engine.rk_final_state(X, K, h, X)
        t += h
    return X[0] - math.exp(math.sin(T))


def test_rk4_fourth_order_on_a_known_ode():
    e1, e2 = abs(_integrate_known(0.025)), abs(_integrate_known(0.0125))
    assert 15.5 < e1 / e2 < 17.5  # 2^4 = 16 in the asymptotic range (measured: 16.5)


def test_rk4_fourth_order_on_the_closed_loop():
    inp = _setup()
    T = 2.0

    def final(n):
        out = _simulate(inp, T / n, n, n)
        return out.states[out.n_stored - 1]

    ref = final(6400)
    e1 = np.max(np.abs(final(400) - ref))
    e2 = np.max(np.abs(final(800) - ref))
    assert 14.0 < e1 / e2 < 19.0


def test_open_loop_plant_agrees_with_dop853():
    """Our RK4 at dt = 0.01 against solve_ivp(DOP853, rtol = atol = 1e-10) on the same right-hand side."""
    inp = _setup("case1", "open-loop")
    dX, sig, E = np.zeros(layout.N_STATES), np.zeros(layout.N_SIGNALS), np.zeros(env.N_CHANNELS)

    def f(t, X):
        env.schedule_values(inp.schedules, t, t, E)
        engine.closed_loop(X, E, dX, sig, inp.problem, inp.method)
        return dX.copy()

    T, n = 60.0, 6000
    out = _simulate(inp, T / n, n, n, y_max=1e9, z_max=1e9)
    ref = solve_ivp(f, (0.0, T), inp.X0, method="DOP853", rtol=1e-10, atol=1e-10)
    assert ref.success and out.status == engine.FAIL_NONE
    final = out.states[out.n_stored - 1, :10]
    np.testing.assert_allclose(final, ref.y[:10, -1], rtol=0, atol=1e-5)
    assert np.max(np.abs(final)) > 1.0  # the vehicle really moved


def test_initial_state_starts_filters_and_observer_at_rest():
    inp = _setup()
    X0 = inp.X0
    dX, sig, E = np.zeros(layout.N_STATES), np.zeros(layout.N_SIGNALS), np.zeros(env.N_CHANNELS)
    env.schedule_values(inp.schedules, 0.0, 0.0, E)
    engine.closed_loop(X0, E, dX, sig, inp.problem, inp.method)
    for name in ("theta_d_dot", "psi_d_dot", "q_d_dot", "r_d_dot", "tau_hat_u", "tau_hat_q", "tau_hat_r"):
        assert sig[layout.SIGNALS.index(name)] == pytest.approx(0.0, abs=1e-12), name
    assert X0[:10].tolist() == [2.0, 5.0, 0.0, 0.0, 0.2, 0.15, 0.0, 0.0, 0.0, 0.0]
    assert X0[ix.s] == 0.0 and X0[ix.alpha_hat] == 0.0 and X0[ix.beta_hat] == 0.0


def test_streaming_metrics_equal_the_stored_trajectory_when_every_step_is_stored():
    sc = load_scenario("case2", {"duration": 20.0, "output_interval": 0.01})
    res = run(sc, load_method("ilos-ndobs"))
    df = res.to_pandas()
    assert len(df) == 2001
    for name in ("x_e", "y_e", "z_e"):
        assert res.metrics[f"{name}_mae"] == pytest.approx(mae(df[name]), rel=1e-12)
        assert res.metrics[f"{name}_rmse"] == pytest.approx(rmse(df[name]), rel=1e-12)
    assert res.metrics["peak_N"] == pytest.approx(df["N_tau"].abs().max(), rel=1e-12)


def test_metrics_window_skips_the_start():
    full = run(load_scenario("case1", {"duration": 20.0}), load_method("los-ndobs")).metrics
    late = run(
        load_scenario("case1", {"duration": 20.0, "metrics": {"window_start": 10.0}}), load_method("los-ndobs")
    ).metrics
    assert full["n_samples"] == 2001 and late["n_samples"] == 1001
    assert late["peak_N"] < full["peak_N"]  # the start-up torque is outside the window


def test_a_run_past_its_limits_is_recorded_as_failed_with_its_time():
    res = run(load_scenario("case1", {"duration": 100.0, "limits": {"cross_track": 10.0}}), load_method("open-loop"))
    m = res.metrics
    assert m["diverged"] is True and m["failure"].startswith("|y_e|")
    assert 0.0 < m["t_diverged"] < 100.0
    assert m["y_e_mae"] is None and m["peak_X"] is None
    assert res.t[-1] == pytest.approx(m["t_diverged"])  # the trajectory ends where the run failed
    assert abs(res.to_pandas()["y_e"].iloc[-1]) > 10.0


def test_a_non_finite_state_is_a_failure_not_a_crash():
    inp = _setup()
    inp.X0[ix.u_r] = math.nan
    out = _simulate(inp, 0.01, 100, 10)
    assert out.status == engine.FAIL_NONFINITE and out.t_fail == 0.0


def test_pitch_limit_is_a_failure():
    out = _simulate(_setup(), 0.01, 100, 10, theta_max=1e-6)
    assert out.status == engine.FAIL_PITCH and out.t_fail > 0.0


def test_runs_are_deterministic_bit_for_bit():
    sc, me = load_scenario("case2", {"duration": 10.0}), load_method("ndo-absc")
    a, b = run(sc, me), run(sc, me)
    assert np.array_equal(a.states, b.states) and np.array_equal(a.signals, b.signals)
    assert a.metrics == b.metrics


def test_state_and_signal_tables_are_consistent():
    assert layout.N_STATES == 28 and layout.N_FIN_STATES == 31  # + the vehicle's actuators
    assert layout.N_ALL_STATES == 33  # + roll, for 6-DOF plants
    assert len(layout.STATES) == layout.N_CONTENDER_STATES == 39  # + the LOS observer and the fin autopilots
    assert len(set(layout.STATES + layout.SIGNALS)) == layout.N_CONTENDER_STATES + layout.N_SIGNALS
    assert layout.N_BASE_SIGNALS == 38
    assert layout.STATES[ix.delta_hat_3] == "delta_hat_3" and layout.SIGNALS[sx.beta] == "beta"
    for table in (layout.STATE_TABLE, layout.SIGNAL_TABLE):  # every entry has a unit and a meaning
        assert all(len(row) == 3 and row[1] and row[2] for row in table)


def test_alos_projection_bounds_the_estimates_on_the_helix():
    sc = load_scenario("helix-dive", {"duration": 60.0})
    free = run(sc, load_method("ndo-absc")).to_pandas()
    bound = 0.1
    held = run(sc, load_method("ndo-absc", {"guidance.projection": bound})).to_pandas()
    assert free["beta_hat"].abs().max() > bound  # eq (16) as printed winds up while circling
    assert held["beta_hat"].abs().max() <= bound + 1e-3  # one RK4 step may overshoot by rate x dt
    assert held["alpha_hat"].abs().max() <= bound + 1e-3


def test_saturation_and_rate_limits_are_honoured():
    sc = load_scenario("case2", {"duration": 30.0, "output_interval": 0.01})
    limited = load_method(
        "ndo-absc", {"thrust_limits": {"X": 40.0, "N": 30.0}, "thrust_rates": {"X": 20.0, "M": 10.0, "N": 50.0}}
    )
    res = run(sc, limited)
    df = res.to_pandas()
    assert res.metrics["peak_X"] <= 40.0 and res.metrics["peak_N"] <= 30.0
    assert df["X_cmd"].abs().max() <= 40.0  # the command is saturated first
    for col, rate in (("X_tau", 20.0), ("M_tau", 10.0), ("N_tau", 50.0)):
        assert np.max(np.abs(np.diff(df[col]))) / 0.01 <= rate * (1 + 1e-9), col
    assert df["N_tau"].iloc[0] == pytest.approx(df["N_cmd"].iloc[0])  # actuators start at the t = 0 command
    free = run(sc, load_method("ndo-absc")).to_pandas()
    assert np.array_equal(free["N_tau"], free["N_cmd"])  # no rate limit: the command is applied
    assert (free["X_act"] == free["X_act"].iloc[0]).all()  # unused: it stays at its start


def test_rate_limit_actuator_law():
    from auvbench.model.actuators.forces import rate_limited_rate, saturate

    assert saturate(5.0, 3.0) == 3.0 and saturate(-5.0, 3.0) == -3.0 and saturate(1.0, math.inf) == 1.0
    assert rate_limited_rate(10.0, 0.0, 0.05, 50.0) == 50.0  # (10 - 0) / 0.05 = 200 > 50: slewing
    assert rate_limited_rate(1.0, 0.0, 0.05, 50.0) == pytest.approx(20.0)  # first-order inside the limit


def test_fixed_target_times_equal_the_stored_trajectory():
    """t_within_eps: the time after the last step with max(|y_e|, |z_e|) > eps, from t = 0 (metrics.TARGETS)."""
    from auvbench.core.metrics import TARGET_KEYS, TARGETS
    from auvbench.runs.runner import outcome, prepare, simulate

    sc = load_scenario("case1", {"duration": 60.0, "output_interval": 0.01, "metrics": {"window_start": 30.0}})
    method = load_method("los-ndobs")
    df = run(sc, method).to_pandas()
    inp = prepare(sc, method, store=False)
    out, _ = simulate(method, inp, sc.vehicle)
    got = outcome(out, missing=float("nan"), inp=inp)
    err = np.maximum(df["y_e"].abs().to_numpy(), df["z_e"].abs().to_numpy())
    seen = 0
    for key, eps in zip(TARGET_KEYS, TARGETS, strict=True):
        outside = np.flatnonzero(err > eps)
        if outside.size == 0:
            want = 0.0
        elif outside[-1] == len(err) - 1:
            want = math.inf
        else:
            want = df["t"].to_numpy()[outside[-1] + 1]
            seen += 1
        assert got[key] == pytest.approx(want, abs=1e-9), key
    assert seen >= 1  # at least one target entered within the run: the case is not trivial


def test_target_times_by_hand():
    from auvbench.core.metrics import A_OUT, N_ACC, target_times

    acc = np.zeros(N_ACC)
    acc[A_OUT[0]], acc[A_OUT[1]], acc[A_OUT[2]] = 0.0, 250.0, 1001.0  # never outside; step 249; the last step
    t = target_times(acc, 0.01, 1000, failed=False)
    assert list(t.values()) == [0.0, 2.5, math.inf]
    assert set(target_times(acc, 0.01, 1000, failed=True).values()) == {math.inf}


@pytest.mark.parametrize("method", ["alos-bs", "los-ndobs", "ilos-ndobs", "ndo-absc"])
def test_the_ideal_loop_is_the_generic_one_bit_for_bit(method):
    """An ideal run (ideal actuators, Table 1 plant, a formula path) goes to the loop compiled with
    closed_loop.IDEAL_PIECES; it gives the generic loop's every stored value and accumulator exactly."""
    inp = _setup("case2", method, {"duration": 60.0, "output_interval": 0.5})
    assert engine.loops_of(inp.problem, inp.control_every) == (engine.IDEAL_LOOP,)
    ideal, generic = engine.simulate(inp), engine._simulate(inp, inp.method)
    for a, b in zip(ideal, generic, strict=True):
        assert np.array_equal(a, b, equal_nan=True)


def test_each_configuration_names_the_loops_it_needs():
    def loops(name):
        sc = load_scenario(name)
        return engine.loops_of(_setup(name).problem, sc.control_every)

    assert loops("case1") == (engine.IDEAL_LOOP,)
    assert loops("realistic-case2") == (engine.CLOSED_LOOP, engine.SAMPLED_LOOP)  # fins; its start: continuous
    assert loops("remus-case2")[0] == engine.CLOSED_LOOP  # a 6-DOF plant
