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
from auvbench.core.layout import ix, sx
from auvbench.model import environment as env
from auvbench.model import paths
from auvbench.model.actuators import FINS
from auvbench.model.actuators.fins import FinsModel, achieved_forces, allocate, rpm_rate, servo_rate
from auvbench.model.actuators.forces import ActuatorParams, rate_limited_rate, saturate
from auvbench.model.control import AUTOPILOT, BACKSTEPPING, ControlParams, dynamic_inputs
from auvbench.model.control.discrete import zoh_gain
from auvbench.model.control.dynamic import adaptive_bound_rate, ndo_estimate, ndo_rate
from auvbench.model.control.kinematic import filter_rate, relative_speed, virtual_rates, virtual_target_speed
from auvbench.model.control.policy import PolicyParams
from auvbench.model.guidance import GuidanceParams
from auvbench.model.guidance.alos import conditional_integration
from auvbench.model.plants import REMUS100
from auvbench.model.plants.remus100 import Remus, current_body, remus_rates
from auvbench.model.registry import POLICY, LosParams
from auvbench.model.vehicle import Vehicle, current_in_body, flow_angles, kinematics, kinetics, model_terms
from auvbench.sim.observe import policy_commands
from auvbench.sim.stages import autopilot_controller, guidance_stage, law_references, path_frame, references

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
    y_max: float  # failure limits (docs/model.md §8)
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
    direct: int  # 1: rpm and fin commands (open loop on a fin vehicle, an autopilot), not forces
    los: LosParams  # the LOS observer between guidance and control (los.on = 0: none)
    policy: PolicyParams  # a policy controller's network (a placeholder for the other controllers)


# ---------------------------------------------------------------------------------------- the pieces


@kernel
def controller(y, X, E, dX, sig, pr: Problem, mp: MethodParams, T: float):
    """Guidance, kinematic and dynamic control on the measured plant state y (its first 10 entries, layout
    order) and the controller's states in X: writes the controller states' rates (but the observer's) into
    dX and the controller's signals into sig; returns the saturated commands (X, M, N) and the nominal model
    terms f1, f2, f3 the observer needs. T is the control period (0: continuous control), which sets the
    filters' and observer's gains (:mod:`auvbench.model.control.discrete`). The fin autopilots, or the
    force-level laws (:func:`force_controller`; the ideal pieces call it directly)."""
    if mp.control.code == AUTOPILOT:
        return autopilot_controller(y, X, E, dX, sig, pr, mp, T)
    return force_controller(y, X, E, dX, sig, pr, mp, T)


