"""Integral line-of-sight guidance in the Borhaug-Caharija form (method III, docs/model.md §3)."""

from __future__ import annotations

import math

from auvbench.core.jit import kernel


@kernel
def ilos_desired_angles(
    theta_f: float,
    psi_f: float,
    ye: float,
    ze: float,
    yi: float,
    zi: float,
    delta: float,
    sigma_y: float,
    sigma_z: float,
):
    """Desired pitch and yaw of ILOS: theta_f + atan((z_e + s_z z_i)/D), psi_f - atan((y_e + s_y y_i)/D)."""
    theta_d = theta_f + math.atan((ze + sigma_z * zi) / delta)
    psi_d = psi_f - math.atan((ye + sigma_y * yi) / delta)
    return theta_d, psi_d


@kernel
def ilos_integral_rates(ye: float, ze: float, yi: float, zi: float, delta: float, sigma_y: float, sigma_z: float):
    """Rates of the ILOS integral states: D e / ((e + sigma e_i)^2 + D^2) for e = y_e, z_e (docs/model.md §3)."""
    ey = ye + sigma_y * yi
    ez = ze + sigma_z * zi
    return delta * ye / (ey * ey + delta * delta), delta * ze / (ez * ez + delta * delta)


@kernel
def ilos_equivalent_angle(integral: float, sigma: float, delta: float) -> float:
    """The ILOS integral term as an angle, atan(sigma e_i / Delta), to set beside ALOS's estimates."""
    return math.atan(sigma * integral / delta)
