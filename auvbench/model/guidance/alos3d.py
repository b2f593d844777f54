"""Adaptive LOS for 3-D path following of Fossen & Aguiar (2024), the law Fossen's MSS toolbox ships as
``GNC/ALOS3D.m``.

T. I. Fossen and A. P. Aguiar, "A uniform semiglobal exponential stable adaptive line-of-sight (ALOS) guidance
law for 3-D path following", Automatica 163 (2024) 111556:

    psi_d   = pi_h - beta_hat  - atan(y_e / Delta_h)
    theta_d = pi_v + alpha_hat + atan(z_e / Delta_v)
    alpha_hat' = gamma_v Delta_v / sqrt(Delta_v^2 + z_e^2) Proj(alpha_hat, z_e)
    beta_hat'  = gamma_h Delta_h / sqrt(Delta_h^2 + y_e^2) Proj(beta_hat, y_e)

with constant look-ahead distances, the path angles pi_h, pi_v of the segment (here: of the path frame,
theta_f = pi_v and psi_f = pi_h, eq. 5) and the parameter projection onto |theta_hat| <= M_theta. The desired
angles have the form of the paper's eq. (11) (:func:`auvbench.model.guidance.alos.alos_desired_angles`, used
with the constant look-aheads); the adaptation differs from eq. (16) by its projection and by the cos(theta_e)
that eq. (16) puts in the yaw channel and the 2024 law does not.

The projection (:func:`projection_2024`) is the smooth one of the paper, Proj = (1 - c) tau when |theta_hat|
> M and theta_hat tau > 0, c = min(1, (theta_hat^2 - M^2) / (M_hat^2 - M^2)), M_hat = M + width: the rate
fades to zero across the band [M, M_hat] and the estimate stays within M_hat. MSS computes c as
(M_hat^2 - M^2)/(M_hat^2 - M^2), which is always 1: the rate stops as soon as the estimate passes M (variant
``projection: freeze``). Both are Lipschitz in tau; the smooth one is also continuous in theta_hat, which the
paper's proof of uniform semiglobal exponential stability uses. Default: the paper's.
"""

from __future__ import annotations

import math

from auvbench.core.jit import kernel


@kernel
def projection_2024(estimate: float, tau: float, bound: float, width: float, freeze: bool) -> float:
    """Proj(theta_hat, tau) of Fossen & Aguiar (2024): tau, but (1 - c) tau when |theta_hat| > bound and
    theta_hat tau > 0, with c = min(1, (theta_hat^2 - M^2)/((M + width)^2 - M^2)); ``freeze``: c = 1 (MSS)."""
    if abs(estimate) > bound and estimate * tau > 0.0:
        if freeze:
            return 0.0
        top = bound + width
        c = min(1.0, (estimate * estimate - bound * bound) / (top * top - bound * bound))
        return (1.0 - c) * tau
    return tau


@kernel
def alos3d_rate(gamma: float, delta: float, error: float, estimate: float, bound: float, width: float, freeze: bool):
    """One estimate's rate: gamma Delta / sqrt(Delta^2 + e^2) Proj(theta_hat, e) (e = z_e for alpha_hat with
    the vertical look-ahead, y_e for beta_hat with the horizontal one)."""
    return (
        gamma
        * delta
        / math.sqrt(delta * delta + error * error)
        * projection_2024(estimate, error, bound, width, freeze)
    )