@kernel
def force_controller(y, X, E, dX, sig, pr: Problem, mp: MethodParams, T: float):
    """:func:`controller` of the force-level laws (backstepping with or without NDO, a thrust schedule)."""
    th, ps = y[ix.theta], y[ix.psi]
    u, v, w, q, r = y[ix.u_r], y[ix.v_r], y[ix.w_r], y[ix.q], y[ix.r]
    cp, md = mp.control, pr.model

    xe, ye, ze, theta_f, psi_f, speed, theta_d, psi_d, theta_e, psi_e, d_theta, d_psi = guidance_stage(y, X, dX, pr, mp)
    theta_d, psi_d = references(X, dX, theta_d, psi_d, mp, T)

    # Kinematic control, eq. (15), with the command filters of docs/model.md §4.
    U_r = relative_speed(u, v, w)
    u_F = virtual_target_speed(cp.k_b, cp.k_1, U_r, psi_e, theta_e, xe)
    theta_d_dot = filter_rate(theta_d - X[ix.xi_theta], cp.T_f, T)
    psi_d_dot = filter_rate(wrap(psi_d - X[ix.xi_psi]), cp.T_f, T)
    q_d, r_d = virtual_rates(cp.k_theta, cp.k_psi, th, th - theta_d, wrap(ps - psi_d), theta_d_dot, psi_d_dot)
    q_d_dot = filter_rate(q_d - X[ix.xi_q], cp.T_f, T)
    r_d_dot = filter_rate(r_d - X[ix.xi_r], cp.T_f, T)

    # Dynamic control and observer estimates, eqs (20)-(35), on the controller's nominal model.
    f1, f2, f3 = model_terms(md, th, u, v, w, q, r)
    tau_hat_u = tau_hat_q = tau_hat_r = 0.0
    if cp.observer:
        tau_hat_u = ndo_estimate(X[ix.z_1], zoh_gain(cp.h_1, T), u)
        tau_hat_q = ndo_estimate(X[ix.z_2], zoh_gain(cp.h_2, T), q)
        tau_hat_r = ndo_estimate(X[ix.z_3], zoh_gain(cp.h_3, T), r)
    u_e, q_e, r_e = u - cp.u_d, q - q_d, r - r_d
    Xt, Mt, Nt = dynamic_inputs(
        cp, md, f1, f2, f3, X[ix.delta_hat_1], X[ix.delta_hat_2], X[ix.delta_hat_3], u_e, q_e, r_e,
        tau_hat_u, tau_hat_q, tau_hat_r, q_d_dot, r_d_dot, E[env.THR_X], E[env.THR_M], E[env.THR_N],
    )  # fmt: skip
    ap = mp.actuators
    Xc, Mc, Nc = saturate(Xt, ap.X_max), saturate(Mt, ap.M_max), saturate(Nt, ap.N_max)
    # which commands are at their limit (the vehicle's allocation overwrites these with its own)
    sig[sx.sat_prop] = 1.0 if Xc != Xt else 0.0
    sig[sx.sat_stern] = 1.0 if Mc != Mt else 0.0
    sig[sx.sat_rudder] = 1.0 if Nc != Nt else 0.0

    dX[ix.s] = u_F / speed
    dX[ix.xi_theta], dX[ix.xi_psi], dX[ix.xi_q], dX[ix.xi_r] = theta_d_dot, psi_d_dot, q_d_dot, r_d_dot
    if cp.code == BACKSTEPPING:  # the adaptive bounds of eqs (24), (29), (34)
        dX[ix.delta_hat_1] = adaptive_bound_rate(cp.k_delta_1, u_e)
        dX[ix.delta_hat_2] = adaptive_bound_rate(cp.k_delta_2, q_e)
        dX[ix.delta_hat_3] = adaptive_bound_rate(cp.k_delta_3, r_e)
    else:
        dX[ix.delta_hat_1] = dX[ix.delta_hat_2] = dX[ix.delta_hat_3] = 0.0

    sig[sx.x_e], sig[sx.y_e], sig[sx.z_e] = xe, ye, ze
    sig[sx.theta_f], sig[sx.psi_f], sig[sx.theta_d], sig[sx.psi_d] = theta_f, psi_f, theta_d, psi_d
    sig[sx.theta_e], sig[sx.psi_e], sig[sx.delta_theta], sig[sx.delta_psi] = theta_e, psi_e, d_theta, d_psi
    sig[sx.U_r], sig[sx.u_F], sig[sx.q_d], sig[sx.r_d] = U_r, u_F, q_d, r_d
    sig[sx.theta_d_dot], sig[sx.psi_d_dot], sig[sx.q_d_dot], sig[sx.r_d_dot] = theta_d_dot, psi_d_dot, q_d_dot, r_d_dot
    sig[sx.tau_hat_u], sig[sx.tau_hat_q], sig[sx.tau_hat_r] = tau_hat_u, tau_hat_q, tau_hat_r
    sig[sx.X_cmd], sig[sx.M_cmd], sig[sx.N_cmd] = Xc, Mc, Nc
    return Xc, Mc, Nc, f1, f2, f3


@kernel
def freeze_adaptation(dX, sig, gp: GuidanceParams) -> None:
    """Conditional integration of the ALOS estimates (variant freeze_on_saturation): alpha_hat holds while
    the pitch input (the stern planes) is at its limit, beta_hat while the yaw input (the rudder) is."""
    dX[ix.alpha_hat] = conditional_integration(dX[ix.alpha_hat], sig[sx.sat_stern], gp.freeze)
    dX[ix.beta_hat] = conditional_integration(dX[ix.beta_hat], sig[sx.sat_rudder], gp.freeze)


