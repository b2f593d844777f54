"""The vehicle's propeller and fins: every map against hand-computed values, every inverse, the limits."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from auvbench.config import load_scenario
from auvbench.model.actuators import fins_model
from auvbench.model.actuators.fins import (
    achieved_forces,
    allocate,
    fin_forces,
    propeller_rpm_for,
    propeller_thrust,
    propeller_torque,
    servo_rate,
)
from auvbench.model.actuators.forces import rate_limited_rate, saturate

RHO = 1026.0
FINS = fins_model(load_scenario("realistic-case2").actuators)


@pytest.fixture(scope="module")
def fins():
    return FINS


def test_propeller_thrust_by_hand(fins):
    # Fossen's open-water model at 1,525 rpm and 1.8 m/s: T = rho D^4 (K_T0 n^2 + (K_Tmax - K_T0)/J_max Va/D n)
    n, va = 1525 / 60, 0.944 * 1.8
    t = RHO * 0.14**4 * (0.4566 * n * n + (0.1798 - 0.4566) / 0.6632 * (va / 0.14) * n)
    assert propeller_thrust(fins, 1525.0, 1.8) == pytest.approx(0.9 * t)
    assert propeller_thrust(fins, 1525.0, 1.8) == pytest.approx(59.0, abs=0.05)  # the issue's ~59 N
    assert propeller_thrust(fins, -600.0, 1.0) == pytest.approx(-0.9 * RHO * 0.14**4 * 0.4566 * 10.0**2)
    assert propeller_torque(fins, 1525.0, 0.0) == pytest.approx(RHO * 0.14**5 * 0.07 * n * n)


def test_the_drag_at_the_design_speed_needs_1180_rpm(fins):
    drag = (8.105 + 3.9 * 1.8) * 1.8  # Table 1: d1(u) u at 1.8 m/s
    assert propeller_rpm_for(fins, drag, 1.8) == pytest.approx(1179.0, abs=1.0)


@given(st.floats(-1525.0, 1525.0), st.floats(0.0, 2.5))
def test_the_propeller_inverse_inverts(n, u):
    a = FINS
    thrust = propeller_thrust(a, n, u)
    back = propeller_rpm_for(a, thrust, u)
    assert propeller_thrust(a, back, u) == pytest.approx(thrust, abs=1e-9)  # f(f^-1(T)) = T always
    if n < -1e-3 or thrust > 0.0:  # where the map is one to one (a slow forward propeller on a moving hull
        assert back == pytest.approx(n, abs=1e-6 * 1525)  # makes drag, as reverse does: there it is not)


def test_fin_forces_by_hand(fins):
    d = math.radians(10.0)
    k = 0.5 * RHO * 0.0133 * 3.1
    X, Y, Z, M, N = fin_forces(fins, d, -d, 1.8, 0.2, -0.1)
    assert Z == pytest.approx(-k * (1.8**2 + 0.1**2) * d)  # stern planes: heave force from the vertical flow
    assert Y == pytest.approx(k * (1.8**2 + 0.2**2) * d)  # rudder at -10 deg: sway force from the horizontal flow
    assert M == pytest.approx(0.855 * Z) and N == pytest.approx(-0.855 * Y)  # M = -x_s Z, N = x_r Y
    assert X == pytest.approx(-k * (1.8**2 + 0.1**2) * d * d - k * (1.8**2 + 0.2**2) * d * d)  # induced drag
    assert fin_forces(fins, math.radians(15), math.radians(15), 1.8, 0, 0)[4] == pytest.approx(15.34, abs=0.01)


def test_stall_holds_the_lift(fins):
    stalled = fins._replace(stall_s=math.radians(12.0))
    assert fin_forces(stalled, math.radians(15), 0.0, 1.8, 0, 0)[2] == pytest.approx(
        fin_forces(fins, math.radians(12), 0.0, 1.8, 0, 0)[2]
    )


@given(st.floats(-10.0, 10.0), st.floats(-10.0, 10.0), st.floats(5.0, 45.0), st.floats(0.6, 2.4))
def test_the_allocation_inverts_the_maps_inside_the_limits(M, N, X, u):
    a = FINS
    n, ds, dr, sat_n, sat_s, sat_r = allocate(a, X, M, N, u, 0.0, 0.0)
    fX, _, _, fM, fN = achieved_forces(a, n, ds, dr, u, 0.0, 0.0)
    if not sat_s:
        assert fM == pytest.approx(M, abs=1e-9)
    if not sat_r:
        assert fN == pytest.approx(N, abs=1e-9)
    if not (sat_n or sat_s or sat_r):
        assert fX == pytest.approx(X, abs=1e-9)  # the thrust also makes up the fins' drag
    assert abs(ds) <= a.max_s and abs(dr) <= a.max_r and abs(n) <= a.max_rpm


def test_the_allocation_saturates_and_says_so(fins):
    n, ds, dr, sat_n, sat_s, sat_r = allocate(fins, 500.0, 100.0, -100.0, 1.8, 0.0, 0.0)
    assert (ds, dr, n) == (-fins.max_s, -fins.max_r, fins.max_rpm)  # M = x_s k delta with x_s < 0
    assert (sat_n, sat_s, sat_r) == (1.0, 1.0, 1.0)
    # below u_min the maps are inverted at u_min, not at a vanishing speed
    assert allocate(fins, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0)[1] == allocate(fins, 0.0, 0.5, 0.0, 0.3, 0.0, 0.0)[1]


def test_servo_and_force_actuator_laws():
    assert servo_rate(0.2, 0.0, 0.1, math.radians(40.0)) == pytest.approx(math.radians(40.0))  # slewing
    assert servo_rate(0.01, 0.0, 0.1, math.radians(40.0)) == pytest.approx(0.1)  # first order
    assert saturate(5.0, 3.0) == 3.0 and saturate(-5.0, 3.0) == -3.0 and saturate(1.0, math.inf) == 1.0
    assert rate_limited_rate(10.0, 0.0, 0.05, 50.0) == 50.0
    assert rate_limited_rate(1.0, 0.0, 0.05, 50.0) == pytest.approx(20.0)


def test_the_vehicle_files_limits_are_what_its_actuators_give_at_the_design_speed(fins):
    limits = load_scenario("case2").resolved["vehicle"]["actuator_limits"]
    assert limits["X"] == pytest.approx(propeller_thrust(fins, fins.max_rpm, 1.8), abs=0.1)
    _, _, _, M, N = fin_forces(fins, fins.max_s, fins.max_r, 1.8, 0.0, 0.0)
    assert limits["M"] == pytest.approx(abs(M), abs=0.5) and limits["N"] == pytest.approx(N, abs=0.5)
    assert np.isclose(N, 15.34, atol=0.01)


def test_fin_sources():
    """Every number the vehicle files name for their fins, recomputed from the files (issue 24)."""
    d15, u = math.radians(15.0), 1.8
    table1 = fins_model(load_scenario("realistic-case2").actuators)
    remus = fins_model(load_scenario("remus-case2").actuators)
    # Table 1's fins: 21.2 kg/(m rad) of side force and 18.1 kg/rad of moment per u^2 delta, 15.3 N m
    k = 0.5 * RHO * table1.area_r * table1.lift_r
    assert k == pytest.approx(21.2, abs=0.05) and -table1.x_r * k == pytest.approx(18.1, abs=0.05)
    n15 = fin_forces(table1, d15, d15, u, 0.0, 0.0)[4]
    m15 = fin_forces(table1, d15, d15, u, 0.0, 0.0)[3]
    assert n15 == pytest.approx(15.3, abs=0.05) and abs(m15) == pytest.approx(15.3, abs=0.05)
    # Prestero's tabulated REMUS coefficients (Y_uudr = 9.64 kg/(m rad), N_uudr = -6.15 kg/rad at -0.638 m)
    prestero = 6.15 * u * u * d15
    assert 0.638 * 9.64 == pytest.approx(6.15, abs=0.005)  # his N_uudr is x_fin Y_uudr
    assert prestero == pytest.approx(5.2, abs=0.05)
    assert k / 9.64 == pytest.approx(2.2, abs=0.05) and n15 / prestero == pytest.approx(2.9, abs=0.05)
    # Fossen's simulator (the REMUS 100 file): 2.3 N m rudder, 3.2 N m stern planes
    n_fossen, m_fossen = fin_forces(remus, d15, d15, u, 0.0, 0.0)[4], abs(fin_forces(remus, d15, d15, u, 0, 0)[3])
    assert n_fossen == pytest.approx(2.3, abs=0.05) and m_fossen == pytest.approx(3.2, abs=0.05)
    assert n15 / n_fossen == pytest.approx(6.6, abs=0.05) and n15 / m_fossen == pytest.approx(4.7, abs=0.05)
    # the authority sweep's marks: the scale of Table 1's fins that gives each published moment
    assert prestero / n15 == pytest.approx(0.34, abs=0.005)
    assert n_fossen / n15 == pytest.approx(0.15, abs=0.005) and m_fossen / n15 == pytest.approx(0.21, abs=0.005)


def test_the_fins_make_case_2_s_tightest_bend_and_prestero_s_would_not():
    """The file's reason for its fins: 8.9 deg of rudder in case 2's steady tightest turn at 1.8 m/s; with
    Prestero's tabulated coefficients (an effective lift slope 2 x 9.64/(rho A) at his lever) 23 deg."""
    from auvbench.model.feasibility import steady_turn, tightest_turn

    sc = load_scenario("realistic-case2")
    veh = sc.plant
    _, r = tightest_turn(sc.path_type, sc.path_params, sc.s_range, 1.8)
    table1 = fins_model(sc.actuators)
    assert math.degrees(steady_turn(veh, 1.8, r, table1)[2]) == pytest.approx(8.9, abs=0.05)
    c = 2 * 9.64 / (RHO * table1.area_r)
    prestero = table1._replace(lift_r=c, lift_s=c, x_r=-0.638, x_s=-0.638)
    assert math.degrees(steady_turn(veh, 1.8, r, prestero)[2]) == pytest.approx(23.4, abs=0.1)
