"""The 5-DOF AUV: Table 1 parameters, derived masses, damping, and eqs (3)-(4) with docs/model.md §1's typo fixes.

Every function here works on plain floats so that the same code can serve an interpreted and a compiled
engine. Angles are in radians, z points down, velocities are relative to the water.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from auvbench.core.jit import kernel

#: Names of the Table 1 entries, in the order of the paper's table (units in the comments of Vehicle).
TABLE1_FIELDS = tuple(
    "m L z_g G X_u Y_v Z_w M_q N_r X_udot Y_vdot Z_wdot M_qdot N_rdot X_uu Y_vv Z_ww M_qq N_rr I_yy I_zz".split()
)


class Vehicle(NamedTuple):
    """Table 1 parameters plus the derived masses m1..m5 of docs/model.md §1 (build it with :func:`make_vehicle`).

    A NamedTuple of floats: immutable, cheap to pass, and understood by numba.
    """

    m: float  # kg
    L: float  # m
    z_g: float  # m, centre of gravity below the centre of buoyancy
    G: float  # N, weight (balanced by buoyancy)
    X_u: float  # kg/s, linear damping
    Y_v: float
    Z_w: float
    M_q: float  # kg m^2/(rad s)
    N_r: float
    X_udot: float  # kg, added mass
    Y_vdot: float
    Z_wdot: float
    M_qdot: float  # kg m^2/rad
    N_rdot: float
    X_uu: float  # kg/m, quadratic damping
    Y_vv: float
    Z_ww: float
    M_qq: float  # kg m^2/rad^2
    N_rr: float
    I_yy: float  # kg m^2
    I_zz: float
    m1: float  # derived: m - X_udot
    m2: float  # m - Y_vdot
    m3: float  # m - Z_wdot
    m4: float  # I_yy - M_qdot
    m5: float  # I_zz - N_rdot


def make_vehicle(**table1: float) -> Vehicle:
    """Vehicle from the 21 Table 1 entries, with the derived masses of docs/model.md §1 (after eq. 4)."""
    missing = [k for k in TABLE1_FIELDS if k not in table1]
    extra = [k for k in table1 if k not in TABLE1_FIELDS]
    if missing or extra:
        raise ValueError(f"make_vehicle: missing {missing}, unexpected {extra}")
    p = {k: float(table1[k]) for k in TABLE1_FIELDS}
    return Vehicle(
        **p,
        m1=p["m"] - p["X_udot"],
        m2=p["m"] - p["Y_vdot"],
        m3=p["m"] - p["Z_wdot"],
        m4=p["I_yy"] - p["M_qdot"],
        m5=p["I_zz"] - p["N_rdot"],
    )


#: What makes a Table 1 vehicle physical (docs/model.md §1): positive mass, length, weight and inertias; positive
#: effective masses m1..m5 (label, entry, added-mass entry); and dissipative damping (<= 0, Fossen's sign).
POSITIVE = ("m", "L", "G", "I_yy", "I_zz")
EFFECTIVE = (
    ("m - X_udot", "m", "X_udot"),
    ("m - Y_vdot", "m", "Y_vdot"),
    ("m - Z_wdot", "m", "Z_wdot"),
    ("I_yy - M_qdot", "I_yy", "M_qdot"),
    ("I_zz - N_rdot", "I_zz", "N_rdot"),
)
DISSIPATIVE = ("X_u", "Y_v", "Z_w", "M_q", "N_r", "X_uu", "Y_vv", "Z_ww", "M_qq", "N_rr")


def physical_problems(table: dict[str, float]) -> list[str]:
    """Why a set of Table 1 entries is not a physical vehicle (empty if it is one), one phrase per problem."""
    out = [f"{k}: expected a finite number, got {table[k]}" for k in TABLE1_FIELDS if not math.isfinite(table[k])]
    out += [f"{k}: expected a number > 0, got {table[k]:g}" for k in POSITIVE if not table[k] > 0.0]
    for label, a, b in EFFECTIVE:
        if not table[a] - table[b] > 0.0:
            out.append(f"{label}: expected an effective mass or inertia > 0, got {table[a] - table[b]:.4g}")
    out += [
        f"{k}: expected a damping coefficient <= 0 (dissipative), got {table[k]:g}"
        for k in DISSIPATIVE
        if not table[k] <= 0.0
    ]
    return out


def scaled_problems(table: dict[str, float], keys, low: float, high: float) -> list[str]:
    """Why some plant with each entry in ``keys`` multiplied by its own factor in [low, high] is not physical.

    Factors > 0 keep every sign; only an effective mass (linear in two factors) can then turn, so its worst
    corner is checked.
    """
    if not low > 0.0:
        return [f"expected factors > 0 (a factor <= 0 makes a mass, inertia or damping non-physical), got {low:g}"]
    out = []
    for label, a, b in EFFECTIVE:
        fa = (low, high) if a in keys else (1.0,)
        fb = (low, high) if b in keys else (1.0,)
        worst = min(table[a] * x - table[b] * y for x in fa for y in fb)
        if not worst > 0.0:
            out.append(f"{label} can reach {worst:.4g} with factors in [{low:g}, {high:g}]: expected > 0")
    return out


def table1_of(veh: Vehicle) -> dict[str, float]:
    """The 21 Table 1 entries of a vehicle (the inverse of :func:`make_vehicle`)."""
    return {k: getattr(veh, k) for k in TABLE1_FIELDS}


@kernel
def damping(veh: Vehicle, u_r: float, v_r: float, w_r: float, q: float, r: float):
    """Nonlinear damping d1..d5 after eq. (4), on the relative velocities (docs/model.md §1)."""
    d1 = -veh.X_u - veh.X_uu * abs(u_r)
    d2 = -veh.Y_v - veh.Y_vv * abs(v_r)
    d3 = -veh.Z_w - veh.Z_ww * abs(w_r)
    d4 = -veh.M_q - veh.M_qq * abs(q)
    d5 = -veh.N_r - veh.N_rr * abs(r)
    return d1, d2, d3, d4, d5


@kernel
def model_terms(veh: Vehicle, theta: float, u_r: float, v_r: float, w_r: float, q: float, r: float):
    """The known dynamics f1, f2, f3 of the actuated channels, eq. (21) with docs/model.md §1's fixes.

    f2 uses m z_g for the coupling and the restoring moment z_g G sin(theta) in N m (the paper's m2 z_g and
    m4 M_g are typos). Returns (f1 [N], f2 [N m], f3 [N m]).
    """
    d1, _, _, d4, d5 = damping(veh, u_r, v_r, w_r, q, r)
    f1 = veh.m2 * v_r * r - veh.m3 * w_r * q - d1 * u_r
    f2 = (
        -(veh.m1 - veh.m3) * u_r * w_r
        + veh.m * veh.z_g * (r * v_r - q * w_r)
        - d4 * q
        - veh.z_g * veh.G * math.sin(theta)
    )
    f3 = (veh.m1 - veh.m2) * u_r * v_r - d5 * r
    return f1, f2, f3


@kernel
def kinematics(theta, psi, u_r, v_r, w_r, q, r, cu, cv, cw):
    """Earth-frame position and attitude rates, eq. (3); (cu, cv, cw) is the earth-frame current [m/s].

    Returns (xdot, ydot, zdot, thetadot, psidot). psidot = r / cos(theta) is singular at |theta| = 90 deg,
    which is why the engine stops a run at |theta| = 85 deg (docs/model.md §8).
    """
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    xdot = u_r * cp * ct - v_r * sp + w_r * cp * st + cu
    ydot = u_r * sp * ct + v_r * cp + w_r * sp * st + cv
    zdot = -u_r * st + w_r * ct + cw
    return xdot, ydot, zdot, q, r / ct


@kernel
def kinetics(veh: Vehicle, theta, u_r, v_r, w_r, q, r, X, Y, Z, M, N, tdu, tdv, tdw, tdq, tdr):
    """Relative-velocity accelerations, eq. (4) with docs/model.md §1's fixes.

    X, M, N are the inputs X_tau [N], M_tau, N_tau [N m]; Y, Z the side forces [N] of the vehicle's fins (0
    with ideal actuators: eq. 4 has no sway or heave input); td* are the disturbances, as accelerations
    [m/s^2, rad/s^2]. Returns (u_r', v_r', w_r', q', r').
    """
    _, d2, d3, _, _ = damping(veh, u_r, v_r, w_r, q, r)
    f1, f2, f3 = model_terms(veh, theta, u_r, v_r, w_r, q, r)
    mzg = veh.m * veh.z_g
    udot = (f1 + X) / veh.m1 + tdu
    vdot = (-mzg * r * q - veh.m1 * u_r * r - d2 * v_r + Y) / veh.m2 + tdv
    wdot = (mzg * q * q + veh.m1 * u_r * q - d3 * w_r + Z) / veh.m3 + tdw
    qdot = (f2 + M) / veh.m4 + tdq
    rdot = (f3 + N) / veh.m5 + tdr
    return udot, vdot, wdot, qdot, rdot


@kernel
def current_in_body(theta: float, psi: float, cu: float, cv: float, cw: float):
    """Earth-frame current expressed in the body frame, v_c = J^T(eta) v_f (after eq. 2, with phi = 0)."""
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    uc = cp * ct * cu + sp * ct * cv - st * cw
    vc = -sp * cu + cp * cv
    wc = cp * st * cu + sp * st * cv + ct * cw
    return uc, vc, wc


@kernel
def flow_angles(u: float, v: float, w: float):
    """True angle of attack and crab angle from the absolute body velocities, eq. (7).

    alpha = -atan(w/u), beta = atan(v/u); atan2 keeps them defined when u <= 0.
    """
    return -math.atan2(w, u), math.atan2(v, u)