@kernel
def observer_rates(y, X, dX, f1, f2, f3, tX, tM, tN, cp: ControlParams, md: Vehicle, T: float) -> None:
    """The NDO's internal-state rates, eqs (22)/(27)/(32), fed the inputs (tX, tM, tN) the plant received (with
    the gains of control period T, :mod:`auvbench.model.control.discrete`; T = 0: continuous)."""
    if cp.observer:
        dX[ix.z_1] = ndo_rate(X[ix.z_1], zoh_gain(cp.h_1, T), y[ix.u_r], f1, tX, md.m1)
        dX[ix.z_2] = ndo_rate(X[ix.z_2], zoh_gain(cp.h_2, T), y[ix.q], f2, tM, md.m4)
        dX[ix.z_3] = ndo_rate(X[ix.z_3], zoh_gain(cp.h_3, T), y[ix.r], f3, tN, md.m5)
    else:
        dX[ix.z_1] = dX[ix.z_2] = dX[ix.z_3] = 0.0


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
        n, ds, dr, sat_n, sat_s, sat_r = allocate(pr.fins, Xc, Mc, Nc, y[ix.u_r], y[ix.v_r], y[ix.w_r])
    sig[sx.n_cmd], sig[sx.delta_s_cmd], sig[sx.delta_r_cmd] = n, ds, dr
    sig[sx.sat_prop], sig[sx.sat_stern], sig[sx.sat_rudder] = sat_n, sat_s, sat_r
    return n, ds, dr


@kernel
def ideal_actuate(X, dX, sig, c1, c2, c3, pr: Problem, ap: ActuatorParams):
    """Ideal actuators: the commands (c1, c2, c3) as (X, Y, Z, M, N), or the rate-limited actuator states."""
    if ap.rate_limited:
        dX[ix.X_act] = rate_limited_rate(c1, X[ix.X_act], ap.act_T, ap.X_rate)
        dX[ix.M_act] = rate_limited_rate(c2, X[ix.M_act], ap.act_T, ap.M_rate)
        dX[ix.N_act] = rate_limited_rate(c3, X[ix.N_act], ap.act_T, ap.N_rate)
        return X[ix.X_act], 0.0, 0.0, X[ix.M_act], X[ix.N_act]
    dX[ix.X_act] = dX[ix.M_act] = dX[ix.N_act] = 0.0
    return c1, 0.0, 0.0, c2, c3


@kernel
def actuate(X, dX, sig, c1, c2, c3, pr: Problem, ap: ActuatorParams):
    """The actuators' state rates towards their commands (c1, c2, c3), and the forces (X, Y, Z, M, N) they
    apply to the plant in its true flow. Ideal: the commands, or the rate-limited actuator states."""
    if pr.actuation == FINS:
        a = pr.fins
        dX[ix.n_prop] = rpm_rate(c1, X[ix.n_prop], a.t_prop)
        dX[ix.delta_s] = servo_rate(c2, X[ix.delta_s], a.t_s, a.rate_s)
        dX[ix.delta_r] = servo_rate(c3, X[ix.delta_r], a.t_r, a.rate_r)
        dX[ix.X_act] = dX[ix.M_act] = dX[ix.N_act] = 0.0
        sig[sx.delta_s_dot], sig[sx.delta_r_dot] = dX[ix.delta_s], dX[ix.delta_r]
        return achieved_forces(a, X[ix.n_prop], X[ix.delta_s], X[ix.delta_r], X[ix.u_r], X[ix.v_r], X[ix.w_r])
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
        aX, _, _, aM, aN = achieved_forces(
            pr.fins, X[ix.n_prop], X[ix.delta_s], X[ix.delta_r], y[ix.u_r], y[ix.v_r], y[ix.w_r]
        )
        return aX, aM, aN
    return ideal_observed_input(X, y, fX, fM, fN, Xc, Mc, Nc, pr, mp)


