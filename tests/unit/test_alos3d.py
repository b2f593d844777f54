"""The ALOS of Fossen & Aguiar (2024) (MSS ALOS3D.m): its adaptation and projection, by hand."""

import math
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from auvbench.config import load_method
from auvbench.model.guidance import ALOS3D, guide
from auvbench.model.guidance.alos3d import alos3d_rate, projection_2024
from auvbench.model.registry import guidance_record

ROOT = Path(__file__).resolve().parents[2]
M = math.radians(20.0)
W = 0.001  # MSS's eps: M_hat = M + 0.001


def test_projection_inside_the_bound_or_pointing_inwards_is_the_error_itself():
    assert projection_2024(0.1, 2.5, M, W, False) == 2.5
    assert projection_2024(M, 2.5, M, W, False) == 2.5  # at the bound exactly: not beyond it
    assert projection_2024(M + 0.5 * W, -2.5, M, W, False) == -2.5  # beyond it, pointing back in
    assert projection_2024(-(M + 0.5 * W), 2.5, M, W, True) == 2.5


def test_the_smooth_projection_fades_the_rate_across_its_band():
    top = M + W
    mid = M + 0.5 * W
    c = (mid * mid - M * M) / (top * top - M * M)  # by hand: c = (theta^2 - M^2)/(M_hat^2 - M^2)
    assert 0.49 < c < 0.51
    assert projection_2024(mid, 2.0, M, W, False) == pytest.approx((1.0 - c) * 2.0, rel=1e-12)
    assert projection_2024(-mid, -2.0, M, W, False) == pytest.approx(-(1.0 - c) * 2.0, rel=1e-12)
    assert projection_2024(top, 2.0, M, W, False) == 0.0  # c = 1 at M_hat
    assert projection_2024(top + 0.1, 2.0, M, W, False) == 0.0  # and beyond (c is capped at 1)


def test_mss_freeze_stops_the_rate_as_soon_as_the_estimate_passes_the_bound():
    assert projection_2024(M + 1e-9, 2.0, M, W, True) == 0.0
    assert projection_2024(-(M + 1e-9), -2.0, M, W, True) == 0.0
    assert projection_2024(M + 1e-9, -2.0, M, W, True) == -2.0


@given(
    st.floats(-1.0, 1.0),
    st.floats(-10.0, 10.0),
    st.floats(0.01, 1.0),
    st.floats(1e-4, 0.1),
)
def test_the_projection_never_pushes_an_estimate_beyond_its_band(estimate, tau, bound, width):
    for freeze in (False, True):
        out = projection_2024(estimate, tau, bound, width, freeze)
        assert abs(out) <= abs(tau) and out * tau >= 0.0  # it only scales the rate down
        if abs(estimate) >= bound + width and estimate * tau > 0.0:
            assert out == 0.0


def test_alos3d_rate_by_hand():
    # gamma Delta / sqrt(Delta^2 + e^2) e, inside the bound: 0.001 * 20 / sqrt(400 + 9) * 3
    assert alos3d_rate(0.001, 20.0, 3.0, 0.0, M, W, False) == pytest.approx(0.001 * 20.0 / math.sqrt(409.0) * 3.0)
    assert alos3d_rate(0.001, 20.0, 3.0, M + W, M, W, False) == 0.0


def test_guide_evaluates_the_2024_law_with_its_constant_lookaheads():
    m = load_method("alos3d-bs")
    gp = guidance_record(m.guidance, m.guidance_spec, 1.71)
    assert gp.code == ALOS3D and gp.a3_bound == pytest.approx(M) and gp.a3_freeze == 0
    theta, psi, theta_f, psi_f, ye, ze, a_hat, b_hat = 0.05, 0.4, 0.1, 0.5, 2.0, -1.0, 0.02, -0.03
    out = guide(gp, theta, psi, theta_f, psi_f, 0.3, 0.2, 0.4, 0.4, ye, ze, a_hat, b_hat, 0.0, 0.0)
    theta_d, psi_d, theta_e, psi_e, d_theta, d_psi, a_dot, b_dot, yi_dot, zi_dot = out
    D = 4.275
    assert (d_theta, d_psi) == (D, D)  # curvature (0.3, 0.2) does not shorten them, unlike eq. (12)
    assert psi_d == pytest.approx(psi_f - b_hat - math.atan(ye / D))
    assert theta_d == pytest.approx(theta_f + a_hat + math.atan(ze / D))
    assert theta_e == pytest.approx(theta - a_hat - theta_f) and psi_e == pytest.approx(psi + b_hat - psi_f)
    assert a_dot == pytest.approx(0.5 * D / math.sqrt(D * D + ze * ze) * ze)
    assert b_dot == pytest.approx(0.5 * D / math.sqrt(D * D + ye * ye) * ye)  # no cos(theta_e), unlike eq. (16)
    assert yi_dot == zi_dot == 0.0


def test_the_freeze_variant_reaches_the_engine_record(tmp_path):
    text = (
        (ROOT / "scenarios" / "methods" / "alos3d-bs.yaml")
        .read_text()
        .replace("projection: smooth", "projection: freeze")
    )
    (tmp_path / "frozen.yaml").write_text(text)
    m = load_method(str(tmp_path / "frozen.yaml"))
    assert guidance_record(m.guidance, m.guidance_spec, 1.71).a3_freeze == 1
