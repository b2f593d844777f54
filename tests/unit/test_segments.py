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
    switch_segment,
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


# ------------------------------------------------------------------------------------ the switching circle

SQUARE = [[0.0, 0.0, 0.0], [100.0, 0.0, 0.0], [100.0, 100.0, 0.0], [0.0, 100.0, 0.0]]


def _switch(s, p, radius=5.0, points=SQUARE):
    prm = path_tuple("segments", {"points": points, "switch_radius": radius})
    return switch_segment(prm, s, *p)


def test_the_switch_moves_the_target_to_the_next_waypoint_inside_the_circle_by_hand():
    # on segment 0 (s = 90), the next waypoint (100, 0, 0) is 4.0 m away (inside 5 m): s jumps to 100
    assert _switch(90.0, (96.0, 0.0, 0.0)) == 100.0
    assert _switch(90.0, (97.0, 3.0, 2.0)) == 100.0  # 3^2 + 3^2 + 2^2 = 22 < 25, in 3-D
    assert _switch(90.0, (95.0, 0.0, 0.0)) == 90.0  # 5.0 m: on the circle, not inside (MSS: d < R_switch)
    assert _switch(90.0, (97.0, 4.0, 0.0)) == 90.0  # 5.0 m off the corner
    # on segment 1 (s = 150) the next waypoint is (100, 100, 0), 200 along the path
    assert _switch(150.0, (101.0, 98.0, -1.0)) == 200.0
    # a vehicle near a waypoint that is not the end of its target's segment does not switch
    assert _switch(40.0, (100.0, 100.0, 0.0)) == 40.0


def test_the_last_segment_and_a_zero_radius_never_switch():
    assert _switch(250.0, (0.0, 100.0, 0.0)) == 250.0  # the last segment goes on beyond its end
    assert _switch(399.0, (0.0, 101.0, 0.0)) == 399.0
    assert _switch(99.0, (100.0, 0.0, 0.0), radius=0.0) == 99.0


def test_the_switch_latches_while_inside_the_circle():
    """A target that slid back onto the old segment is put on the waypoint again while the vehicle is inside."""
    s = _switch(90.0, (98.0, 1.0, 0.0))
    assert s == 100.0
    assert _switch(s, (98.5, 1.0, 0.0)) == 100.0  # already on the new segment: unchanged
    assert _switch(99.7, (98.5, 1.0, 0.0)) == 100.0  # slid back: on the waypoint again


def test_the_switching_radius_is_checked_in_the_scenario_file():
    sampled = {"control": {"rate_hz": 10}}
    path = {"type": "segments", "points": SQUARE, "s_range": [0.0, 300.0]}
    sc = load_scenario("case1", {**sampled, "path": {**path, "switch_radius": 5.0}})
    assert sc.path_params["switch_radius"] == 5.0
    assert load_scenario("case1", {"path": path}).path_params["switch_radius"] == 0.0
    with pytest.raises(ConfigError, match=r"path.switch_radius: expected a number >= 0 below the shortest segment"):
        load_scenario("case1", {**sampled, "path": {**path, "switch_radius": 100.0}})  # holds two waypoints
    with pytest.raises(ConfigError, match=r"path.switch_radius: expected a number >= 0"):
        load_scenario("case1", {**sampled, "path": {**path, "switch_radius": -1.0}})
    with pytest.raises(ConfigError, match=r"path.switch_radius: the switch happens at a control sample"):
        load_scenario("case1", {"path": {**path, "switch_radius": 5.0}})
