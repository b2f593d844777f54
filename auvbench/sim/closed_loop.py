"""The closed loop: guidance and control on the measured state, actuation, and the plant, eqs (3)-(35).

Two ways of running it share every piece:

- continuous control (the paper's): :func:`closed_loop` evaluates everything at each RK4 stage on the exact
  state; the controller's states are integrated with the plant's;
- sampled control (scenario ``control: {rate_hz: ...}``), in this order at each sample t_k = k T:
  (1) the controller's states take the update of the previous period, X_c += T X_c' (:mod:`.control.discrete`:
  the command filters and the observer with their zero-order-hold gains, so that this is their exact
  recursion and a filter's reported derivative is the slope of its update; forward Euler for the ALOS, ILOS
  and adaptive-bound states); (2) the plant state is measured (true state plus sensor errors); (3) guidance,
  observer and control run on the measurement (:func:`control_sample`) and (4) their actuator commands and
  state rates are held; (5) RK4 integrates plant and actuators over the period with the held commands
  (:func:`plant_stage`), and the virtual target at its held speed, so that the path errors between samples
  (the metrics') are those to s(t) = s_k + (t - t_k) s'_k, which reaches s_{k+1} at the next sample.

Where each value lives is documented in :mod:`auvbench.core.layout`.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from auvbench.core.angles import wrap
from auvbench.core.jit import kernel
from auvbench.core.layout import (
    IAH,
    IBH,
    ID1,
    ID2,
    ID3,
    IDR,
    IDS,
    IMA,
    IN_PROP,
    INA,
    IP,
    IPHI,
    IPS,
    IQ,
    IR,
    IS,
    ITH,
    IU,
    IV,
    IW,
    IX,
    IXA,
    IXPS,
    IXQ,
    IXR,
    IXTH,
    IY,
    IYI,
    IZ,
    IZ1,
    IZ2,
    IZ3,
    IZI,
    S_AL,
    S_BE,
    S_CU,
    S_CV,
    S_CW,
    S_DPS,
    S_DRC,
    S_DRD,
    S_DSC,
    S_DSD,
    S_DTH,
    S_K,
    S_M,
    S_MC,
    S_MEAS,
    S_N,
    S_NC,
    S_NCMD,
    S_PSD,
    S_PSDD,
    S_PSE,
    S_PSF,
    S_QD,
    S_QDD,
    S_RD,
    S_RDD,
    S_SATN,
    S_SATR,
    S_SATS,
    S_THD,
    S_THDD,
    S_THE,
    S_THF,
    S_THQ,
    S_THR,
    S_THU,
    S_TQ,
    S_TR,
    S_TU,
    S_TV,
    S_TW,
    S_UF,
    S_UG,
    S_UR,
    S_VG,
    S_WG,
    S_X,
    S_XC,
    S_XE,
    S_Y,
    S_YE,
    S_Z,
    S_ZE,
)
from auvbench.model import environment as env
from auvbench.model.actuators import FINS
from auvbench.model.actuators.fins import FinsModel, achieved_forces, allocate, rpm_rate, servo_rate
from auvbench.model.actuators.forces import ActuatorParams, rate_limited_rate, saturate
from auvbench.model.control import BACKSTEPPING, ControlParams, dynamic_inputs
from auvbench.model.control.discrete import zoh_gain
from auvbench.model.control.dynamic import adaptive_bound_rate, ndo_estimate, ndo_rate
from auvbench.model.control.kinematic import filter_rate, relative_speed, virtual_rates, virtual_target_speed
from auvbench.model.guidance import GuidanceParams, guide
from auvbench.model.guidance.alos import conditional_integration
from auvbench.model.paths import frame_angles, frame_axes, frame_rates, path_point, position_error
from auvbench.model.plants import REMUS100
from auvbench.model.plants.remus100 import Remus, current_body, remus_rates
from auvbench.model.vehicle import Vehicle, current_in_body, flow_angles, kinematics, kinetics, model_terms

OBSERVER_ACHIEVED = 0
OBSERVER_COMMANDED = 1
#: Variant `observer_input` of a method: what the NDO is told the plant received (issue: realism).
OBSERVER_INPUTS = {"achieved": OBSERVER_ACHIEVED, "commanded": OBSERVER_COMMANDED}


class Problem(NamedTuple):
    """A scenario in the engine's form: scalars and small records (the schedules and sensor errors travel
    separately, as arrays), so that passing it to the closed loop costs no reference counting."""

    plant: Vehicle  # the simulated vehicle
    model: Vehicle  # the controller's nominal model
    path_kind: int
    path_prm: tuple  # the path's parameters (paths.pack_params)
    cf_max: float
    cu_max: float
    y_max: float  # failure limits (SPEC §8)
    z_max: float
    theta_max: float
    actuation: int  # actuators.IDEAL or actuators.FINS
    fins: FinsModel  # the vehicle's propeller and fins (a placeholder with IDEAL)
    plant_kind: int  # plants.TABLE1 (the paper's 5-DOF, `plant`) or plants.REMUS100 (`remus`)
    remus: Remus  # the 6-DOF model (a placeholder for TABLE1)


class MethodParams(NamedTuple):
    """Everything the engine needs of a method: guidance, controller and actuator records, R1's frame, and what
    its observer is told the plant received."""

    guidance: GuidanceParams
    control: ControlParams
    actuators: ActuatorParams
    frame: int
    observer_input: int
    direct: int  # 1: open loop on a fin vehicle, the "forces" are the rpm and fin commands themselves


# ---------------------------------------------------------------------------------------- the pieces


@kernel
def path_frame(pr: Problem, frame: int, x: float, y: float, z: float, s: float):
    """The virtual target's frame and the errors to it, eqs (5)-(8): (x_e, y_e, z_e, theta_f, psi_f, c_f, c_u,
    |p'(s)|)."""
    px, py, pz, x1, y1, z1, x2, y2, z2 = path_point(pr.path_kind, pr.path_prm, s)
    theta_f, psi_f = frame_angles(x1, y1, z1)
    c_f, c_u, speed = frame_rates(x1, y1, z1, x2, y2, z2)
    ct_f, st_f, cp_f, sp_f = frame_axes(x1, y1, z1)
    xe, ye, ze = position_error(frame, ct_f, st_f, cp_f, sp_f, x - px, y - py, z - pz)
    return xe, ye, ze, theta_f, psi_f, c_f, c_u, speed


