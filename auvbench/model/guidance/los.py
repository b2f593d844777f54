"""Conventional line-of-sight guidance with a constant look-ahead distance (method II, docs/model.md §3)."""

from __future__ import annotations

import math

from auvbench.core.angles import wrap
from auvbench.core.jit import kernel


@kernel
def los_desired_angles(theta_f: float, psi_f: float, ye: float, ze: float, delta: float):
    """Desired pitch and yaw of LOS: theta_f + atan(z_e/Delta), psi_f - atan(y_e/Delta) (docs/model.md §3)."""
    return theta_f + math.atan(ze / delta), psi_f - math.atan(ye / delta)


@kernel
def plain_error_angles(theta: float, psi: float, theta_f: float, psi_f: float):
    """Error angles of LOS and ILOS, which do not estimate alpha, beta: theta - theta_f, wrap(psi - psi_f)."""
    return theta - theta_f, wrap(psi - psi_f)
