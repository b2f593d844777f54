"""Angle helpers shared by guidance and control."""

from __future__ import annotations

import math

TWO_PI = 2.0 * math.pi


def wrap(a: float) -> float:
    """Wrap an angle into [-pi, pi) (SPEC §3: every yaw difference is wrapped)."""
    r = (a + math.pi) % TWO_PI
    if r >= TWO_PI:  # a tiny negative a + pi rounds to exactly 2 pi
        r -= TWO_PI
    return r - math.pi


def sat(x: float) -> float:
    """Saturation to [-1, 1], the sat(.) of eq. (12)."""
    return min(1.0, max(-1.0, x))