@kernel
def controller(y, X, E, dX, sig, pr: Problem, mp: MethodParams, T: float):
    """Guidance, kinematic and dynamic control on the measured plant state y (its first 10 entries, layout
    order) and the controller's states in X: writes the controller states' rates (but the observer's) into
    dX and the controller's signals into sig; returns the saturated commands (X, M, N) and the nominal model
    terms f1, f2, f3 the observer needs. T is the control period (0: continuous control), which sets the
    filters' and observer's gains (:mod:`auvbench.model.control.discrete`)."""
    th, ps = y[ITH], y[IPS]
    u, v, w, q, r = y[IU], y[IV], y[IW], y[IQ], y[IR]
    gp, cp, md = mp.guidance, mp.control, pr.model

    xe, ye, ze, theta_f, psi_f, c_f, c_u, speed = path_frame(pr, mp.frame, y[IX], y[IY], y[IZ], X[IS])
    theta_d, psi_d, theta_e, psi_e, d_theta, d_psi, a_dot, b_dot, yi_dot, zi_dot = guide(
        gp, th, ps, theta_f, psi_f, c_f, c_u, pr.cf_max, pr.cu_max, ye, ze, X[IAH], X[IBH], X[IYI], X[IZI]
    )

    # Kinematic control, eq. (15), with the command filters of SPEC §4.
    U_r = relative_speed(u, v, w)
    u_F = virtual_target_speed(cp.k_b, cp.k_1, U_r, psi_e, theta_e, xe)
    theta_d_dot = filter_rate(theta_d - X[IXTH], cp.T_f, T)
    psi_d_dot = filter_rate(wrap(psi_d - X[IXPS]), cp.T_f, T)
    q_d, r_d = virtual_rates(cp.k_theta, cp.k_psi, th, th - theta_d, wrap(ps - psi_d), theta_d_dot, psi_d_dot)
    q_d_dot = filter_rate(q_d - X[IXQ], cp.T_f, T)
    r_d_dot = filter_rate(r_d - X[IXR], cp.T_f, T)

    # Dynamic control and observer estimates, eqs (20)-(35), on the controller's nominal model.
    f1, f2, f3 = model_terms(md, th, u, v, w, q, r)
    tau_hat_u = tau_hat_q = tau_hat_r = 0.0
    if cp.observer:
        tau_hat_u = ndo_estimate(X[IZ1], zoh_gain(cp.h_1, T), u)
        tau_hat_q = ndo_estimate(X[IZ2], zoh_gain(cp.h_2, T), q)
        tau_hat_r = ndo_estimate(X[IZ3], zoh_gain(cp.h_3, T), r)
    u_e, q_e, r_e = u - cp.u_d, q - q_d, r - r_d
    Xt, Mt, Nt = dynamic_inputs(
        cp, md, f1, f2, f3, X[ID1], X[ID2], X[ID3], u_e, q_e, r_e, tau_hat_u, tau_hat_q, tau_hat_r,
        q_d_dot, r_d_dot, E[env.THR_X], E[env.THR_M], E[env.THR_N],
    )  # fmt: skip
    ap = mp.actuators
    Xc, Mc, Nc = saturate(Xt, ap.X_max), saturate(Mt, ap.M_max), saturate(Nt, ap.N_max)
    # which commands are at their limit (the vehicle's allocation overwrites these with its own)
    sig[S_SATN] = 1.0 if Xc != Xt else 0.0
    sig[S_SATS] = 1.0 if Mc != Mt else 0.0
    sig[S_SATR] = 1.0 if Nc != Nt else 0.0

    dX[IS] = u_F / speed
    dX[IAH], dX[IBH], dX[IYI], dX[IZI] = a_dot, b_dot, yi_dot, zi_dot
    dX[IXTH], dX[IXPS], dX[IXQ], dX[IXR] = theta_d_dot, psi_d_dot, q_d_dot, r_d_dot
    if cp.code == BACKSTEPPING:  # the adaptive bounds of eqs (24), (29), (34)
        dX[ID1] = adaptive_bound_rate(cp.k_delta_1, u_e)
        dX[ID2] = adaptive_bound_rate(cp.k_delta_2, q_e)
        dX[ID3] = adaptive_bound_rate(cp.k_delta_3, r_e)
    else:
        dX[ID1] = dX[ID2] = dX[ID3] = 0.0

    sig[S_XE], sig[S_YE], sig[S_ZE] = xe, ye, ze
    sig[S_THF], sig[S_PSF], sig[S_THD], sig[S_PSD] = theta_f, psi_f, theta_d, psi_d
    sig[S_THE], sig[S_PSE], sig[S_DTH], sig[S_DPS] = theta_e, psi_e, d_theta, d_psi
    sig[S_UR], sig[S_UF], sig[S_QD], sig[S_RD] = U_r, u_F, q_d, r_d
    sig[S_THDD], sig[S_PSDD], sig[S_QDD], sig[S_RDD] = theta_d_dot, psi_d_dot, q_d_dot, r_d_dot
    sig[S_THU], sig[S_THQ], sig[S_THR] = tau_hat_u, tau_hat_q, tau_hat_r
    sig[S_XC], sig[S_MC], sig[S_NC] = Xc, Mc, Nc
    return Xc, Mc, Nc, f1, f2, f3


