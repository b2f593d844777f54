"""Actuator limits: symmetric saturation (SPEC §5) and rate limits (a first-order actuator with bounded slew)."""

from __future__ import annotations

from auvbench.jit import kernel


@kernel
def saturate(value: float, limit: float) -> float:
    """Clip to [-limit, limit] (limit = inf: no saturation)."""
    return min(limit, max(-limit, value))


@kernel
def rate_limited_rate(command: float, applied: float, T: float, rate: float) -> float:
    """Rate of an applied input that follows its command with time constant T and slews at most `rate` per s:
    clip((command - applied) / T, -rate, rate)."""
    return saturate((command - applied) / T, rate)
