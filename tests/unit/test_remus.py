"""REMUS 100 (auvbench.model.plants.remus100): every force term against hand-computed values or an independent matrix
form of the Python Vehicle Simulator's remus100; energy conservation without damping; RK4's order on the
open-loop plant; agreement with scipy's DOP853 on the same equations."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from auvbench.api import load_method, load_scenario, run
from auvbench.config.scenario import load_vehicle
from auvbench.core.layout import STATES
from auvbench.model.actuators import RHO, fins_model
from auvbench.model.plants import GRAVITY
from auvbench.model.plants.remus100 import (
    actuator_forces,
    coriolis_added,
    coriolis_rigid,
    crossflow_drag,
    hoerner,
    hull_lift_drag,
    lamb_k_factors,
    mass_solve,
    remus_model,
    remus_rates,
    restoring,
)


@pytest.fixture(scope="module")
def remus():
    _, resolved = load_vehicle("remus100")
    return remus_model(resolved["hull"], RHO, GRAVITY), fins_model(resolved["actuators"]), resolved


# ------------------------------------------------------------------------ an independent matrix form (PVS)


def smtrx(a):
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def m2c(M, nu):
    """Fossen's m2c: C(nu) of a 6x6 mass matrix (symmetrised)."""
    M = 0.5 * (M + M.T)
    a1 = M[:3, :3] @ nu[:3] + M[:3, 3:] @ nu[3:]
    a2 = M[3:, :3] @ nu[:3] + M[3:, 3:] @ nu[3:]
    C = np.zeros((6, 6))
    C[:3, 3:] = -smtrx(a1)
    C[3:, :3] = -smtrx(a1)
    C[3:, 3:] = -smtrx(a2)
    return C


def matrices(rm):
    """M_RB (about the CO, through H(r_bg)), M_A and D of the PVS remus100 from the model's constants."""
    Ix_cg, Iy_cg = rm.I_x - rm.m * rm.z_g**2, rm.I_y - rm.m * rm.z_g**2
    H = np.eye(6)
    H[:3, 3:] = smtrx([0.0, 0.0, rm.z_g]).T
    MRB = H.T @ np.diag([rm.m, rm.m, rm.m, Ix_cg, Iy_cg, rm.I_z]) @ H
    MA = np.diag([rm.A_1, rm.A_2, rm.A_3, rm.A_4, rm.A_5, rm.A_6])
    return MRB, MA


