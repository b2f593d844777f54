"""REMUS 100, 6-DOF: the remus100 model of Fossen's Python Vehicle Simulator (PVS), term by term.

Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed., Wiley 2021, §8.4 (the MSS and
PVS ``remus100``; we follow the PVS version). The state is the earth position and Euler angles
eta = (x, y, z, phi, theta, psi) and the body velocities relative to the water nu_r = (u_r, v_r, w_r, p, q, r);
the actuators (rpm n, stern planes delta_s, rudder delta_r) are states of their own. Everything about the
centre of the hull (CO); the centre of gravity is z_g below it, the centre of buoyancy at the CO.

    M nu_r' = tau + tau_liftdrag + tau_crossflow - (C_RB(nu_r) + C_A(nu_r) + D(U_r)) nu_r - g(eta)   (R1)
    eta' = [R(Theta) nu_r[0:3] + v_c ; T(Theta) nu_r[3:6]]                                         (R2)

(R1) is the PVS's remus100.dynamics (Fossen 2021, §8.4.2), (R2) its gnc.attitudeEuler with gnc.Rzyx and
gnc.Tzyx (zyx Euler angles, Fossen 2021, §2.2); each function below names the PVS function it follows.

with v_c the earth-frame current. The PVS integrates the velocity over ground nu = nu_r + nu_c with
nu' = nu_c' + M^-1 (...), nu_c' its hand-written current derivative; for the yaw-rotated constant current it
uses, that is the same as integrating nu_r. We integrate nu_r, so that any earth-frame current (3-D,
time-varying) enters through the kinematics and the body current R^T v_c needs no derivative; the velocity
over ground (the trajectory's u, v, w) is nu_r + R^T v_c. What the PVS does and we keep, or change, is listed
in scenarios/vehicles/remus100.yaml.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from auvbench.core.jit import kernel
from auvbench.model.actuators.fins import FinsModel, propeller_thrust, propeller_torque
from auvbench.model.actuators.forces import saturate

#: Hoerner's 2-D cross-flow drag coefficient against B / (2 T), digitised (Fossen's gnc.Hoerner).
HOERNER_X = (
    0.0109, 0.1766, 0.3530, 0.4519, 0.4728, 0.4929, 0.4933, 0.5585, 0.6464, 0.8336,
    0.9880, 1.3081, 1.6392, 1.8600, 2.3129, 2.6000, 3.0088, 3.4508, 3.7379, 4.0031,
)  # fmt: skip
HOERNER_Y = (
    1.9661, 1.9657, 1.8976, 1.7872, 1.5837, 1.2786, 1.2108, 1.0836, 0.9986, 0.8796,
    0.8284, 0.7599, 0.6914, 0.6571, 0.6307, 0.5962, 0.5868, 0.5859, 0.5599, 0.5593,
)  # fmt: skip


class Remus(NamedTuple):
    """The 6-DOF model's constants (SI), derived from the vehicle file by :func:`remus_model`."""

    rho: float
    L: float  # m
    diam: float  # m
    S: float  # m^2, hull reference area 0.7 L diam
    CD_0: float  # parasitic drag coefficient on S
    CL_alpha: float  # hull lift slope (Beard and McLain), 1/rad
    oswald: float  # Oswald efficiency e of the induced drag
    AR: float  # hull aspect ratio diam^2 / S
    m: float  # kg
    z_g: float  # m, CG below the CO
    W: float  # N, weight (= buoyancy)
    I_x: float  # kg m^2, about the CO: I_CG + m z_g^2 for roll and pitch
    I_y: float
    I_z: float
    A_1: float  # added mass, diagonal (kg, kg m^2)
    A_2: float
    A_3: float
    A_4: float
    A_5: float
    A_6: float
    D_1: float  # linear damping, diagonal (before the surge and sway fade)
    D_2: float
    D_3: float
    D_4: float
    D_5: float
    D_6: float
    fade: float  # D_1, D_2 are multiplied by exp(-fade U_r)
    cd_2d: float  # Hoerner's cross-flow coefficient
    strips: int  # cross-flow strips: strips + 1 points from -L/2 to L/2, each of width L / strips
    roll_torque: float  # share of the propeller torque that reaches roll (PVS: 1/10)


def hoerner(b: float, t: float) -> float:
    """Hoerner's 2-D cross-flow drag coefficient for beam b and draft t (linear interpolation)."""
    return float(np.interp(b / (2.0 * t), HOERNER_X, HOERNER_Y))


