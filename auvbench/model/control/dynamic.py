"""Dynamic backstepping sliding-mode control, the nonlinear disturbance observer, eqs (20)-(35)."""

from __future__ import annotations

import math

from auvbench.core.jit import kernel
from auvbench.model.registry import SGN_SIGN, SGN_TANH, SGN_VARIANTS  # variant `sgn` of docs/model.md §5

__all__ = ["SGN_SIGN", "SGN_TANH", "SGN_VARIANTS"]


@kernel
def smooth_sign(x: float, variant: int, eps: float) -> float:
    """sgn of eqs (24), (29), (34): tanh(x/eps) (variant 'tanh', docs/model.md §5) or the pure sign ('sign')."""
    if variant == SGN_TANH:
        return math.tanh(x / eps)
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


@kernel
def ndo_estimate(z: float, h: float, x: float) -> float:
    """Disturbance estimate of the NDO, eqs (22)/(27)/(32): tau_hat = z + p, with p = h x."""
    return z + h * x


@kernel
def ndo_rate(z: float, h: float, x: float, f: float, tau: float, m: float) -> float:
    """Internal-state rate of the NDO, eqs (22)/(27)/(32): z' = -h z - h (h x + (f + tau)/m).

    With x' = (f + tau)/m + d this gives tau_hat' = h (d - tau_hat): the estimation error decays as e^(-h t)
    for a constant d (eq. 19).
    """
    return -h * z - h * (h * x + (f + tau) / m)


@kernel
def backstepping_input(
    m: float, f: float, delta_hat: float, sgn_e: float, tau_hat: float, ref_dot: float, k: float, e: float
) -> float:
    """Control law of eqs (24), (29), (34): -m (delta_hat sgn(e) + tau_hat - ref' + k e) - f.

    For surge (eq. 24) ref' = 0 since u_d is constant; for pitch and yaw ref' is q_d' or r_d'.
    """
    return -m * (delta_hat * sgn_e + tau_hat - ref_dot + k * e) - f


@kernel
def adaptive_bound_rate(k_delta: float, e: float) -> float:
    """Rate of the observation-error bound estimate, eqs (24), (29), (34): delta_hat' = k_delta |e|.

    Eq. (35)'s |q_e| in the yaw channel means |r_e| (docs/model.md §5).
    """
    return k_delta * abs(e)