def reference_rates(rm, fins, state, commands):
    """The PVS remus100 dynamics without current, written with matrices: (eta, nu, n, delta_s, delta_r)'."""
    eta, nu = state[:6], state[6:12]
    n, ds, dr = state[12:15]
    MRB, MA = matrices(rm)
    M = MRB + MA
    U = np.linalg.norm(nu[:3])
    CA = m2c(MA, nu)
    for i, j in ((4, 0), (0, 4), (4, 2), (2, 4), (5, 0), (0, 5), (5, 1), (1, 5)):
        CA[i, j] = 0.0
    C = m2c(MRB, nu) + CA
    D = np.diag([rm.D_1, rm.D_2, rm.D_3, rm.D_4, rm.D_5, rm.D_6])
    D[0, 0] *= math.exp(-3 * U)
    D[1, 1] *= math.exp(-3 * U)
    alpha = math.atan2(nu[2], nu[0])
    CL = rm.CL_alpha * alpha
    CD = rm.CD_0 + CL**2 / (math.pi * 0.7 * rm.AR)
    F_d, F_l = 0.5 * RHO * U**2 * rm.S * CD, 0.5 * RHO * U**2 * rm.S * CL
    lift = np.array(
        [math.cos(alpha) * -F_d - math.sin(alpha) * -F_l, 0, math.sin(alpha) * -F_d + math.cos(alpha) * -F_l, 0, 0, 0]
    )
    dx, Yh, Nh, xL = rm.L / 20, 0.0, 0.0, -rm.L / 2
    for _ in range(21):
        ucf = abs(nu[1] + xL * nu[5]) * (nu[1] + xL * nu[5])
        Yh -= 0.5 * RHO * rm.diam * rm.cd_2d * ucf * dx
        Nh -= 0.5 * RHO * rm.diam * rm.cd_2d * xL * ucf * dx
        xL += dx
    cross = np.array([0, Yh, 0, 0, 0, Nh])
    phi, th = eta[3], eta[4]
    W = rm.W
    g = np.array([0, 0, 0, rm.z_g * W * math.cos(th) * math.sin(phi), rm.z_g * W * math.sin(th), 0])
    n_rps = min(n, 1525) / 60
    Va = 0.944 * U
    X_prop = RHO * 0.14**4 * (0.4566 * abs(n_rps) * n_rps + (0.1798 - 0.4566) / 0.6632 * (Va / 0.14) * abs(n_rps))
    K_prop = RHO * 0.14**5 * (0.0700 * abs(n_rps) * n_rps + (0.0312 - 0.0700) / 0.6632 * (Va / 0.14) * abs(n_rps))
    U_rh, U_rv = math.hypot(nu[0], nu[1]), math.hypot(nu[0], nu[2])
    A, x_f = 2 * 0.00665, -0.8
    X_r = -0.5 * RHO * U_rh**2 * A * 0.5 * dr**2
    X_s = -0.5 * RHO * U_rv**2 * A * 0.7 * ds**2
    Y_r = -0.5 * RHO * U_rh**2 * A * 0.5 * dr
    Z_s = -0.5 * RHO * U_rv**2 * A * 0.7 * ds
    tau = np.array([0.9 * X_prop + X_r + X_s, Y_r, Z_s, K_prop / 10, -x_f * Z_s, x_f * Y_r])
    nu_dot = np.linalg.solve(M, tau + lift + cross - (C + D) @ nu - g)
    cf, sf, ct, st, cp, sp = (
        math.cos(phi),
        math.sin(phi),
        math.cos(th),
        math.sin(th),
        math.cos(eta[5]),
        math.sin(eta[5]),
    )
    R = np.array([[cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st],
                  [sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf],
                  [-st, ct * sf, ct * cf]])  # fmt: skip
    T = np.array([[1, sf * st / ct, cf * st / ct], [0, cf, -sf], [0, sf / ct, cf / ct]])
    eta_dot = np.concatenate([R @ nu[:3], T @ nu[3:]])
    lim = math.radians(15.0)
    act = [(np.clip(commands[0], -1525, 1525) - n) / 1.0,
           (np.clip(commands[1], -lim, lim) - ds) / 0.1, (np.clip(commands[2], -lim, lim) - dr) / 0.1]  # fmt: skip
    return np.concatenate([eta_dot, nu_dot, act])


def engine_rates(rm, fins, state):
    deta, dnu, _ = remus_rates(rm, fins, tuple(state[:6]), tuple(state[6:12]), tuple(state[12:15]), (0.0, 0.0, 0.0),
                               (0.0,) * 5)  # fmt: skip
    return np.array([*deta, *dnu])


STATE = np.array([3.0, -2.0, 5.0, 0.1, -0.15, 0.7, 1.6, 0.12, -0.08, 0.05, -0.04, 0.09, 1200.0, -0.12, 0.2])


# ------------------------------------------------------------------------------------- hand checks


def test_mass_and_added_mass_of_the_spheroid(remus):
    rm, _, _ = remus
    a, b = 0.8, 0.095
    assert rm.m == pytest.approx(4 / 3 * math.pi * 1026 * a * b * b, rel=1e-15)
    assert rm.m == pytest.approx(31.029, abs=1e-3)  # the PVS docstring rounds it to 31.9 kg
    k1, k2, kp = lamb_k_factors(a, b)
    # a slender spheroid: k1 small, k2 near 1 (Lamb); values for a/b = 8.42
    assert k1 == pytest.approx(0.02704, abs=1e-4) and k2 == pytest.approx(0.9487, abs=1e-3)
    assert 0.0 < kp < 1.0
    assert rm.A_1 == pytest.approx(rm.m * k1) and rm.A_5 == pytest.approx(kp * 0.2 * rm.m * (a * a + b * b))


