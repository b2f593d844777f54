"""Angle helpers shared by guidance and control."""

from __future__ import annotations

import math

from auvbench.core.jit import kernel

TWO_PI = 2.0 * math.pi


@kernel
def wrap(a: float) -> float:
    """Wrap an angle into [-pi, pi) (docs/model.md §3: every yaw difference is wrapped).

    An angle already in range is returned exactly; one a few turns out is moved by whole turns (cheaper than
    a floating modulo, and exact in the common case); far-out angles take the modulo.
    """
    if -math.pi <= a < math.pi:
        return a
    if abs(a) < 8.0 * TWO_PI:
        while a >= math.pi:
            a -= TWO_PI
        while a < -math.pi:
            a += TWO_PI
        return a
    r = (a + math.pi) % TWO_PI
    if r >= TWO_PI:  # a tiny negative a + pi rounds to exactly 2 pi
        r -= TWO_PI
    return r - math.pi


@kernel
def sat(x: float) -> float:
    """Saturation to [-1, 1], the sat(.) of eq. (12)."""
    return min(1.0, max(-1.0, x))
