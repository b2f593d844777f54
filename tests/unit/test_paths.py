"""Path geometry, eqs (5)-(8), (37), and c_max of eq (12)."""

import math

import numpy as np
import pytest

from auvbench.model.paths import (
    FRAME_PAPER_EQ8,
    FRAME_STANDARD,
    LINE,
    PATH_TYPES,
    S_CURVE,
    frame_angles,
    frame_axes,
    frame_rates,
    max_rates,
    pack_params,
    path_point,
    position_error,
    rotation_matrix,
)

S37 = pack_params((50.0, 50.0, 0.1))  # eq (37)


def test_s_curve_is_eq37():
    x, y, z, x1, y1, z1, *_ = path_point(S_CURVE, S37, 25.0)
    assert (x, y, z) == pytest.approx((25.0, 50.0, 2.5))
    assert (x1, y1, z1) == pytest.approx((1.0, 0.0, 0.1), abs=1e-12)


@pytest.mark.parametrize("s", [0.0, 12.3, 37.5, 81.0])
def test_s_curve_derivatives_match_finite_differences(s):
    h = 1e-5
    p = np.array(path_point(S_CURVE, S37, s))
    lo, hi = np.array(path_point(S_CURVE, S37, s - h)), np.array(path_point(S_CURVE, S37, s + h))
    np.testing.assert_allclose(p[3:6], (hi[:3] - lo[:3]) / (2 * h), rtol=1e-7, atol=1e-8)
    np.testing.assert_allclose(p[6:9], (hi[3:6] - lo[3:6]) / (2 * h), rtol=1e-6, atol=1e-7)


def test_frame_angles_of_a_straight_line():
    heading, dive = 0.7, 0.2
    prm = pack_params((1.0, 2.0, 3.0, heading, dive))
    *_, x1, y1, z1, x2, y2, z2 = path_point(LINE, prm, 4.0)
    theta_f, psi_f = frame_angles(x1, y1, z1)
    # eq (5): z down, so a dive (z increasing) is a negative pitch
    assert theta_f == pytest.approx(-dive)
    assert psi_f == pytest.approx(heading)
    c_f, c_u, speed = frame_rates(x1, y1, z1, x2, y2, z2)
    assert (c_f, c_u, speed) == pytest.approx((0.0, 0.0, 1.0))


def test_s_curve_yaw_rate_per_arc_length_is_curvature_at_the_crest():
    # At s = 25 the S-curve's horizontal curvature is A (pi/P)^2 and |p'| = sqrt(1 + 0.01).
    *_, x1, y1, z1, x2, y2, z2 = path_point(S_CURVE, S37, 25.0)
    c_f, c_u, speed = frame_rates(x1, y1, z1, x2, y2, z2)
    assert speed == pytest.approx(math.sqrt(1.01))
    assert c_u == pytest.approx(-50.0 * (math.pi / 50.0) ** 2 / math.sqrt(1.01))
    assert c_f == pytest.approx(0.0, abs=1e-15)  # h' = 0 at the crest


def test_frame_rates_match_numerical_derivatives_of_eq5():
    s, h = 10.0, 1e-5

    def angles(s):
        pt = path_point(S_CURVE, S37, s)
        return frame_angles(*pt[3:6])

    (tl, pl), (th, ph) = angles(s - h), angles(s + h)
    pt = path_point(S_CURVE, S37, s)
    c_f, c_u, speed = frame_rates(*pt[3:])
    assert c_u * speed == pytest.approx((ph - pl) / (2 * h), rel=1e-7)
    assert c_f * speed == pytest.approx((th - tl) / (2 * h), rel=1e-6)


def test_standard_frame_rows_are_tangent_normal_binormal():
    theta_f, psi_f = -0.1, 0.8
    R = rotation_matrix(FRAME_STANDARD, theta_f, psi_f)
    ct, st, cp, sp = math.cos(theta_f), math.sin(theta_f), math.cos(psi_f), math.sin(psi_f)
    np.testing.assert_allclose(R[0], [cp * ct, sp * ct, -st])  # the path tangent
    np.testing.assert_allclose(R[1], [-sp, cp, 0.0])
    np.testing.assert_allclose(R[2], [cp * st, sp * st, ct])
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-15)


def test_paper_eq8_frame_is_the_printed_matrix():
    theta_f, psi_f = -0.1, 0.8
    ct, st, cp, sp = math.cos(theta_f), math.sin(theta_f), math.cos(psi_f), math.sin(psi_f)
    printed = [[cp * ct, sp, -cp * st], [-sp * ct, cp, sp * st], [st, 0.0, ct]]
    np.testing.assert_allclose(rotation_matrix(FRAME_PAPER_EQ8, theta_f, psi_f), printed)


def test_position_error_of_a_point_ahead_left_below():
    # path along x: a point 1 ahead, 2 to starboard (y), 3 below (z) has errors (1, 2, 3)
    assert position_error(FRAME_STANDARD, 1.0, 0.0, 1.0, 0.0, 1.0, 2.0, 3.0) == pytest.approx((1.0, 2.0, 3.0))