def test_hoerner_coefficient_is_interpolated_at_half(remus):
    # B / 2T = 0.5 lies between 0.4933 (1.2108) and 0.5585 (1.0836)
    assert hoerner(0.19, 0.19) == pytest.approx(1.2108 + (0.5 - 0.4933) / (0.5585 - 0.4933) * (1.0836 - 1.2108))


def test_hull_drag_at_zero_incidence_and_lift_doing_no_work(remus):
    rm, _, _ = remus
    X, Z = hull_lift_drag(rm, 1.8, 0.0, 1.8)
    assert X == pytest.approx(-0.5 * 1026 * 1.8**2 * 0.42 * math.pi * 0.095**2) and Z == 0.0
    u, w = 1.5, 0.2
    X, Z = hull_lift_drag(rm, u, w, math.hypot(u, w))
    rm0 = rm._replace(CD_0=0.0, oswald=1e300)  # lift only: perpendicular to the flow
    X0, Z0 = hull_lift_drag(rm0, u, w, math.hypot(u, w))
    assert abs(X0 * u + Z0 * w) < 1e-12 * abs(Z0) and Z0 < 0.0 and X < X0


def test_crossflow_drag_is_the_strip_sum(remus):
    rm, _, _ = remus
    k = 0.5 * 1026 * 0.19 * rm.cd_2d * (1.6 / 20)
    Y, N = crossflow_drag(rm, 0.3, 0.0)
    assert Y == pytest.approx(-21 * k * 0.09) and N == pytest.approx(0.0, abs=1e-12)
    Y, N = crossflow_drag(rm, 0.0, 0.5)
    xs = [-0.8 + i * 0.08 for i in range(21)]
    assert Y == pytest.approx(0.0, abs=1e-12)
    assert N == pytest.approx(-k * sum(x * x * abs(x) for x in xs) * 0.25)


def test_restoring_moments(remus):
    rm, _, _ = remus
    K, M = restoring(rm, 0.2, -0.1)
    assert K == pytest.approx(0.02 * rm.W * math.cos(-0.1) * math.sin(0.2))
    assert M == pytest.approx(0.02 * rm.W * math.sin(-0.1))


def test_actuator_forces_by_hand(remus):
    rm, fins, _ = remus
    u, v, w, ds, dr = 1.8, 0.1, -0.05, math.radians(-5), math.radians(10)
    X, Y, Z, K, M, N = actuator_forces(rm, fins, 0.0, ds, dr, 1.8, u, v, w)
    lr = 0.5 * 1026 * (u * u + v * v) * 0.0133 * 0.5
    ls = 0.5 * 1026 * (u * u + w * w) * 0.0133 * 0.7
    assert Y == pytest.approx(-lr * dr) and Z == pytest.approx(-ls * ds)
    assert N == pytest.approx(-0.8 * Y) and M == pytest.approx(0.8 * Z) and K == 0.0
    assert X == pytest.approx(-lr * dr * dr - ls * ds * ds)
    X, *_ = actuator_forces(rm, fins, 1525.0, 0.0, 0.0, 1.8, 1.8, 0.0, 0.0)
    assert X == pytest.approx(59.0, abs=1.0)  # the file's actuator_limits X
    _, _, _, _, M15, N15 = actuator_forces(rm, fins, 0.0, math.radians(15), math.radians(15), 1.8, 1.8, 0.0, 0.0)
    assert abs(M15) == pytest.approx(3.2, abs=0.05) and abs(N15) == pytest.approx(2.3, abs=0.05)  # actuator_limits
    *_, Nsat = actuator_forces(rm, fins, 0.0, 0.0, math.radians(40), 1.8, 1.8, 0.0, 0.0)
    assert Nsat == pytest.approx(N15)  # a deflection beyond the limit acts as the limit


