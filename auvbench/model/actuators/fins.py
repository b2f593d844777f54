"""A propeller, stern planes and a rudder: the maps from rpm and deflections to forces, their inverses (the
allocation), and the servo and rpm dynamics.

Propeller (Fossen 2021, §9.1, as in the Python Vehicle Simulator's remus100): with n in rev/s, D the diameter
and the advance speed V_a = (1 - w) u (wake fraction w), for n > 0 the thrust is
T = rho D^4 (K_T0 |n| n + (K_Tmax - K_T0)/J_max (V_a/D) |n|) — the open-water K_T(J) taken linear in the
advance number J = V_a/(n D) — and in reverse T = rho D^4 K_T0 |n| n; the hull receives (1 - t) T (thrust
deduction t). Its torque has the same form with K_Q.

Fins (Fossen 2021, §8.4.2): a fin pair of area A and lift slope C_Ldelta at x_f (< 0: the tail) in a flow U
gives the lift L = 1/2 rho A C_Ldelta U^2 delta and the induced drag 1/2 rho A C_Ldelta U^2 delta^2. The rudder
sees the horizontal relative speed U_h^2 = u^2 + v^2 and pushes sideways: Y = -L_r, N = x_r Y; the stern
planes see U_v^2 = u^2 + w^2: Z = -L_s, M = -x_s Z. Beyond a declared stall angle the lift stops growing.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from auvbench.core.jit import kernel
from auvbench.model.actuators.forces import saturate

RPM = 60.0  # rpm per rev/s


class FinsModel(NamedTuple):
    """A vehicle's propeller and fins (SI units, angles in rad, rpm for the propeller)."""

    rho: float  # kg/m^3
    diameter: float  # m, propeller
    kt_0: float  # thrust coefficient at J = 0
    kt_max: float  # thrust coefficient at J = j_max
    kq_0: float  # torque coefficients, likewise
    kq_max: float
    j_max: float
    wake: float  # wake fraction w: V_a = (1 - w) u
    thrust_deduction: float  # t: the hull gets (1 - t) T
    max_rpm: float
    t_prop: float  # s, rpm time constant
    area_s: float  # m^2, the stern-plane pair (times the authority scale)
    lift_s: float  # 1/rad
    x_s: float  # m
    max_s: float  # rad
    rate_s: float  # rad/s
    t_s: float  # s, servo time constant
    stall_s: float  # rad (inf: no stall)
    area_r: float  # the rudder pair, likewise
    lift_r: float
    x_r: float
    max_r: float
    rate_r: float
    t_r: float
    stall_r: float
    u_min: float  # m/s: the allocation inverts the fin maps at no less than this speed
    side: float = 1.0  # 1: the fins' side forces (Y, Z) act on the plant; 0: their moments only (`factors`)


@kernel
def _open_water(a: FinsModel, c_0: float, c_max: float, n_rpm: float, u: float) -> float:
    """K(J) n|n| with K linear in the advance ratio J = V_a / (n D) for n > 0 (K(0) = c_0 astern)."""
    n = n_rpm / RPM
    if n > 0.0:
        va = (1.0 - a.wake) * u
        return c_0 * abs(n) * n + (c_max - c_0) / a.j_max * (va / a.diameter) * abs(n)
    return c_0 * abs(n) * n


@kernel
def propeller_thrust(a: FinsModel, n_rpm: float, u: float) -> float:
    """The thrust the hull receives, (1 - t) T = (1 - t) rho D^4 K_T n|n|, from n [rpm] at surge speed u [m/s]."""
    return (1.0 - a.thrust_deduction) * a.rho * a.diameter**4 * _open_water(a, a.kt_0, a.kt_max, n_rpm, u)


@kernel
def propeller_torque(a: FinsModel, n_rpm: float, u: float) -> float:
    """The propeller's torque Q = rho D^5 K_Q n|n| [N m] from n [rpm] at surge speed u."""
    return a.rho * a.diameter**5 * _open_water(a, a.kq_0, a.kq_max, n_rpm, u)


