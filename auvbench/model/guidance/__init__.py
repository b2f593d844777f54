"""Guidance laws: desired pitch and yaw from the path errors (eqs 11, 12, 16; LOS and ILOS of docs/model.md §3).

The laws are declared in :mod:`auvbench.model.registry` (:data:`GUIDANCE`: each one's engine code and its
parameters, a pydantic model with docs/model.md §6's defaults, from which the engine record :data:`GuidanceParams` is
generated); :func:`guide` evaluates the law a record names. A new law is one file with its equations, its
class and entry in the registry, and its branch in :func:`guide`.
"""

from __future__ import annotations

from auvbench.core.jit import kernel
from auvbench.model.guidance.alos import (
    alos_adaptation,
    alos_desired_angles,
    alos_error_angles,
    leakage,
    lookahead_distance,
    projection,
)
from auvbench.model.guidance.alos3d import alos3d_rate
from auvbench.model.guidance.ilos import ilos_desired_angles, ilos_integral_rates
from auvbench.model.guidance.los import los_desired_angles, plain_error_angles
from auvbench.model.registry import (
    ALOS,
    ALOS3D,
    GUIDANCE,
    ILOS,
    LOS,
    NONE,
    GuidanceLaw,
    GuidanceParams,
    guidance_record,
)

__all__ = ["ALOS", "ALOS3D", "GUIDANCE", "ILOS", "LOS", "NONE", "GuidanceLaw", "GuidanceParams", "guidance_record"]


@kernel
def guide(gp: GuidanceParams, theta, psi, theta_f, psi_f, c_f, c_u, cf_max, cu_max, ye, ze, a_hat, b_hat, yi, zi):
    """The law ``gp.code`` at one instant: desired and error angles, look-aheads and its states' rates.

    Returns (theta_d, psi_d, theta_e, psi_e, delta_theta, delta_psi, alpha_hat', beta_hat', y_i', z_i').
    """
    d_theta = d_psi = gp.delta
    a_dot = b_dot = yi_dot = zi_dot = 0.0
    if gp.code == ALOS:
        d_theta = lookahead_distance(gp.l, gp.k_ct, c_f, cf_max)
        d_psi = lookahead_distance(gp.l, gp.k_cu, c_u, cu_max)
        theta_d, psi_d = alos_desired_angles(theta_f, psi_f, ye, ze, d_theta, d_psi, a_hat, b_hat)
        theta_e, psi_e = alos_error_angles(theta, psi, theta_f, psi_f, a_hat, b_hat)
        a_dot, b_dot = alos_adaptation(ye, ze, d_theta, d_psi, theta_e, gp.k_alpha, gp.k_beta)
        a_dot = projection(a_hat, leakage(a_hat, a_dot, gp.leakage), gp.alos_bound)
        b_dot = projection(b_hat, leakage(b_hat, b_dot, gp.leakage), gp.alos_bound)
    elif gp.code == ALOS3D:  # Fossen & Aguiar (2024): constant look-aheads, projected adaptation
        d_theta, d_psi = gp.a3_delta_v, gp.a3_delta_h
        theta_d, psi_d = alos_desired_angles(theta_f, psi_f, ye, ze, d_theta, d_psi, a_hat, b_hat)
        theta_e, psi_e = alos_error_angles(theta, psi, theta_f, psi_f, a_hat, b_hat)
        a_dot = alos3d_rate(gp.a3_gamma_v, d_theta, ze, a_hat, gp.a3_bound, gp.a3_width, gp.a3_freeze)
        b_dot = alos3d_rate(gp.a3_gamma_h, d_psi, ye, b_hat, gp.a3_bound, gp.a3_width, gp.a3_freeze)
    elif gp.code == ILOS:
        theta_d, psi_d = ilos_desired_angles(theta_f, psi_f, ye, ze, yi, zi, gp.delta, gp.sigma_y, gp.sigma_z)
        theta_e, psi_e = plain_error_angles(theta, psi, theta_f, psi_f)
        yi_dot, zi_dot = ilos_integral_rates(ye, ze, yi, zi, gp.delta, gp.sigma_y, gp.sigma_z)
    elif gp.code == LOS:
        theta_d, psi_d = los_desired_angles(theta_f, psi_f, ye, ze, gp.delta)
        theta_e, psi_e = plain_error_angles(theta, psi, theta_f, psi_f)
    else:
        theta_d, psi_d = theta_f, psi_f
        theta_e, psi_e = plain_error_angles(theta, psi, theta_f, psi_f)
    return theta_d, psi_d, theta_e, psi_e, d_theta, d_psi, a_dot, b_dot, yi_dot, zi_dot