@kernel
def freeze_adaptation(dX, sig, gp: GuidanceParams) -> None:
    """Conditional integration of the ALOS estimates (variant freeze_on_saturation): alpha_hat holds while
    the pitch input (the stern planes) is at its limit, beta_hat while the yaw input (the rudder) is."""
    dX[IAH] = conditional_integration(dX[IAH], sig[S_SATS], gp.freeze)
    dX[IBH] = conditional_integration(dX[IBH], sig[S_SATR], gp.freeze)


@kernel
def observer_rates(y, X, dX, f1, f2, f3, tX, tM, tN, cp: ControlParams, md: Vehicle, T: float) -> None:
    """The NDO's internal-state rates, eqs (22)/(27)/(32), fed the inputs (tX, tM, tN) the plant received (with
    the gains of control period T, :mod:`auvbench.model.control.discrete`; T = 0: continuous)."""
    if cp.observer:
        dX[IZ1] = ndo_rate(X[IZ1], zoh_gain(cp.h_1, T), y[IU], f1, tX, md.m1)
        dX[IZ2] = ndo_rate(X[IZ2], zoh_gain(cp.h_2, T), y[IQ], f2, tM, md.m4)
        dX[IZ3] = ndo_rate(X[IZ3], zoh_gain(cp.h_3, T), y[IR], f3, tN, md.m5)
    else:
        dX[IZ1] = dX[IZ2] = dX[IZ3] = 0.0


