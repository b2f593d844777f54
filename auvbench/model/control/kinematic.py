"""Kinematic backstepping control, eq. (15), and the first-order command filters of docs/model.md §4."""

from __future__ import annotations

import math

from auvbench.core.jit import kernel
from auvbench.model.control.discrete import zoh_gain


@kernel
def relative_speed(u_r: float, v_r: float, w_r: float) -> float:
    """U_r = |(u_r, v_r, w_r)|, the speed through the water (before eq. 14)."""
    return math.sqrt(u_r * u_r + v_r * v_r + w_r * w_r)


@kernel
def virtual_target_speed(k_b: float, k_1: float, U_r: float, psi_e: float, theta_e: float, xe: float) -> float:
    """Speed of the virtual target along the path, eq. (15): u_F = k_b U_r cos(psi_e) cos(theta_e) + k_1 x_e."""
    return k_b * U_r * math.cos(psi_e) * math.cos(theta_e) + k_1 * xe


@kernel
def virtual_rates(
    k_theta: float,
    k_psi: float,
    theta: float,
    theta_tilde: float,
    psi_tilde: float,
    theta_d_dot: float,
    psi_d_dot: float,
):
    """Desired pitch and yaw rates, eq. (15): q_d = -k_theta th~ + th_d', r_d = cos(th) (-k_psi psi~ + psi_d')."""
    q_d = -k_theta * theta_tilde + theta_d_dot
    r_d = math.cos(theta) * (-k_psi * psi_tilde + psi_d_dot)
    return q_d, r_d


@kernel
def filter_rate(difference: float, T_f: float, T: float) -> float:
    """First-order command filter, docs/model.md §4: xi' = (c - xi)/T_f, which is also the estimate of c'.

    ``difference`` is c - xi (wrapped for yaw by the caller). Under sampled control of period T > 0 the gain
    1/T_f becomes :func:`~auvbench.model.control.discrete.zoh_gain`: xi' is then the mean slope of the exact
    zero-order-hold recursion xi_{k+1} = xi_k + T xi', both the filter's update and the derivative it reports.
    """
    if T == 0.0:
        return difference / T_f  # the continuous formula as it was, bit for bit (not difference * (1/T_f))
    return difference * zoh_gain(1.0 / T_f, T)