def lamb_k_factors(a: float, b: float) -> tuple[float, float, float]:
    """Lamb's k-factors of a prolate spheroid of semi-axes a > b (Fossen 2021, §8.4.2): k1, k2, k'."""
    e = math.sqrt(1.0 - (b / a) ** 2)
    log = math.log((1.0 + e) / (1.0 - e))
    alpha_0 = (2.0 * (1.0 - e**2) / e**3) * (0.5 * log - e)
    beta_0 = 1.0 / e**2 - (1.0 - e**2) / (2.0 * e**3) * log
    k1 = alpha_0 / (2.0 - alpha_0)
    k2 = beta_0 / (2.0 - beta_0)
    k_prime = e**4 * (beta_0 - alpha_0) / ((2.0 - e**2) * (2.0 * e**2 - (2.0 - e**2) * (beta_0 - alpha_0)))
    return k1, k2, k_prime


#: The hull's domain: a prolate spheroid (L > diam; Lamb's factors lose their digits as L/diam -> 1) of a
#: vehicle's size.
HULL_MIN_ASPECT, HULL_MAX_L, HULL_MIN_DIAM = 1.1, 1000.0, 1e-3


def hull_problem(p: dict[str, Any], rho: float, g: float) -> str | None:
    """Why a `hull:` section is outside its equations' domain (one line naming the key), or None: the
    spheroid's aspect, the vehicle's size, then every constant of the model finite and the masses, inertias
    and damping positive."""
    L, diam = p["L"], p["diam"]
    if not L <= HULL_MAX_L:
        return f"hull.L: expected a length of at most {HULL_MAX_L:g} m, got {L:g}"
    if not diam >= HULL_MIN_DIAM:
        return f"hull.diam: expected a diameter of at least {HULL_MIN_DIAM:g} m, got {diam:g}"
    if not L >= HULL_MIN_ASPECT * diam:
        return (
            f"hull.diam: expected a diameter below L / {HULL_MIN_ASPECT:g} = {L / HULL_MIN_ASPECT:.4g} m (the hull "
            f"is a prolate spheroid, longer than wide), got {diam:g} with L = {L:g}"
        )
    try:
        rm = remus_model(p, rho, g)
    except (ArithmeticError, ValueError) as exc:
        return f"hull: its model constants cannot be computed ({type(exc).__name__}: {exc})"
    for name, value in rm._asdict().items():
        if not math.isfinite(value):
            return f"hull: the model's {name} is not a finite number ({value}); check L, diam and the hull's factors"
    for name in ("m", "I_x", "I_y", "I_z", "A_1", "A_2", "A_3", "A_5", "A_6"):
        if not getattr(rm, name) > 0.0:
            return f"hull: the model's {name} is {getattr(rm, name):.4g}, expected > 0; check L and diam"
    return None


def remus_model(p: dict[str, Any], rho: float, g: float) -> Remus:
    """The model's constants from a remus100 vehicle file's `hull:` section (Fossen 2021, §8.4.2; PVS)."""
    L, diam = p["L"], p["diam"]
    a, b = L / 2.0, diam / 2.0
    S = p["area_fraction"] * L * diam
    m = 4.0 / 3.0 * math.pi * rho * a * b**2  # the spheroid's displaced mass
    Ix, Iy = 0.4 * m * b**2, 0.2 * m * (a**2 + b**2)
    Iz = Iy
    z_g = p["z_g"]
    k1, k2, kp = lamb_k_factors(a, b)
    A = (m * k1, m * k2, m * k2, p["r44"] * Ix, kp * Iy, kp * Iy)
    # the diagonal of M = M_RB + M_A about the CO (M_RB = H(r_bg)^T M_CG H(r_bg))
    M = (m + A[0], m + A[1], m + A[2], Ix + m * z_g**2 + A[3], Iy + m * z_g**2 + A[4], Iz + A[5])
    W = m * g
    w_roll, w_pitch = math.sqrt(W * z_g / M[3]), math.sqrt(W * z_g / M[4])
    AR = diam**2 / S
    return Remus(
        rho=rho,
        L=L,
        diam=diam,
        S=S,
        CD_0=p["Cd"] * math.pi * b**2 / S,
        CL_alpha=math.pi * AR / (1.0 + math.sqrt(1.0 + (AR / 2.0) ** 2)),
        oswald=p["oswald"],
        AR=AR,
        m=m,
        z_g=z_g,
        W=W,
        I_x=Ix + m * z_g**2,
        I_y=Iy + m * z_g**2,
        I_z=Iz,
        A_1=A[0],
        A_2=A[1],
        A_3=A[2],
        A_4=A[3],
        A_5=A[4],
        A_6=A[5],
        D_1=M[0] / p["T_surge"],
        D_2=M[1] / p["T_sway"],
        D_3=M[2] / p["T_heave"],
        D_4=M[3] * 2.0 * p["zeta_roll"] * w_roll,
        D_5=M[4] * 2.0 * p["zeta_pitch"] * w_pitch,
        D_6=M[5] / p["T_yaw"],
        fade=p["damping_fade"],
        cd_2d=hoerner(diam, diam),
        strips=int(p["strips"]),
        roll_torque=p["roll_torque"],
    )


