"""MSS's fin autopilots of REMUS 100: integral sliding-mode heading (GNC/integralSMCheading.m) and PID pitch."""

import math

import pytest

from auvbench.model.control.autopilot import boundary_sat, ismc_heading, pid_pitch
from auvbench.model.registry import Autopilot

K, T, LAM, PHI_B = 0.25, 1.0, 1.0, 0.1


def test_boundary_sat():
    assert boundary_sat(0.3) == 0.3 and boundary_sat(-1.0) == -1.0
    assert boundary_sat(2.5) == 1.0 and boundary_sat(-7.0) == -1.0


def test_ismc_heading_by_hand_inside_and_outside_the_boundary_layer():
    psi, r, psi_d, r_d, a_d, psi_int = 0.30, 0.02, 0.25, 0.01, 0.0, 0.1
    e = 0.05
    r_r_dot = a_d - 2 * LAM * (r - r_d) - LAM**2 * e  # -0.07
    r_r = r_d - 2 * LAM * e - LAM**2 * psi_int  # -0.19
    sigma = r - r_r  # 0.21 > phi_b: outside, sign
    delta, rate = ismc_heading(psi, r, psi_d, r_d, a_d, psi_int, 0.0, 0.05, LAM, PHI_B, K, T)
    assert delta == pytest.approx((T * r_r_dot + r_r - 0.05 * 1.0) / K) and rate == pytest.approx(e)
    psi_int = -0.16  # now sigma = 0.02 - (0.01 - 0.1 + 0.16) = -0.05: inside, sigma / phi_b
    r_r = r_d - 2 * LAM * e - LAM**2 * psi_int
    sigma = r - r_r
    assert abs(sigma) < PHI_B
    delta, _ = ismc_heading(psi, r, psi_d, r_d, a_d, psi_int, 0.5, 0.05, LAM, PHI_B, K, T)
    assert delta == pytest.approx((T * r_r_dot + r_r - 0.5 * sigma - 0.05 * sigma / PHI_B) / K)


def test_the_heading_error_is_wrapped():
    delta_a, e_a = ismc_heading(3.1, 0.0, -3.1, 0.0, 0.0, 0.0, 0.0, 0.05, LAM, PHI_B, K, T)
    assert e_a == pytest.approx(3.1 - (-3.1) - 2 * math.pi)  # -0.083: the short way round
    assert delta_a > 0.0  # psi is 0.083 rad short of psi_d: turn to starboard (r > 0 for delta_r > 0)


def test_ismc_on_nomotos_model_slides_to_the_heading():
    # T r' + r = K delta with the law itself (no rudder limit): psi -> psi_d, sigma -> 0 (a property of the design)
    psi, r, psi_int, h = 0.4, 0.0, 0.0, 0.001
    for _ in range(30000):
        delta, e = ismc_heading(psi, r, 0.0, 0.0, 0.0, psi_int, 0.0, 0.05, LAM, PHI_B, K, T)
        psi, r, psi_int = psi + h * r, r + h * (K * delta - r) / T, psi_int + h * e
    assert abs(psi) < 1e-4 and abs(r) < 1e-4


def test_pid_pitch_by_hand_with_mss_sign():
    # MSS computes -Kp e - Kd q - Ki int and sends its negative to the stern planes (ui(2) = -delta_s)
    kp, kd, ki = 4.7785, 9.557, 0.3823
    delta, e = pid_pitch(0.10, 0.02, 0.15, 0.3, kp, kd, ki)
    assert e == pytest.approx(-0.05)
    assert delta == pytest.approx(-(-kp * -0.05 - kd * 0.02 - ki * 0.3))
    assert pid_pitch(0.0, 0.0, 0.1, 0.0, kp, kd, ki)[0] < 0.0  # nose up wanted: a negative stern-plane angle


def test_the_default_gains_are_mss_formulas_for_remus():
    ap = Autopilot(type="autopilot")
    m55, w = 7.4664, 0.8  # I_y + A_5 of the REMUS 100 vehicle file
    assert ap.kp_theta == pytest.approx(m55 * w**2, abs=1e-4)
    assert ap.kd_theta == pytest.approx(m55 * 2 * 0.8 * w, abs=1e-4)
    assert ap.ki_theta == pytest.approx(m55 * w**2 * w / 10, abs=1e-4)
    assert (ap.nomoto_K, ap.nomoto_T, ap.lambda_psi, ap.K_d, ap.K_sigma, ap.phi_b) == (0.25, 1.0, 1.0, 0.0, 0.05, 0.1)
