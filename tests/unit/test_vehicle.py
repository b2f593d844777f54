"""Eqs (3)-(4) and the derived quantities of docs/model.md §1, against hand-computed values."""

import math

import pytest

from auvbench.model.vehicle import (
    current_in_body,
    damping,
    flow_angles,
    kinematics,
    kinetics,
    make_vehicle,
    model_terms,
    table1_of,
)


def test_derived_masses_of_table1(table1):
    # m1 = m - X_udot = 33.68 + 0.93, m2 = m3 = 33.68 + 35.5, m4 = m5 = 3.54 + 4.88
    assert table1.m1 == pytest.approx(34.61)
    assert table1.m2 == pytest.approx(69.18)
    assert table1.m3 == pytest.approx(69.18)
    assert table1.m4 == pytest.approx(8.42)
    assert table1.m5 == pytest.approx(8.42)


def test_make_vehicle_round_trip_and_rejects_unknown(table1):
    assert make_vehicle(**table1_of(table1)) == table1
    with pytest.raises(ValueError):
        make_vehicle(**table1_of(table1), extra=1.0)


def test_damping_uses_absolute_relative_velocities(table1):
    d = damping(table1, -1.0, 0.5, -0.2, 0.1, -0.3)
    assert d[0] == pytest.approx(8.105 + 3.9 * 1.0)
    assert d[1] == pytest.approx(62.025 + 131.0 * 0.5)
    assert d[2] == pytest.approx(61.701 + 131.0 * 0.2)
    assert d[3] == pytest.approx(42.637 + 188.0 * 0.1)
    assert d[4] == pytest.approx(48.776 + 94.0 * 0.3)


def test_kinematics_pure_surge_with_current():
    # theta = psi = 0: xdot = u_r + current, ydot = v_r + current, zdot = w_r + current (eq 3)
    assert kinematics(0.0, 0.0, 1.5, 0.2, -0.1, 0.3, 0.4, 0.15, 0.15, 0.1) == pytest.approx((1.65, 0.35, 0.0, 0.3, 0.4))


def test_kinematics_heading_and_pitch():
    # psi = 90 deg: surge goes east; theta = 30 deg: surge climbs (z down) and psidot = r / cos(theta)
    th = math.radians(30.0)
    xd, yd, zd, thd, psd = kinematics(th, math.pi / 2, 2.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0)
    assert xd == pytest.approx(0.0, abs=1e-15)
    assert yd == pytest.approx(2.0 * math.cos(th))
    assert zd == pytest.approx(-2.0 * math.sin(th))
    assert psd == pytest.approx(0.5 / math.cos(th))


def test_kinetics_surge_equilibrium_thrust(table1):
    # At u_r = 1 m/s straight and level, X = d1 = 8.105 + 3.9 = 12.005 N holds the speed.
    acc = kinetics(table1, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 12.005, 0, 0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    assert acc == pytest.approx((0.0, 0.0, 0.0, 0.0, 0.0), abs=1e-12)


def test_kinetics_coupling_terms(table1):
    # u_r = 1, r = 0.1: vdot = -m1 u r / m2; u_r = 1, q = 0.1: wdot = (m z_g q^2 + m1 u q - d3 w)/m3, with w = 0
    _, vdot, _, _, rdot = kinetics(table1, 0.0, 1.0, 0.0, 0.0, 0.0, 0.1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0)
    assert vdot == pytest.approx(-34.61 * 0.1 / 69.18)
    assert rdot == pytest.approx(-(48.776 + 94.0 * 0.1) * 0.1 / 8.42)
    _, _, wdot, qdot, _ = kinetics(table1, 0.0, 1.0, 0.0, 0.0, 0.1, 0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0)
    assert wdot == pytest.approx((33.68 * 0.02 * 0.01 + 34.61 * 0.1) / 69.18)
    assert qdot == pytest.approx(-(42.637 + 188.0 * 0.1) * 0.1 / 8.42)


def test_kinetics_restoring_moment_in_newton_metres(table1):
    # docs/model.md §1: M_g = z_g G sin(theta) is a moment divided by m4 like the others.
    qdot = kinetics(table1, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0)[3]
    assert qdot == pytest.approx(-0.02 * 347.9 * math.sin(0.1) / 8.42)


def test_kinetics_adds_inputs_and_disturbances(table1):
    base = kinetics(table1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0)
    acc = kinetics(table1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.461, 0.0, 0.0, 0.842, -0.842, 0.1, 0.2, 0.3, 0.4, 0.5)
    assert [a - b for a, b in zip(acc, base, strict=True)] == pytest.approx([0.2, 0.2, 0.3, 0.5, 0.4])


def test_kinetics_side_forces_of_the_fins_enter_sway_and_heave(table1):
    base = kinetics(table1, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0)
    acc = kinetics(table1, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0, 6.918, -3.459, 0, 0, 0, 0, 0, 0, 0)
    assert [a - b for a, b in zip(acc, base, strict=True)] == pytest.approx([0.0, 0.1, -0.05, 0.0, 0.0])  # Y/m2, Z/m3


def test_model_terms_match_kinetics(table1):
    state = (0.05, 1.2, 0.1, -0.05, 0.02, -0.03)
    f1, f2, f3 = model_terms(table1, *state)
    acc = kinetics(table1, *state, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0)
    assert acc[0] == pytest.approx(f1 / table1.m1)
    assert acc[3] == pytest.approx(f2 / table1.m4)
    assert acc[4] == pytest.approx(f3 / table1.m5)


def test_current_in_body_inverts_the_kinematic_rotation():
    th, ps = 0.3, -1.1
    uc, vc, wc = current_in_body(th, ps, 0.15, -0.2, 0.1)
    # rotating the body-frame current back with eq (3)'s matrix gives the earth-frame current
    back = kinematics(th, ps, uc, vc, wc, 0.0, 0.0, 0.0, 0.0, 0.0)[:3]
    assert back == pytest.approx((0.15, -0.2, 0.1))


def test_flow_angles_eq7():
    alpha, beta = flow_angles(2.0, 0.2, -0.1)
    assert alpha == pytest.approx(-math.atan(-0.1 / 2.0))
    assert beta == pytest.approx(math.atan(0.2 / 2.0))
