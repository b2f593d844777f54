"""Ideal actuators: the commanded forces and moments, with symmetric saturation (docs/model.md §5) and rate limits
(a first-order actuator with bounded slew) when a method declares them."""

from __future__ import annotations

import math
from typing import NamedTuple

from auvbench.core.jit import kernel


class ActuatorParams(NamedTuple):
    """Saturation and rate limits of the applied X, M, N (inf = none)."""

    X_max: float  # N, N m: symmetric thrust limits
    M_max: float
    N_max: float
    rate_limited: bool  # whether thrust_rates are set (then the actuator states carry the applied inputs)
    X_rate: float  # N/s, N m/s
    M_rate: float
    N_rate: float
    act_T: float  # s, time constant of a rate-limited actuator


def actuator_params(limits: dict, rates: dict, time_constant: float) -> ActuatorParams:
    """The engine record of a method's thrust_limits, thrust_rates and actuator_time_constant (None = none)."""

    def value(v) -> float:
        return math.inf if v is None else float(v)

    return ActuatorParams(
        X_max=value(limits["X"]),
        M_max=value(limits["M"]),
        N_max=value(limits["N"]),
        rate_limited=any(v is not None for v in rates.values()),
        X_rate=value(rates["X"]),
        M_rate=value(rates["M"]),
        N_rate=value(rates["N"]),
        act_T=float(time_constant),
    )


@kernel
def saturate(value: float, limit: float) -> float:
    """Clip to [-limit, limit] (limit = inf: no saturation)."""
    return min(limit, max(-limit, value))


@kernel
def rate_limited_rate(command: float, applied: float, T: float, rate: float) -> float:
    """Rate of an applied input that follows its command with time constant T and slews at most `rate` per s:
    clip((command - applied) / T, -rate, rate)."""
    return saturate((command - applied) / T, rate)