@kernel
def ideal_commands(Xc, Mc, Nc, y, sig, pr: Problem, mp: MethodParams):
    """Ideal actuators take the force commands themselves."""
    return Xc, Mc, Nc


@kernel
def actuator_commands(Xc, Mc, Nc, y, sig, pr: Problem, mp: MethodParams):
    """The commands of the actuators for the force commands: themselves (ideal) or, for the vehicle's propeller
    and fins, the allocation at the measured relative velocity (its commands and limit flags into sig); an
    open loop's rpm and fin commands go to the actuators as they are, within their limits."""
    if pr.actuation != FINS:
        return ideal_commands(Xc, Mc, Nc, y, sig, pr, mp)
    if mp.direct:
        a = pr.fins
        n, ds, dr = saturate(Xc, a.max_rpm), saturate(Mc, a.max_s), saturate(Nc, a.max_r)
        sat_n = 1.0 if n != Xc else 0.0
        sat_s = 1.0 if ds != Mc else 0.0
        sat_r = 1.0 if dr != Nc else 0.0
    else:
        n, ds, dr, sat_n, sat_s, sat_r = allocate(pr.fins, Xc, Mc, Nc, y[IU], y[IV], y[IW])
    sig[S_NCMD], sig[S_DSC], sig[S_DRC] = n, ds, dr
    sig[S_SATN], sig[S_SATS], sig[S_SATR] = sat_n, sat_s, sat_r
    return n, ds, dr


@kernel
def ideal_actuate(X, dX, sig, c1, c2, c3, pr: Problem, ap: ActuatorParams):
    """Ideal actuators: the commands (c1, c2, c3) as (X, Y, Z, M, N), or the rate-limited actuator states."""
    if ap.rate_limited:
        dX[IXA] = rate_limited_rate(c1, X[IXA], ap.act_T, ap.X_rate)
        dX[IMA] = rate_limited_rate(c2, X[IMA], ap.act_T, ap.M_rate)
        dX[INA] = rate_limited_rate(c3, X[INA], ap.act_T, ap.N_rate)
        return X[IXA], 0.0, 0.0, X[IMA], X[INA]
    dX[IXA] = dX[IMA] = dX[INA] = 0.0
    return c1, 0.0, 0.0, c2, c3


@kernel
def actuate(X, dX, sig, c1, c2, c3, pr: Problem, ap: ActuatorParams):
    """The actuators' state rates towards their commands (c1, c2, c3), and the forces (X, Y, Z, M, N) they
    apply to the plant in its true flow. Ideal: the commands, or the rate-limited actuator states."""
    if pr.actuation == FINS:
        a = pr.fins
        dX[IN_PROP] = rpm_rate(c1, X[IN_PROP], a.t_prop)
        dX[IDS] = servo_rate(c2, X[IDS], a.t_s, a.rate_s)
        dX[IDR] = servo_rate(c3, X[IDR], a.t_r, a.rate_r)
        dX[IXA] = dX[IMA] = dX[INA] = 0.0
        sig[S_DSD], sig[S_DRD] = dX[IDS], dX[IDR]
        return achieved_forces(a, X[IN_PROP], X[IDS], X[IDR], X[IU], X[IV], X[IW])
    return ideal_actuate(X, dX, sig, c1, c2, c3, pr, ap)


@kernel
def ideal_observed_input(X, y, fX, fM, fN, Xc, Mc, Nc, pr: Problem, mp: MethodParams):
    """:func:`observed_input` with ideal actuators: the command, or the applied forces."""
    if mp.observer_input == OBSERVER_COMMANDED:
        return Xc, Mc, Nc
    return fX, fM, fN


@kernel
def observed_input(X, y, fX, fM, fN, Xc, Mc, Nc, pr: Problem, mp: MethodParams):
    """What the observer is told the plant received: the command, or what was achieved — the forces of the
    measured actuator states in the measured flow (for ideal actuators, the applied forces)."""
    if mp.observer_input == OBSERVER_COMMANDED:
        return Xc, Mc, Nc
    if pr.actuation == FINS:
        aX, _, _, aM, aN = achieved_forces(pr.fins, X[IN_PROP], X[IDS], X[IDR], y[IU], y[IV], y[IW])
        return aX, aM, aN
    return ideal_observed_input(X, y, fX, fM, fN, Xc, Mc, Nc, pr, mp)