@kernel
def cross(a0, a1, a2, b0, b1, b2):
    """a x b."""
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@kernel
def coriolis_rigid(rm: Remus, u, v, w, p, q, r):
    """C_RB(nu) nu of M_RB about the CO, as the PVS's gnc.m2c(M_RB, nu) builds it: with a = M_RB nu,
    [nu_2 x a_1 ; nu_1 x a_1 + nu_2 x a_2]."""
    mz = rm.m * rm.z_g
    a0, a1, a2 = rm.m * u + mz * q, rm.m * v - mz * p, rm.m * w
    a3, a4, a5 = rm.I_x * p - mz * v, rm.I_y * q + mz * u, rm.I_z * r
    f0, f1, f2 = cross(p, q, r, a0, a1, a2)
    g0, g1, g2 = cross(u, v, w, a0, a1, a2)
    h0, h1, h2 = cross(p, q, r, a3, a4, a5)
    return f0, f1, f2, g0 + h0, g1 + h1, g2 + h2


@kernel
def coriolis_added(rm: Remus, u, v, w, p, q, r):
    """C_A(nu) nu of the diagonal added mass, with the PVS's zeroed entries C_A[4,0], [0,4], [4,2], [2,4],
    [5,0], [0,5], [5,1], [1,5] (the Munk moments in pitch and yaw and their surge-heave-sway partners; the
    PVS drops them because without quadratic rotational damping they destabilise the model). C_A stays
    skew-symmetric, so it does no work."""
    return (
        0.0,
        -rm.A_3 * w * p,
        rm.A_2 * v * p,
        (rm.A_3 - rm.A_2) * v * w + (rm.A_6 - rm.A_5) * q * r,
        (rm.A_4 - rm.A_6) * p * r,
        (rm.A_5 - rm.A_4) * p * q,
    )


@kernel
def hull_lift_drag(rm: Remus, u, w, U_r):
    """Hull lift and drag in the vertical plane (PVS forceLiftDrag; Beard and McLain 2012): (X, Z) [N] at the
    angle of attack alpha = atan2(w_r, u_r) and relative speed U_r."""
    alpha = math.atan2(w, u)
    CL = rm.CL_alpha * alpha
    CD = rm.CD_0 + CL * CL / (math.pi * rm.oswald * rm.AR)
    k = 0.5 * rm.rho * U_r * U_r * rm.S
    drag, lift = k * CD, k * CL
    ca, sa = math.cos(alpha), math.sin(alpha)
    return ca * (-drag) - sa * (-lift), sa * (-drag) + ca * (-lift)


@kernel
def crossflow_drag(rm: Remus, v, r):
    """Cross-flow drag in sway and yaw by strip theory (PVS crossFlowDrag, draft = beam = diam): (Y, N).
    As published: strips + 1 points from -L/2 to L/2, each weighted by the full strip width."""
    dx = rm.L / rm.strips
    Y = N = 0.0
    x = -rm.L / 2.0
    k = 0.5 * rm.rho * rm.diam * rm.cd_2d * dx
    for _ in range(rm.strips + 1):
        vx = v + x * r
        ucf = abs(vx) * vx
        Y -= k * ucf
        N -= k * x * ucf
        x += dx
    return Y, N


@kernel
def restoring(rm: Remus, phi, theta):
    """g(eta) about the CO for W = B, CG z_g below the CB at the CO (gnc.gvect): (K, M); forces are zero."""
    return rm.z_g * rm.W * math.cos(theta) * math.sin(phi), rm.z_g * rm.W * math.sin(theta)


@kernel
def rotation(phi, theta, psi):
    """The nine entries of R_zyx(phi, theta, psi), row by row (gnc.Rzyx; of (R2))."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    return (
        cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st,
        sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf,
        -st, ct * sf, ct * cf,
    )  # fmt: skip


@kernel
def current_body(phi, theta, psi, cu, cv, cw):
    """The earth-frame current (cu, cv, cw) in the body: R^T v_c."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation(phi, theta, psi)
    return (
        r00 * cu + r10 * cv + r20 * cw,
        r01 * cu + r11 * cv + r21 * cw,
        r02 * cu + r12 * cv + r22 * cw,
    )