def test_max_rates_of_eq37_and_the_zero_rule():
    cf_max, cu_max = max_rates(S_CURVE, S37, 0.0, 100.0)
    assert cu_max == pytest.approx(50.0 * (math.pi / 50.0) ** 2 / math.sqrt(1.01), rel=1e-9)
    assert cf_max > 0.0
    assert max_rates(LINE, pack_params((0.0, 0.0, 0.0, 0.3, 0.1)), 0.0, 100.0) == (0.0, 0.0)


def test_path_registry_names_codes_and_defaults():
    assert PATH_TYPES["s-curve"].code == S_CURVE and PATH_TYPES["line"].code == LINE
    for ptype in PATH_TYPES.values():
        assert set(ptype.defaults) == set(ptype.params)


@pytest.mark.parametrize("s", [0.0, 10.0, 25.0, 60.0])
def test_frame_axes_are_cos_and_sin_of_the_eq5_angles(s):
    _, _, _, x1, y1, z1, *_ = path_point(S_CURVE, S37, s)
    theta_f, psi_f = frame_angles(x1, y1, z1)
    expected = (math.cos(theta_f), math.sin(theta_f), math.cos(psi_f), math.sin(psi_f))
    assert frame_axes(x1, y1, z1) == pytest.approx(expected, rel=1e-15, abs=1e-15)


def _curvature(pt):
    d1, d2 = np.array(pt[3:6]), np.array(pt[6:9])
    return np.linalg.norm(np.cross(d1, d2)) / np.linalg.norm(d1) ** 3


@pytest.mark.parametrize("radius,pitch", [(20.0, 1.0), (5.0, 3.0), (10.0, -2.0)])
def test_helix_is_arc_length_with_curvature_r_over_r2_plus_c2(radius, pitch):
    from auvbench.model.paths import HELIX

    prm = pack_params((1.0, 2.0, 3.0, radius, pitch, 0.3))
    for s in (0.0, 7.0, 40.0):
        pt = path_point(HELIX, prm, s)
        assert np.linalg.norm(pt[3:6]) == pytest.approx(1.0)
        assert _curvature(pt) == pytest.approx(radius / (radius**2 + pitch**2))
        h = 1e-5
        lo, hi = np.array(path_point(HELIX, prm, s - h)), np.array(path_point(HELIX, prm, s + h))
        np.testing.assert_allclose(pt[3:6], (hi[:3] - lo[:3]) / (2 * h), atol=1e-8)
        np.testing.assert_allclose(pt[6:9], (hi[3:6] - lo[3:6]) / (2 * h), atol=1e-7)
    cf_max, cu_max = max_rates(HELIX, prm, 0.0, 200.0)
    assert cf_max == 0.0  # the pitch channel of a helix has no rate: the zero-curvature rule applies
    assert cu_max == pytest.approx(1.0 / math.sqrt(radius**2 + pitch**2))


@pytest.mark.parametrize("s", [0.0, 3.0, 31.0])
def test_helix_frames_are_orthonormal(s):
    from auvbench.model.paths import HELIX

    pt = path_point(HELIX, pack_params((0.0, 0.0, 0.0, 15.0, 2.0, 0.0)), s)
    theta_f, psi_f = frame_angles(*pt[3:6])
    R = rotation_matrix(FRAME_STANDARD, theta_f, psi_f)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(R[0], pt[3:6], atol=1e-12)  # the tangent


def test_waypoint_spline_passes_through_its_points_with_analytic_derivatives():
    from auvbench.model.paths import WAYPOINTS, path_tuple, spline_table

    pts = [[0.0, 0.0, 0.0], [30.0, 10.0, 2.0], [60.0, -5.0, 6.0], [90.0, 0.0, 8.0]]
    prm = path_tuple("waypoints", {"points": pts})
    _, s_end = spline_table(pts)
    knots = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(np.array(pts), axis=0), axis=1))])
    assert s_end == pytest.approx(knots[-1])
    for s, p in zip(knots, pts, strict=True):
        np.testing.assert_allclose(path_point(WAYPOINTS, prm, float(s))[:3], p, atol=1e-9)
    for s in (5.0, 33.3, 71.0):
        pt = np.array(path_point(WAYPOINTS, prm, s))
        h = 1e-5
        lo, hi = np.array(path_point(WAYPOINTS, prm, s - h)), np.array(path_point(WAYPOINTS, prm, s + h))
        np.testing.assert_allclose(pt[3:6], (hi[:3] - lo[:3]) / (2 * h), atol=1e-7)
        np.testing.assert_allclose(pt[6:9], (hi[3:6] - lo[3:6]) / (2 * h), atol=1e-6)
        theta_f, psi_f = frame_angles(*pt[3:6])
        R = rotation_matrix(FRAME_STANDARD, theta_f, psi_f)
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(path_point(WAYPOINTS, prm, 0.0)[6:9], 0.0, atol=1e-12)  # natural ends
