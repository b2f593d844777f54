"""Straight segments between waypoints, ALOS3D's paths (MSS GNC/ALOS3D.m; issue 28): the table, the frame and
the published errors R_y(pi_v)^T R_z(pi_h)^T (p - p_k)."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from auvbench.config import ConfigError, load_scenario
from auvbench.model.paths import (
    FRAME_STANDARD,
    PATH_TYPES,
    SEGMENTS,
    frame_angles,
    frame_axes,
    path_point,
    path_tuple,
    position_error,
)

POINTS = [[0.0, 0.0, 0.0], [3.0, 4.0, 0.0], [3.0, 4.0, 12.0]]


def test_points_along_the_segments_by_hand_and_the_last_one_extended():
    prm = path_tuple("segments", {"points": POINTS})
    assert PATH_TYPES["segments"].code == SEGMENTS
    assert path_point(SEGMENTS, prm, 2.5) == pytest.approx((1.5, 2.0, 0.0, 0.6, 0.8, 0.0, 0.0, 0.0, 0.0))
    assert path_point(SEGMENTS, prm, 11.0) == pytest.approx((3.0, 4.0, 6.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0))
    assert path_point(SEGMENTS, prm, 20.0)[:3] == pytest.approx((3.0, 4.0, 15.0))  # 3 m past the last waypoint
    assert path_point(SEGMENTS, prm, 5.0)[:3] == pytest.approx((3.0, 4.0, 0.0))  # the waypoint: the next segment


def _mss_errors(p, a, b):
    """MSS ALOS3D.m: pi_h, pi_v of segment a -> b and e = Ry(pi_v)' Rz(pi_h)' (p - a)."""
    pi_h = math.atan2(b[1] - a[1], b[0] - a[0])
    pi_v = math.atan2(-(b[2] - a[2]), math.hypot(b[0] - a[0], b[1] - a[1]))
    Rz = np.array([[math.cos(pi_h), -math.sin(pi_h), 0], [math.sin(pi_h), math.cos(pi_h), 0], [0, 0, 1]])
    Ry = np.array([[math.cos(pi_v), 0, math.sin(pi_v)], [0, 1, 0], [-math.sin(pi_v), 0, math.cos(pi_v)]])
    return pi_h, pi_v, Ry.T @ Rz.T @ (np.asarray(p) - np.asarray(a))


coordinate = st.floats(-500.0, 500.0)


@given(st.lists(coordinate, min_size=9, max_size=9), st.floats(0.0, 1.0))
def test_the_frame_and_errors_on_a_segment_are_alos3ds(values, where):
    a, b, p = np.array(values[:3]), np.array(values[3:6]), np.array(values[6:])
    if math.hypot(*(b[:2] - a[:2])) < 1.0:  # a vertical segment has no heading (MSS's atan2(0, 0) = 0)
        return
    prm = path_tuple("segments", {"points": [list(a), list(b)]})
    s = where * float(np.linalg.norm(b - a))
    x, y, z, x1, y1, z1, _, _, _ = path_point(SEGMENTS, prm, s)
    pi_h, pi_v, e_mss = _mss_errors(p, a, b)
    theta_f, psi_f = frame_angles(x1, y1, z1)
    assert theta_f == pytest.approx(pi_v, abs=1e-12) and psi_f == pytest.approx(pi_h, abs=1e-12)
    xe, ye, ze = position_error(FRAME_STANDARD, *frame_axes(x1, y1, z1), p[0] - x, p[1] - y, p[2] - z)
    scale = 1.0 + float(np.abs(p - a).max())
    assert ye == pytest.approx(e_mss[1], abs=1e-9 * scale) and ze == pytest.approx(e_mss[2], abs=1e-9 * scale)
    assert xe == pytest.approx(e_mss[0] - s, abs=1e-9 * scale)  # along-track: measured from the target at s


def test_a_segments_path_in_a_scenario_file_and_its_errors():
    sc = load_scenario("case1", {"path": {"type": "segments", "points": POINTS, "s_range": [0.0, 17.0]}})
    assert sc.path_params["points"] == POINTS
    with pytest.raises(ConfigError, match=r"path.points: expected at least 2 waypoints"):
        load_scenario("case1", {"path": {"type": "segments", "points": [[0.0, 0.0, 0.0]], "s_range": [0.0, 1.0]}})
