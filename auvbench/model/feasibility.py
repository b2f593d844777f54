"""Can the vehicle follow the path at all? The steady turn a path's tightest bend asks for, beside what the
vehicle's fins can give.

A comparison in which every method fails for want of authority says nothing about the methods, so the
realism report states these numbers before it ranks anything:

- :func:`tightest_turn`: the largest horizontal curvature of a path, and the yaw rate it asks for at a
  speed (r = kappa U along the tightest bend);
- :func:`steady_turn`: the sway velocity and yaw moment that hold that yaw rate in steady state, from the
  vehicle's own equation (4) (v' = r' = 0 at the given surge speed, level flight);
- :func:`fin_authority`: the yaw and pitch moments the rudder and stern planes give at full deflection
  (Fossen 2021, eq. 8.4.2's lift at the fin position) at a relative speed.
"""

from __future__ import annotations

import numpy as np

from auvbench.model.actuators.fins import FinsModel, fin_forces
from auvbench.model.paths import PATH_TYPES, path_point, path_tuple
from auvbench.model.vehicle import Vehicle, kinetics


def tightest_turn(path_type: str, params: dict, s_range, speed: float, n: int = 20001) -> tuple[float, float]:
    """(kappa_max [1/m], r [rad/s]): the largest horizontal curvature of the path over s_range, sampled at n
    points, and the yaw rate kappa U it asks for at the speed U [m/s]."""
    ptype = PATH_TYPES[path_type]
    prm = path_tuple(path_type, params)
    kappa = 0.0
    for s in np.linspace(float(s_range[0]), float(s_range[1]), n):
        _, _, _, x1, y1, _, x2, y2, _ = path_point(ptype.code, prm, float(s))
        h2 = x1 * x1 + y1 * y1
        if h2 > 0.0:
            kappa = max(kappa, abs(x1 * y2 - y1 * x2) / h2**1.5)
    return kappa, kappa * speed


def steady_turn(veh: Vehicle, u: float, r: float, fins: FinsModel | None = None) -> tuple[float, float, float]:
    """(v [m/s], N [N m], delta_r [rad]) of a steady level turn at surge u and yaw rate r, solving v' = 0 and
    r' = 0 of eq. (4) with no disturbance. Without fins the yaw moment N is a pure moment (delta_r = nan);
    with them it is the rudder's, whose sway force acts too, and delta_r is the deflection it takes (beyond
    the fin's limit when the turn is out of reach)."""
    from scipy.optimize import fsolve

    def forces(x):
        if fins is None:
            return 0.0, x[1]
        _, y_force, _, _, n_moment = fin_forces(fins, 0.0, x[1], u, x[0], 0.0)
        return y_force, n_moment

    def residual(x):
        y_force, n_moment = forces(x)
        _, vdot, _, _, rdot = kinetics(veh, 0.0, u, x[0], 0.0, 0.0, r, 0.0, y_force, 0.0, 0.0, n_moment, 0, 0, 0, 0, 0)
        return [vdot, rdot]

    x = fsolve(residual, [0.0, 0.0], xtol=1e-12)
    _, n_moment = forces(x)
    return float(x[0]), float(n_moment), (float("nan") if fins is None else float(x[1]))


def fin_authority(fins: FinsModel, speed: float) -> tuple[float, float]:
    """(N_max, M_max) [N m]: the yaw moment of the rudder and the pitch moment of the stern planes at full
    deflection (or the stall angle, if smaller) in a straight flow at the speed [m/s]."""
    ds, dr = min(fins.max_s, fins.stall_s), min(fins.max_r, fins.stall_r)
    _, _, _, m_moment, n_moment = fin_forces(fins, ds, dr, speed, 0.0, 0.0)
    return abs(n_moment), abs(m_moment)