@kernel
def remus_plant_rates(X, E, dX, sig, pr: Problem) -> None:
    """REMUS 100's state rates (plants.remus100): its own propeller and fins act from their states in X."""
    cu, cv, cw = E[env.CUR_U], E[env.CUR_V], E[env.CUR_W]
    dist = (E[env.DIST_U], E[env.DIST_V], E[env.DIST_W], E[env.DIST_Q], E[env.DIST_R])
    deta, dnu, tau = remus_rates(
        pr.remus, pr.fins, (X[IX], X[IY], X[IZ], X[IPHI], X[ITH], X[IPS]),
        (X[IU], X[IV], X[IW], X[IP], X[IQ], X[IR]), (X[IN_PROP], X[IDS], X[IDR]), (cu, cv, cw), dist,
    )  # fmt: skip
    dX[IX], dX[IY], dX[IZ], dX[IPHI], dX[ITH], dX[IPS] = deta
    dX[IU], dX[IV], dX[IW], dX[IP], dX[IQ], dX[IR] = dnu
    sig[S_TU], sig[S_TV], sig[S_TW], sig[S_TQ], sig[S_TR] = dist
    sig[S_X], sig[S_Y], sig[S_Z], sig[S_K], sig[S_M], sig[S_N] = tau
    sig[S_CU], sig[S_CV], sig[S_CW] = cu, cv, cw


@kernel
def plant_rates(X, E, dX, sig, pr: Problem, fX, fY, fZ, fM, fN) -> None:
    """The plant's state rates under the forces (fX, fY, fZ, fM, fN) and the environment E: Table 1's, or a
    6-DOF plant's, which computes its own forces (:func:`remus_plant_rates`)."""
    if pr.plant_kind == REMUS100:
        remus_plant_rates(X, E, dX, sig, pr)
    else:
        table1_plant_rates(X, E, dX, sig, pr, fX, fY, fZ, fM, fN)


@kernel
def table1_plant_rates(X, E, dX, sig, pr: Problem, fX, fY, fZ, fM, fN) -> None:
    """The 5-DOF plant's state rates, eqs (3)-(4), under the forces (fX, fY, fZ, fM, fN) and environment E."""
    th, ps = X[ITH], X[IPS]
    u, v, w, q, r = X[IU], X[IV], X[IW], X[IQ], X[IR]
    cu, cv, cw = E[env.CUR_U], E[env.CUR_V], E[env.CUR_W]
    tdu, tdv, tdw, tdq, tdr = E[env.DIST_U], E[env.DIST_V], E[env.DIST_W], E[env.DIST_Q], E[env.DIST_R]
    dX[IX], dX[IY], dX[IZ], dX[ITH], dX[IPS] = kinematics(th, ps, u, v, w, q, r, cu, cv, cw)
    dX[IU], dX[IV], dX[IW], dX[IQ], dX[IR] = kinetics(
        pr.plant, th, u, v, w, q, r, fX, fY, fZ, fM, fN, tdu, tdv, tdw, tdq, tdr
    )
    sig[S_TU], sig[S_TV], sig[S_TW], sig[S_TQ], sig[S_TR] = tdu, tdv, tdw, tdq, tdr
    sig[S_X], sig[S_M], sig[S_N], sig[S_Y], sig[S_Z] = fX, fM, fN, fY, fZ
    sig[S_CU], sig[S_CV], sig[S_CW] = cu, cv, cw


# ------------------------------------------------------------------------------ continuous control


@kernel
def closed_loop(X, E, dX, sig, pr: Problem, mp: MethodParams):
    """Derivative of the augmented state, and the signals, at state X with environment values E (continuous
    control on the exact state). E holds every schedule channel (environment.CHANNELS) at the stage's time;
    the closed loop itself is time-invariant. The flow angles alpha, beta are left to :func:`flow_signals`."""
    Xc, Mc, Nc, f1, f2, f3 = controller(X, X, E, dX, sig, pr, mp, 0.0)
    c1, c2, c3 = actuator_commands(Xc, Mc, Nc, X, sig, pr, mp)
    freeze_adaptation(dX, sig, mp.guidance)
    fX, fY, fZ, fM, fN = actuate(X, dX, sig, c1, c2, c3, pr, mp.actuators)
    tX, tM, tN = observed_input(X, X, fX, fM, fN, Xc, Mc, Nc, pr, mp)
    observer_rates(X, X, dX, f1, f2, f3, tX, tM, tN, mp.control, pr.model, 0.0)
    plant_rates(X, E, dX, sig, pr, fX, fY, fZ, fM, fN)


