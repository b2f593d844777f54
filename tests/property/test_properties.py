"""Property tests (hypothesis) for angles, geometry and metrics."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from auvbench.core.angles import wrap
from auvbench.core.metrics import mae, rmse
from auvbench.model.guidance.alos import lookahead_distance
from auvbench.model.paths import (
    FRAME_PAPER_EQ8,
    FRAME_STANDARD,
    S_CURVE,
    pack_params,
    path_point,
    position_error,
    rotation_matrix,
)

angle = st.floats(-1e4, 1e4, allow_nan=False)
small = st.floats(-1.5, 1.5, allow_nan=False)
finite = st.floats(-1e3, 1e3, allow_nan=False)


@given(angle)
def test_wrap_into_minus_pi_pi(a):
    w = wrap(a)
    assert -math.pi <= w < math.pi
    # the same angle: a differs from w by a whole number of turns (to round-off of the large a)
    turns = (a - w) / (2 * math.pi)
    assert abs(turns - round(turns)) < 1e-9 * max(1.0, abs(a))


@given(st.floats(-1e-300, 1e-300))
def test_wrap_of_tiny_negative_is_not_pi(a):
    assert wrap(a - math.pi) == -math.pi or -math.pi <= wrap(a - math.pi) < math.pi


@given(arrays(np.float64, st.integers(1, 200), elements=finite))
def test_mae_at_most_rmse_at_most_max(e):
    assert mae(e) <= rmse(e) * (1 + 1e-12) + 1e-300
    assert rmse(e) <= np.max(np.abs(e)) * (1 + 1e-12) + 1e-300


@given(arrays(np.float64, st.integers(1, 50), elements=finite), st.floats(0.01, 100.0))
def test_metrics_scale_with_the_error(e, k):
    assert math.isclose(mae(k * e), k * mae(e), rel_tol=1e-9, abs_tol=1e-300)
    assert math.isclose(rmse(k * e), k * rmse(e), rel_tol=1e-9, abs_tol=1e-300)


@given(small, angle, st.sampled_from([FRAME_STANDARD, FRAME_PAPER_EQ8]))
def test_frames_are_orthonormal_rotations(theta_f, psi_f, frame):
    R = rotation_matrix(frame, theta_f, psi_f)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    assert math.isclose(np.linalg.det(R), 1.0, rel_tol=1e-12)


@given(small, angle, finite, finite, finite)
def test_position_error_preserves_distance(theta_f, psi_f, dx, dy, dz):
    trig = (math.cos(theta_f), math.sin(theta_f), math.cos(psi_f), math.sin(psi_f))
    e = position_error(FRAME_STANDARD, *trig, dx, dy, dz)
    assert math.isclose(math.hypot(*e), math.hypot(dx, dy, dz), rel_tol=1e-12, abs_tol=1e-9)


@settings(max_examples=50)
@given(st.floats(-500.0, 500.0))
def test_standard_frame_first_row_is_the_s_curve_tangent(s):
    from auvbench.model.paths import frame_angles

    pt = path_point(S_CURVE, pack_params((50.0, 50.0, 0.1)), s)
    tangent = np.array(pt[3:6]) / np.linalg.norm(pt[3:6])
    theta_f, psi_f = frame_angles(*pt[3:6])
    np.testing.assert_allclose(rotation_matrix(FRAME_STANDARD, theta_f, psi_f)[0], tangent, atol=1e-12)


@given(st.floats(0.1, 10.0), st.floats(0.0, 10.0), finite, st.floats(0.0, 10.0))
def test_lookahead_within_its_bounds(l, k, c, c_max):
    d = lookahead_distance(l, k, c, c_max)
    assert 1.5 * l * (1 - 1e-12) <= d <= 2.5 * l * (1 + 1e-12)
