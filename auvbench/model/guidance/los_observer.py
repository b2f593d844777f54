"""The LOS observer of Fossen's MSS toolbox (GNC/LOSobserver.m): a stage between guidance and control that
turns a guidance law's angle command into a smooth reference and its rate.

Per angle chi (theta, psi), MSS's recursion at sample time h, with T_f = 1/(K_f + 2 sqrt(K_f) + 1):

    chi_hat_{k+1}   = chi_hat_k + h (omega_hat_k + K_f ssa(chi_cmd - chi_hat_k))
    xi_{k+1}        = e^(-h/T_f) xi_k + (1 - e^(-h/T_f)) chi_hat_k,   xi_k = chi_hat_k - omega_hat_k
    omega_hat_{k+1} = chi_hat_{k+1} - xi_{k+1}

In omega_hat alone: omega_hat_{k+1} = omega_hat_k + h ((1 - g) omega_hat_k + K_f e_k) with g = (1 - e^(-h/T_f))/h
(:func:`auvbench.model.control.discrete.zoh_gain` of 1/T_f), whose limit h -> 0 is the continuous observer
chi_hat' = omega_hat + K_f e, omega_hat' = (1 - 1/T_f) omega_hat + K_f e: a tracker of the command with the
characteristic polynomial s^2 + (K_f + 1/T_f - 1) s + K_f/T_f, critically damped for that T_f (which is why
it has that value). The sampled engine advances both states by forward Euler with g in place of 1/T_f, which
is MSS's recursion exactly.

What MSS calls the rate, omega_hat = chi_hat - xi, is a high-pass of the estimate, not its derivative: in a
turn at a constant rate it settles at T_f times the rate (0.34 x at MSS's K_f = 0.5). The derivative of the
estimate is chi_hat' = omega_hat + K_f e, the observer's own right-hand side. ``rate: derivative`` (default)
gives that to the autopilots as r_d (q_d); ``rate: mss`` gives omega_hat, as MSS does.
"""

from __future__ import annotations

import math

from auvbench.core.angles import wrap
from auvbench.core.jit import kernel
from auvbench.model.control.discrete import zoh_gain


@kernel
def los_observer_time_constant(K_f: float) -> float:
    """T_f = 1/(K_f + 2 sqrt(K_f) + 1) (MSS LOSobserver.m): the observer is then critically damped."""
    return 1.0 / (K_f + 2.0 * math.sqrt(K_f) + 1.0)


@kernel
def los_observer(chi_hat: float, omega_hat: float, chi_cmd: float, K_f: float, T: float, mss_rate: bool):
    """One angle's observer: (chi_hat', omega_hat', the rate reference) at its states, for the command
    chi_cmd; T is the control period (0: continuous). The rate reference is chi_hat' or, ``mss_rate``,
    omega_hat."""
    e = wrap(chi_cmd - chi_hat)
    chi_dot = omega_hat + K_f * e
    omega_dot = (1.0 - zoh_gain(1.0 / los_observer_time_constant(K_f), T)) * omega_hat + K_f * e
    return chi_dot, omega_dot, omega_hat if mss_rate else chi_dot