@kernel
def closed_loop_stage(t, X, E, dX, sig, pr: Problem, mp: MethodParams) -> None:
    """The stage of the built-in controllers under continuous control (t is not needed)."""
    closed_loop(X, E, dX, sig, pr, mp)


@kernel
def flow_signals(X, E, sig, pr: Problem):
    """The true angle of attack and crab angle of eq. (7) into sig (for stored rows only); for a 6-DOF plant
    also its velocity over ground in the body frame."""
    if pr.plant_kind == REMUS100:
        uc, vc, wc = current_body(X[IPHI], X[ITH], X[IPS], E[env.CUR_U], E[env.CUR_V], E[env.CUR_W])
        sig[S_UG], sig[S_VG], sig[S_WG] = X[IU] + uc, X[IV] + vc, X[IW] + wc
    else:
        uc, vc, wc = current_in_body(X[ITH], X[IPS], E[env.CUR_U], E[env.CUR_V], E[env.CUR_W])
    sig[S_AL], sig[S_BE] = flow_angles(X[IU] + uc, X[IV] + vc, X[IW] + wc)


# -------------------------------------------------------------------------------- sampled control


class Sampled(NamedTuple):
    """The context of sampled control: the method, the period in steps and in seconds, the sensor errors of
    every sample, and scratch arrays: the held actuator commands and the controller's rates of the last
    sample."""

    method: MethodParams
    every: int  # steps per control period
    T: float  # s, the control period (every x dt)
    sensors: np.ndarray  # (n_samples, 10): added to the true plant state at each sample
    hold: np.ndarray  # (3,): the actuator commands held until the next sample
    rates: np.ndarray  # (n_states,): the controller states' rates at the last sample
    y: np.ndarray  # (10,): the measured plant state at the last sample


@kernel
def control_sample(n: int, X, E, sig, pr: Problem, ctx: Sampled) -> None:
    """At a control sample (every ctx.every steps), steps (1)-(4) of the module docstring: the controller's
    states take the previous period's update, the plant is measured, guidance, observer and control run on
    the measurement, and their actuator commands and state rates are held for the period."""
    if n % ctx.every != 0:
        return
    mp, y, rates = ctx.method, ctx.y, ctx.rates
    if n > 0:  # (1) the update of the period that ends here (the virtual target s was integrated over it)
        for j in range(IAH, ID3 + 1):
            X[j] += ctx.T * rates[j]
    k = n // ctx.every
    for j in range(y.shape[0]):  # (2)
        y[j] = X[j] + ctx.sensors[k, j]
        sig[S_MEAS + j] = y[j]
    Xc, Mc, Nc, f1, f2, f3 = controller(y, X, E, rates, sig, pr, mp, ctx.T)  # (3)
    ctx.hold[0], ctx.hold[1], ctx.hold[2] = actuator_commands(Xc, Mc, Nc, y, sig, pr, mp)  # (4)
    freeze_adaptation(rates, sig, mp.guidance)
    if mp.actuators.rate_limited:  # what ideal actuators apply now: their states, or the command itself
        fX, fM, fN = X[IXA], X[IMA], X[INA]
    else:
        fX, fM, fN = Xc, Mc, Nc
    tX, tM, tN = observed_input(X, y, fX, fM, fN, Xc, Mc, Nc, pr, mp)
    observer_rates(y, X, rates, f1, f2, f3, tX, tM, tN, mp.control, pr.model, ctx.T)


@kernel
def plant_stage(t, X, E, dX, sig, pr: Problem, ctx: Sampled) -> None:
    """A stage between samples, step (5): the plant and the actuators under the held commands, the virtual
    target at its held speed; the other controller states are held (their update is discrete); the errors for
    the metrics come from the true position and the moving target."""
    mp = ctx.method
    dX[IS] = ctx.rates[IS]
    for j in range(IAH, ID3 + 1):
        dX[j] = 0.0
    fX, fY, fZ, fM, fN = actuate(X, dX, sig, ctx.hold[0], ctx.hold[1], ctx.hold[2], pr, mp.actuators)
    plant_rates(X, E, dX, sig, pr, fX, fY, fZ, fM, fN)
    xe, ye, ze, _, _, _, _, _ = path_frame(pr, mp.frame, X[IX], X[IY], X[IZ], X[IS])
    sig[S_XE], sig[S_YE], sig[S_ZE] = xe, ye, ze  # the true errors: the metrics' (the controller saw others)