@kernel
def propeller_rpm_for(a: FinsModel, thrust: float, u: float) -> float:
    """The rpm whose thrust (after deduction) is ``thrust`` at surge speed u: the inverse of propeller_thrust.

    Forward, K_T0 n^2 + c n = T' with c = (K_Tmax - K_T0)/J_max V_a/D, T' = T/(rho D^4 (1 - t)): the positive
    root; a negative thrust asks for reverse, n = -sqrt(-T'/K_T0).
    """
    tp = thrust / ((1.0 - a.thrust_deduction) * a.rho * a.diameter**4)
    if tp >= 0.0:
        c = (a.kt_max - a.kt_0) / a.j_max * ((1.0 - a.wake) * u / a.diameter)
        n = (-c + math.sqrt(c * c + 4.0 * a.kt_0 * tp)) / (2.0 * a.kt_0)
    else:
        n = -math.sqrt(-tp / a.kt_0)
    return n * RPM


@kernel
def stalled(delta: float, stall: float) -> float:
    """The deflection that makes lift: delta, held at +-stall beyond it (stall = inf: no stall)."""
    return saturate(delta, stall)


@kernel
def fin_forces(a: FinsModel, delta_s: float, delta_r: float, u: float, v: float, w: float):
    """(X, Y, Z, M, N) of the stern planes and the rudder at deflections delta_s, delta_r [rad] in the flow
    (u, v, w) relative to the water: lift sideways and its moment about the origin, induced drag in surge."""
    k_s = 0.5 * a.rho * a.area_s * a.lift_s * (u * u + w * w)
    k_r = 0.5 * a.rho * a.area_r * a.lift_r * (u * u + v * v)
    ds, dr = stalled(delta_s, a.stall_s), stalled(delta_r, a.stall_r)
    lift_s, lift_r = k_s * ds, k_r * dr
    X = -k_s * ds * ds - k_r * dr * dr
    Y, Z = -lift_r, -lift_s
    return X, a.side * Y, a.side * Z, -a.x_s * Z, a.x_r * Y


@kernel
def allocate(a: FinsModel, X: float, M: float, N: float, u: float, v: float, w: float):
    """Actuator commands for the force commands (X, M, N), inverting the maps at the relative velocity
    (u, v, w): the deflections first (at no less than u_min, within +-max and the stall angle), then the rpm
    that also makes up their induced drag, within +-max_rpm.

    Returns (n_cmd [rpm], delta_s_cmd, delta_r_cmd [rad], and 1.0 or 0.0 for each that hit its limit).
    """
    k_s = 0.5 * a.rho * a.area_s * a.lift_s * max(u * u + w * w, a.u_min * a.u_min)
    k_r = 0.5 * a.rho * a.area_r * a.lift_r * max(u * u + v * v, a.u_min * a.u_min)
    ds_raw = M / (a.x_s * k_s)  # M = -x_s Z = x_s k_s delta_s
    dr_raw = N / (-a.x_r * k_r)  # N = x_r Y = -x_r k_r delta_r
    lim_s, lim_r = min(a.max_s, a.stall_s), min(a.max_r, a.stall_r)
    ds, dr = saturate(ds_raw, lim_s), saturate(dr_raw, lim_r)
    drag, _, _, _, _ = fin_forces(a, ds, dr, u, v, w)
    n_raw = propeller_rpm_for(a, X - drag, u)
    n = saturate(n_raw, a.max_rpm)
    sat_n = 1.0 if abs(n_raw) > a.max_rpm else 0.0
    sat_s = 1.0 if abs(ds_raw) > lim_s else 0.0
    sat_r = 1.0 if abs(dr_raw) > lim_r else 0.0
    return n, ds, dr, sat_n, sat_s, sat_r


@kernel
def servo_rate(command: float, applied: float, T: float, rate: float) -> float:
    """A fin's deflection rate: first-order with time constant T towards its command, at most `rate` rad/s."""
    return saturate((command - applied) / T, rate)


@kernel
def rpm_rate(command: float, applied: float, T: float) -> float:
    """The propeller's rpm rate: first order with time constant T towards its command."""
    return (command - applied) / T


@kernel
def achieved_forces(a: FinsModel, n_rpm: float, delta_s: float, delta_r: float, u: float, v: float, w: float):
    """(X, Y, Z, M, N) the propeller and fins produce at their present states in the flow (u, v, w)."""
    X, Y, Z, M, N = fin_forces(a, delta_s, delta_r, u, v, w)
    return X + propeller_thrust(a, n_rpm, u), Y, Z, M, N