def test_coriolis_terms_match_m2c_with_the_published_zeros(remus):
    rm, _, _ = remus
    MRB, MA = matrices(rm)
    nu = np.array([1.3, -0.2, 0.15, 0.3, -0.25, 0.4])
    assert np.allclose(coriolis_rigid(rm, *nu), m2c(MRB, nu) @ nu, rtol=1e-13, atol=1e-13)
    CA = m2c(MA, nu)
    for i, j in ((4, 0), (0, 4), (4, 2), (2, 4), (5, 0), (0, 5), (5, 1), (1, 5)):
        CA[i, j] = 0.0
    assert np.allclose(coriolis_added(rm, *nu), CA @ nu, rtol=1e-13, atol=1e-13)
    assert abs(nu @ np.array(coriolis_rigid(rm, *nu))) < 1e-12  # no work
    assert abs(nu @ np.array(coriolis_added(rm, *nu))) < 1e-12


def test_mass_solve_is_the_inverse_of_the_mass_matrix(remus):
    rm, _, _ = remus
    MRB, MA = matrices(rm)
    f = np.array([3.0, -1.0, 2.0, 0.5, -0.7, 0.2])
    assert np.allclose(mass_solve(rm, *f), np.linalg.solve(MRB + MA, f), rtol=1e-13)
    assert MRB[0, 4] == pytest.approx(rm.m * 0.02) and MRB[1, 3] == pytest.approx(-rm.m * 0.02)


def test_the_state_derivative_matches_the_matrix_form(remus):
    rm, fins, _ = remus
    ref = reference_rates(rm, fins, STATE, (0.0, 0.0, 0.0))[:12]
    assert np.allclose(engine_rates(rm, fins, STATE), ref, rtol=1e-12, atol=1e-12)


# -------------------------------------------------------------------------------- conservation


def test_mechanical_energy_is_conserved_without_input_and_damping(remus):
    """No current, propeller stopped, fins centred, no damping, drag or cross-flow: E = 1/2 nu'M nu + V is kept
    to RK4's accuracy (V = z_g W (1 - cos phi cos theta))."""
    rm, fins, _ = remus
    rm = rm._replace(D_1=0.0, D_2=0.0, D_3=0.0, D_4=0.0, D_5=0.0, D_6=0.0, CD_0=0.0, oswald=1e300, cd_2d=0.0)
    MRB, MA = matrices(rm)
    M = MRB + MA

    def energy(x):
        return 0.5 * x[6:12] @ M @ x[6:12] + rm.z_g * rm.W * (1 - math.cos(x[3]) * math.cos(x[4]))

    def f(x):
        return np.concatenate([engine_rates(rm, fins, np.concatenate([x, [0.0, 0.0, 0.0]])), np.zeros(0)])

    def drift(h):
        x = np.array([0, 0, 0, 0.3, -0.2, 0.1, 1.2, 0.2, -0.1, 0.2, 0.1, -0.15])
        e0 = energy(x)
        for _ in range(round(20.0 / h)):
            k1 = f(x)
            k2 = f(x + h / 2 * k1)
            k3 = f(x + h / 2 * k2)
            k4 = f(x + h * k3)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        return abs(energy(x) / e0 - 1)

    coarse, fine = drift(0.02), drift(0.01)
    assert fine < 1e-7 and coarse / fine > 14.0  # the drift is integration error: at least 16x smaller at h/2


# ----------------------------------------------------------------------- the engine on the open loop


def _open_loop(dt, duration=60.0):
    sc = load_scenario("remus-open-loop", {"duration": duration, "dt": dt, "output_interval": 1.0})
    return run(sc, load_method("remus-step"))


