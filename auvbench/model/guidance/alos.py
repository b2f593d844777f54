"""Adaptive line-of-sight guidance, eqs (11), (12), (16), and its error angles (docs/model.md §3)."""

from __future__ import annotations

import math

from auvbench.core.angles import sat, wrap
from auvbench.core.jit import kernel


@kernel
def lookahead_distance(l: float, k_c: float, c: float, c_max: float) -> float:
    """Curvature-adaptive look-ahead distance, eq. (12): l (2.5 - sat(k_c |c| / c_max)).

    Lies in [1.5 l, 2.5 l]; where c_max is 0 (no curvature in this channel) the ratio is 0 and the result is
    2.5 l (docs/model.md §3).
    """
    ratio = 0.0 if c_max == 0.0 else k_c * abs(c) / c_max
    return l * (2.5 - sat(ratio))


@kernel
def alos_desired_angles(
    theta_f: float, psi_f: float, ye: float, ze: float, d_theta: float, d_psi: float, alpha_hat: float, beta_hat: float
):
    """Desired pitch and yaw of the ALOS law, eq. (11)."""
    theta_d = theta_f + math.atan(ze / d_theta) + alpha_hat
    psi_d = psi_f - math.atan(ye / d_psi) - beta_hat
    return theta_d, psi_d


@kernel
def alos_adaptation(ye: float, ze: float, d_theta: float, d_psi: float, theta_e: float, k_alpha: float, k_beta: float):
    """Rates of the angle-of-attack and crab-angle estimates, eq. (16), as printed.

    With eq. (11) this is a correctly signed integral action; alpha_hat then converges to -alpha of
    eq. (7) (the paper's sign slip, docs/model.md §3).
    """
    alpha_dot = k_alpha * ze * d_theta / math.sqrt(d_theta * d_theta + ze * ze)
    beta_dot = k_beta * ye * d_psi * math.cos(theta_e) / math.sqrt(d_psi * d_psi + ye * ye)
    return alpha_dot, beta_dot


@kernel
def alos_error_angles(theta: float, psi: float, theta_f: float, psi_f: float, alpha_hat: float, beta_hat: float):
    """Estimated error angles of ALOS: theta_e = theta - alpha_hat - theta_f, psi_e = wrap(psi + beta_hat - psi_f).

    docs/model.md §3: eq. (9)'s theta + alpha - theta_f with the unknown alpha replaced by its estimate -alpha_hat.
    """
    return theta - alpha_hat - theta_f, wrap(psi + beta_hat - psi_f)


@kernel
def leakage(estimate: float, rate: float, sigma: float) -> float:
    """sigma-modification of an adaptive law (Ioannou & Kokotovic 1983; Ioannou & Sun, Robust Adaptive
    Control, 1996, Sec. 8.4.1): rate - sigma x estimate, so that a persistent error can no longer integrate the
    estimate without bound (it settles where the two balance). sigma = 0 leaves eq. (16) as printed."""
    return rate - sigma * estimate


@kernel
def conditional_integration(rate: float, saturated: float, freeze: float) -> float:
    """Conditional integration, the classic anti-windup of an integrator (Astrom & Hagglund, Advanced PID
    Control, 2006, Sec. 3.5): the estimate is frozen (rate 0) while the actuator that acts on its error is at
    its limit, when ``freeze`` is on; ``saturated`` and ``freeze`` are 1.0 or 0.0."""
    if freeze != 0.0 and saturated != 0.0:
        return 0.0
    return rate


@kernel
def projection(estimate: float, rate: float, bound: float) -> float:
    """Projection of an adaptive law onto [-bound, bound] (Fossen's ALOS, MSS ALOS3D.m): the rate is cut to 0
    when the estimate is at the bound and the rate would take it further out. bound = inf leaves eq. (16) as
    printed (the default)."""
    if (estimate >= bound and rate > 0.0) or (estimate <= -bound and rate < 0.0):
        return 0.0
    return rate