@kernel
def euler_kinematics(phi, theta, psi, u, v, w, p, q, r, cu, cv, cw):
    """eta' of (R2): R(Theta) nu_r[0:3] + v_c and T(Theta) omega (gnc.Rzyx, gnc.Tzyx)."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation(phi, theta, psi)
    cf, sf, ct, tt = math.cos(phi), math.sin(phi), math.cos(theta), math.tan(theta)
    return (
        r00 * u + r01 * v + r02 * w + cu,
        r10 * u + r11 * v + r12 * w + cv,
        r20 * u + r21 * v + r22 * w + cw,
        p + sf * tt * q + cf * tt * r,
        cf * q - sf * r,
        sf / ct * q + cf / ct * r,
    )


@kernel
def actuator_forces(rm: Remus, a: FinsModel, n, ds, dr, U, u, v, w):
    """tau of the propeller and fins (PVS): thrust (1 - t) T with the advance speed from the speed over
    ground U, the propeller torque's share in roll, fin drag and lift at the horizontal (rudder) and vertical
    (stern planes) relative speeds. Deflections and rpm are held within their limits. (X, Y, Z, K, M, N)."""
    n, ds, dr = saturate(n, a.max_rpm), saturate(ds, a.max_s), saturate(dr, a.max_r)
    U_h2, U_v2 = u * u + v * v, u * u + w * w
    k_r = 0.5 * rm.rho * U_h2 * a.area_r * a.lift_r
    k_s = 0.5 * rm.rho * U_v2 * a.area_s * a.lift_s
    Y_r, Z_s = -k_r * dr, -k_s * ds
    X = propeller_thrust(a, n, U) - k_r * dr * dr - k_s * ds * ds
    K = rm.roll_torque * propeller_torque(a, n, U)
    return X, a.side * Y_r, a.side * Z_s, K, -a.x_s * Z_s, a.x_r * Y_r


@kernel
def mass_solve(rm: Remus, f0, f1, f2, f3, f4, f5):
    """M^-1 f for M = M_RB + M_A: diagonal but for the surge-pitch and sway-roll couplings of the CG offset
    (M[0,4] = m z_g, M[1,3] = -m z_g), solved as two 2x2 blocks."""
    mz = rm.m * rm.z_g
    m11, m22, m33 = rm.m + rm.A_1, rm.m + rm.A_2, rm.m + rm.A_3
    m44, m55, m66 = rm.I_x + rm.A_4, rm.I_y + rm.A_5, rm.I_z + rm.A_6
    d15 = m11 * m55 - mz * mz
    d24 = m22 * m44 - mz * mz
    a0, a4 = (m55 * f0 - mz * f4) / d15, (m11 * f4 - mz * f0) / d15
    a1, a3 = (m44 * f1 + mz * f3) / d24, (m22 * f3 + mz * f1) / d24
    return a0, a1, f2 / m33, a3, a4, f5 / m66


@kernel
def remus_rates(rm: Remus, a: FinsModel, eta, nu, act, current, dist):
    """(eta', nu_r') of (R1) and (R2) at eta = (x, y, z, phi, theta, psi), nu = nu_r, act = (n [rpm], delta_s,
    delta_r [rad]), the earth-frame current (cu, cv, cw) and disturbance accelerations (u, v, w, q, r)."""
    _, _, _, phi, theta, psi = eta
    u, v, w, p, q, r = nu
    cu, cv, cw = current
    ucb, vcb, wcb = current_body(phi, theta, psi, cu, cv, cw)
    U = math.sqrt((u + ucb) ** 2 + (v + vcb) ** 2 + (w + wcb) ** 2)  # speed over ground (the propeller's)
    U_r = math.sqrt(u * u + v * v + w * w)
    tX, tY, tZ, tK, tM, tN = actuator_forces(rm, a, act[0], act[1], act[2], U, u, v, w)
    lX, lZ = hull_lift_drag(rm, u, w, U_r)
    cY, cN = crossflow_drag(rm, v, r)
    gK, gM = restoring(rm, phi, theta)
    c0, c1, c2, c3, c4, c5 = coriolis_rigid(rm, u, v, w, p, q, r)
    e0, e1, e2, e3, e4, e5 = coriolis_added(rm, u, v, w, p, q, r)
    fade = math.exp(-rm.fade * U_r)
    f0 = tX + lX - c0 - e0 - rm.D_1 * fade * u
    f1 = tY + cY - c1 - e1 - rm.D_2 * fade * v
    f2 = tZ + lZ - c2 - e2 - rm.D_3 * w
    f3 = tK - c3 - e3 - rm.D_4 * p - gK
    f4 = tM - c4 - e4 - rm.D_5 * q - gM
    f5 = tN + cN - c5 - e5 - rm.D_6 * r
    du, dv, dw, dp, dq, dr = mass_solve(rm, f0, f1, f2, f3, f4, f5)
    deta = euler_kinematics(phi, theta, psi, u, v, w, p, q, r, cu, cv, cw)
    dnu = (du + dist[0], dv + dist[1], dw + dist[2], dp, dq + dist[3], dr + dist[4])
    return deta, dnu, (tX, tY, tZ, tK, tM, tN)
