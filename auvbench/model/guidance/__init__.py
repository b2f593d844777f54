"""Guidance laws: desired pitch and yaw from the path errors (eqs 11, 12, 16; LOS and ILOS of SPEC §3).

This module is the registry of the laws. :data:`GUIDANCE` names each one with its engine code, the
parameters a method file may give it (with SPEC §6's defaults) and a description; :func:`guidance_params`
turns a method's resolved parameters into the engine's record, and :func:`guide` evaluates the law a
record names. A new law is one file with its equations and one entry here: its spec, its gains in
:class:`GuidanceParams` and :func:`guidance_params`, and its branch in :func:`guide`.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from auvbench.core.jit import kernel
from auvbench.model.guidance.alos import (
    alos_adaptation,
    alos_desired_angles,
    alos_error_angles,
    leakage,
    lookahead_distance,
    projection,
)
from auvbench.model.guidance.ilos import ilos_desired_angles, ilos_integral_rates
from auvbench.model.guidance.los import los_desired_angles, plain_error_angles
from auvbench.model.registry import ALOS, GUIDANCE, ILOS, LOS, NONE, GuidanceLaw

__all__ = ["ALOS", "GUIDANCE", "ILOS", "LOS", "NONE", "GuidanceLaw"]


class GuidanceParams(NamedTuple):
    """What the engine needs of a guidance law, as a code and floats (m, rad)."""

    code: int
    l: float  # ALOS look-ahead unit of eq. (12): the vehicle length L
    k_alpha: float
    k_beta: float
    k_ct: float
    k_cu: float
    alos_bound: float  # projection bound of the ALOS estimates [rad]; inf = eq. (16) as printed
    leakage: float  # sigma-modification of the ALOS estimates [1/s]; 0 = eq. (16) as printed
    freeze: float  # 1.0: conditional integration of the ALOS estimates while their input saturates; 0.0: off
    delta: float  # LOS/ILOS constant look-ahead [m]
    sigma_y: float
    sigma_z: float


def guidance_params(name: str, params: dict, length: float) -> GuidanceParams:
    """The engine record of a law from its resolved method-file parameters; look-aheads scale by L."""
    g = {k: float(v) for k, v in params.items() if v is not None}
    return GuidanceParams(
        code=GUIDANCE[name].code,
        l=length,
        k_alpha=g.get("k_alpha", 0.0),
        k_beta=g.get("k_beta", 0.0),
        k_ct=g.get("k_ct", 0.0),
        k_cu=g.get("k_cu", 0.0),
        alos_bound=g.get("projection", math.inf),  # None (off) was dropped above
        leakage=g.get("leakage", 0.0),
        freeze=g.get("freeze_on_saturation", 0.0),
        delta=g.get("lookahead", 2.5) * length,
        sigma_y=g.get("sigma_y", 0.0),
        sigma_z=g.get("sigma_z", 0.0),
    )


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