@kernel
def remus_plant_rates(X, E, dX, sig, pr: Problem) -> None:
    """REMUS 100's state rates (plants.remus100): its own propeller and fins act from their states in X."""
    cu, cv, cw = E[env.CUR_U], E[env.CUR_V], E[env.CUR_W]
    dist = (E[env.DIST_U], E[env.DIST_V], E[env.DIST_W], E[env.DIST_Q], E[env.DIST_R])
    deta, dnu, tau = remus_rates(
        pr.remus, pr.fins, (X[ix.x], X[ix.y], X[ix.z], X[ix.phi], X[ix.theta], X[ix.psi]),
        (X[ix.u_r], X[ix.v_r], X[ix.w_r], X[ix.p], X[ix.q], X[ix.r]),
        (X[ix.n_prop], X[ix.delta_s], X[ix.delta_r]), (cu, cv, cw), dist,
    )  # fmt: skip
    dX[ix.x], dX[ix.y], dX[ix.z], dX[ix.phi], dX[ix.theta], dX[ix.psi] = deta
    dX[ix.u_r], dX[ix.v_r], dX[ix.w_r], dX[ix.p], dX[ix.q], dX[ix.r] = dnu
    sig[sx.tau_u], sig[sx.tau_v], sig[sx.tau_w], sig[sx.tau_q], sig[sx.tau_r] = dist
    sig[sx.X_tau], sig[sx.Y_tau], sig[sx.Z_tau], sig[sx.K_tau], sig[sx.M_tau], sig[sx.N_tau] = tau
    sig[sx.current_u], sig[sx.current_v], sig[sx.current_w] = cu, cv, cw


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
    th, ps = X[ix.theta], X[ix.psi]
    u, v, w, q, r = X[ix.u_r], X[ix.v_r], X[ix.w_r], X[ix.q], X[ix.r]
    cu, cv, cw = E[env.CUR_U], E[env.CUR_V], E[env.CUR_W]
    tdu, tdv, tdw, tdq, tdr = E[env.DIST_U], E[env.DIST_V], E[env.DIST_W], E[env.DIST_Q], E[env.DIST_R]
    dX[ix.x], dX[ix.y], dX[ix.z], dX[ix.theta], dX[ix.psi] = kinematics(th, ps, u, v, w, q, r, cu, cv, cw)
    dX[ix.u_r], dX[ix.v_r], dX[ix.w_r], dX[ix.q], dX[ix.r] = kinetics(
        pr.plant, th, u, v, w, q, r, fX, fY, fZ, fM, fN, tdu, tdv, tdw, tdq, tdr
    )
    sig[sx.tau_u], sig[sx.tau_v], sig[sx.tau_w], sig[sx.tau_q], sig[sx.tau_r] = tdu, tdv, tdw, tdq, tdr
    sig[sx.X_tau], sig[sx.M_tau], sig[sx.N_tau], sig[sx.Y_tau], sig[sx.Z_tau] = fX, fM, fN, fY, fZ
    sig[sx.current_u], sig[sx.current_v], sig[sx.current_w] = cu, cv, cw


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


#: The pieces an ideal run takes of the closed loop's generic ones (ideal actuators, the Table 1 plant, a path
#: given by a formula, a force-level law without a LOS observer): each generic piece's own branch for it. The
#: scalar engine compiles such runs with these in place (a loop without the branches it never runs) and the
#: lanes engine, which runs only them, too: with the fin autopilot's and the LOS observer's branches in its
#: loop the lanes engine ran at half its speed (37-40 against 67-74 runs/s on the bench's batch, measured with
#: and without them in the same minutes), its loop no longer vectorised.
IDEAL_PIECES = {
    controller: force_controller,
    references: law_references,
    actuator_commands: ideal_commands,
    actuate: ideal_actuate,
    observed_input: ideal_observed_input,
    plant_rates: table1_plant_rates,
    paths.path_point: paths.formula_point,
}


@kernel
def closed_loop_stage(t, X, E, dX, sig, pr: Problem, mp: MethodParams) -> None:
    """The stage of the built-in controllers under continuous control (t is not needed)."""
    closed_loop(X, E, dX, sig, pr, mp)