def test_open_loop_run_stores_the_vehicles_own_columns():
    res = _open_loop(0.01, 5.0)
    for name in ("x", "y", "z", "phi", "theta", "psi", "p", "q", "r", "delta_r", "delta_s", "n_prop"):
        assert name in res.state_names
    for name in ("u", "v", "w", "K_tau"):
        assert name in res.signal_names
    s = dict(zip(res.signal_names, res.signals[-1], strict=True))
    x = dict(zip(res.state_names, res.states[-1], strict=True))
    assert s["u"] == x["u_r"] and s["v"] == x["v_r"]  # no current: over ground = relative
    assert x["n_prop"] < 1525.0 and abs(x["delta_r"]) <= math.radians(15.0)


def test_rk4_is_fourth_order_on_the_open_loop_plant():
    finals = {dt: _open_loop(dt, 20.0).states[-1, :12] for dt in (0.04, 0.02, 0.01, 0.005)}
    e1 = np.abs(finals[0.04] - finals[0.005]).max()
    e2 = np.abs(finals[0.02] - finals[0.005]).max()
    e3 = np.abs(finals[0.01] - finals[0.005]).max()
    # against the finest: e(h) ~ C h^4 (1 - (h_f/h)^4), so successive ratios are ~16
    order = math.log2((e1 - e3 * (1 - 1 / 16)) / max(e2, 1e-300)) if e2 > 0 else 4.0
    assert 3.5 < math.log2(e1 / e2) < 4.6 and order > 3.0


def test_open_loop_agrees_with_dop853_on_the_same_equations(remus):
    """60 s of the PVS step manoeuvre: the engine's RK4 at 0.01 s against scipy's DOP853 (rtol 1e-12) on the
    independent matrix form, integrated piece by piece between the command switches."""
    rm, fins, _ = remus
    res = _open_loop(0.01, 60.0)
    idx = [STATES.index(n) for n in ("x", "y", "z", "phi", "theta", "psi", "u_r", "v_r", "w_r", "p", "q", "r",
                                     "n_prop", "delta_s", "delta_r")]  # fmt: skip
    ours = res.states[-1, idx]
    x = np.zeros(15)
    d5 = math.radians(5.0)
    for t0, t1, cmd in ((0.0, 50.0, (1525.0, -d5, d5)), (50.0, 60.0, (1525.0, 0.0, d5))):
        sol = solve_ivp(lambda t, s, c=cmd: reference_rates(rm, fins, s, c), (t0, t1), x, method="DOP853",
                        rtol=1e-12, atol=1e-12)  # fmt: skip
        x = sol.y[:, -1]
    scale = np.maximum(np.abs(x), 1e-3)
    assert np.max(np.abs(ours - x) / scale) < 1e-6


def test_initial_roll_is_a_6dof_entry_and_matches_dop853_from_a_rolled_start(remus):
    rm, fins, _ = remus
    start = {"x": 0.0, "y": 0.0, "z": 0.0, "theta": 0.05, "psi": 0.3, "u_r": 1.0, "v_r": 0.1, "w_r": -0.05,
             "q": 0.02, "r": -0.03, "phi": 0.3, "p": 0.1}  # fmt: skip
    sc = load_scenario("remus-open-loop", {"duration": 20.0, "initial": start, "output_interval": 1.0})
    res = run(sc, load_method("remus-step"))
    names = ("x", "y", "z", "phi", "theta", "psi", "u_r", "v_r", "w_r", "p", "q", "r", "n_prop", "delta_s", "delta_r")
    ours = res.states[-1, [STATES.index(n) for n in names]]
    x0 = np.array([start.get(n, 0.0) for n in names])
    d5 = math.radians(5.0)
    sol = solve_ivp(lambda t, s: reference_rates(rm, fins, s, (1525.0, -d5, d5)), (0.0, 20.0), x0, method="DOP853",
                    rtol=1e-12, atol=1e-12)  # fmt: skip
    x = sol.y[:, -1]
    assert np.max(np.abs(ours - x) / np.maximum(np.abs(x), 1e-3)) < 1e-6
    with pytest.raises(Exception, match="initial.phi: the table1 plant has no roll"):
        load_scenario("case2", {"initial": {**start, "phi": 0.3}})
