"""Sampled control: the one discretisation every first-order law of the controller uses under
``control: {rate_hz}``.

A first-order law x' = a (c - x) run at period T on a held input c has the exact zero-order-hold recursion
x_{k+1} = e^(-aT) x_k + (1 - e^(-aT)) c_k. Written as x_{k+1} = x_k + T g (c_k - x_k), its mean slope over the
period is g (c_k - x_k) with g = (1 - e^(-aT))/T: the law itself with its gain a replaced by g. So the sampled
controller runs the continuous formulas with that gain and advances every state by forward Euler,
x += T x', and what a law reports as its derivative (a command filter's xi', eq. docs/model.md §4) is then exactly the
slope of its own update. For the NDO of eqs (22)/(27)/(32), replacing h by g everywhere makes
tau_hat_{k+1} = e^(-hT) tau_hat_k + (1 - e^(-hT)) ((x_{k+1} - x_k)/T - (f_k + tau_k)/m): the exact
zero-order hold of tau_hat' = h (d - tau_hat) for the mean disturbance of the period, unbiased while the vehicle
accelerates (with h itself the estimate is off by (hT/(1 - e^(-hT)) - 1) x', 0.27 x' at h = 5 and 10 Hz).
"""

from __future__ import annotations

import math

from auvbench.core.jit import kernel


@kernel
def zoh_gain(a: float, T: float) -> float:
    """g = (1 - e^(-aT))/T: the gain of a first-order law of gain a sampled at period T (module docstring); a
    itself for continuous control (T = 0), and its limit as T -> 0."""
    if T == 0.0:
        return a
    return -math.expm1(-a * T) / T