@kernel
def flow_signals(X, E, sig, pr: Problem):
    """The true angle of attack and crab angle of eq. (7) into sig (for stored rows only); for a 6-DOF plant
    also its velocity over ground in the body frame."""
    if pr.plant_kind == REMUS100:
        uc, vc, wc = current_body(X[ix.phi], X[ix.theta], X[ix.psi], E[env.CUR_U], E[env.CUR_V], E[env.CUR_W])
        sig[sx.u], sig[sx.v], sig[sx.w] = X[ix.u_r] + uc, X[ix.v_r] + vc, X[ix.w_r] + wc
    else:
        uc, vc, wc = current_in_body(X[ix.theta], X[ix.psi], E[env.CUR_U], E[env.CUR_V], E[env.CUR_W])
    sig[sx.alpha], sig[sx.beta] = flow_angles(X[ix.u_r] + uc, X[ix.v_r] + vc, X[ix.w_r] + wc)


# -------------------------------------------------------------------------------- sampled control


@kernel
def has_contender_states(mp: MethodParams) -> bool:
    """Whether a method's runs carry the LOS observer's and the autopilots' states (layout: los_theta ..
    int_psi; runner.n_states)."""
    return mp.los.on != 0 or mp.control.code == AUTOPILOT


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
    resume: int = -1  # a step whose sample has been taken already (a run resumed there: auvbench.runs.stepper)


@kernel
def control_sample(n: int, X, E, sig, pr: Problem, ctx: Sampled) -> None:
    """At a control sample (every ctx.every steps), steps (1)-(4) of the module docstring: the controller's
    states take the previous period's update, the plant is measured, guidance, observer and control run on
    the measurement, and their actuator commands and state rates are held for the period."""
    if n % ctx.every != 0 or n == ctx.resume:
        return
    mp, y, rates = ctx.method, ctx.y, ctx.rates
    if n > 0:  # (1) the update of the period that ends here (the virtual target s was integrated over it)
        for j in range(ix.alpha_hat, ix.delta_hat_3 + 1):
            X[j] += ctx.T * rates[j]
        if has_contender_states(mp):
            for j in range(ix.los_theta, ix.int_psi + 1):
                X[j] += ctx.T * rates[j]
    k = n // ctx.every
    for j in range(y.shape[0]):  # (2)
        y[j] = X[j] + ctx.sensors[k, j]
        sig[sx.meas_x + j] = y[j]
    if pr.path_kind == paths.SEGMENTS:  # ALOS3D's switching circle, on the measured position
        X[ix.s] = paths.switch_segment(pr.path_prm, X[ix.s], y[ix.x], y[ix.y], y[ix.z])
    Xc, Mc, Nc, f1, f2, f3 = controller(y, X, E, rates, sig, pr, mp, ctx.T)  # (3)
    ctx.hold[0], ctx.hold[1], ctx.hold[2] = actuator_commands(Xc, Mc, Nc, y, sig, pr, mp)  # (4)
    if mp.control.code == POLICY:  # a learned network's commands instead (its guidance and target ran in (3))
        policy_commands(y, X, sig, pr, mp, ctx.hold)
        Xc, Mc, Nc = ctx.hold[0], ctx.hold[1], ctx.hold[2]
    freeze_adaptation(rates, sig, mp.guidance)
    if mp.actuators.rate_limited:  # what ideal actuators apply now: their states, or the command itself
        fX, fM, fN = X[ix.X_act], X[ix.M_act], X[ix.N_act]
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
    dX[ix.s] = ctx.rates[ix.s]
    for j in range(ix.alpha_hat, ix.delta_hat_3 + 1):
        dX[j] = 0.0
    if has_contender_states(mp):
        for j in range(ix.los_theta, ix.int_psi + 1):
            dX[j] = 0.0
    fX, fY, fZ, fM, fN = actuate(X, dX, sig, ctx.hold[0], ctx.hold[1], ctx.hold[2], pr, mp.actuators)
    plant_rates(X, E, dX, sig, pr, fX, fY, fZ, fM, fN)
    xe, ye, ze, _, _, _, _, _ = path_frame(pr, mp.frame, X[ix.x], X[ix.y], X[ix.z], X[ix.s])
    sig[sx.x_e], sig[sx.y_e], sig[sx.z_e] = xe, ye, ze  # the true errors: the metrics' (the controller saw others)
