"""The guidance-side pieces of the closed loop (:mod:`auvbench.sim.closed_loop`): the path frame and errors,
the guidance law, the optional LOS observer between them and control, and MSS's fin autopilots."""

from __future__ import annotations

from auvbench.core.jit import kernel
from auvbench.core.layout import ix, sx
from auvbench.model.actuators.forces import saturate
from auvbench.model.control.autopilot import ismc_heading, pid_pitch
from auvbench.model.control.kinematic import relative_speed, virtual_target_speed
from auvbench.model.guidance import guide
from auvbench.model.guidance.los_observer import los_observer
from auvbench.model.paths import frame_angles, frame_axes, frame_rates, path_point, position_error
from auvbench.model.registry import LosParams


@kernel
def path_frame(pr, frame: int, x: float, y: float, z: float, s: float):
    """The virtual target's frame and the errors to it, eqs (5)-(8): (x_e, y_e, z_e, theta_f, psi_f, c_f, c_u,
    |p'(s)|)."""
    px, py, pz, x1, y1, z1, x2, y2, z2 = path_point(pr.path_kind, pr.path_prm, s)
    theta_f, psi_f = frame_angles(x1, y1, z1)
    c_f, c_u, speed = frame_rates(x1, y1, z1, x2, y2, z2)
    ct_f, st_f, cp_f, sp_f = frame_axes(x1, y1, z1)
    xe, ye, ze = position_error(frame, ct_f, st_f, cp_f, sp_f, x - px, y - py, z - pz)
    return xe, ye, ze, theta_f, psi_f, c_f, c_u, speed


@kernel
def guidance_stage(y, X, dX, pr, mp):
    """The path frame at the virtual target and the guidance law on the measured state y: writes the law's
    state rates into dX; returns (x_e, y_e, z_e, theta_f, psi_f, |p'|, theta_d, psi_d, theta_e, psi_e, Delta_theta,
    Delta_psi)."""
    xe, ye, ze, theta_f, psi_f, c_f, c_u, speed = path_frame(pr, mp.frame, y[ix.x], y[ix.y], y[ix.z], X[ix.s])
    theta_d, psi_d, theta_e, psi_e, d_theta, d_psi, a_dot, b_dot, yi_dot, zi_dot = guide(
        mp.guidance,
        y[ix.theta],
        y[ix.psi],
        theta_f,
        psi_f,
        c_f,
        c_u,
        pr.cf_max,
        pr.cu_max,
        ye,
        ze,
        X[ix.alpha_hat],
        X[ix.beta_hat],
        X[ix.y_i],
        X[ix.z_i],
    )
    dX[ix.alpha_hat], dX[ix.beta_hat], dX[ix.y_i], dX[ix.z_i] = a_dot, b_dot, yi_dot, zi_dot
    return xe, ye, ze, theta_f, psi_f, speed, theta_d, psi_d, theta_e, psi_e, d_theta, d_psi


@kernel
def los_stage(X, dX, theta_cmd: float, psi_cmd: float, lp: LosParams, T: float):
    """MSS's LOS observer on the guidance law's angles: its state rates into dX; returns the references
    (theta_d, psi_d) and their rates (q_ref, r_ref) (auvbench.model.guidance.los_observer)."""
    dX[ix.los_theta], dX[ix.los_q], q_ref = los_observer(X[ix.los_theta], X[ix.los_q], theta_cmd, lp.K_f, T, lp.mss)
    dX[ix.los_psi], dX[ix.los_r], r_ref = los_observer(X[ix.los_psi], X[ix.los_r], psi_cmd, lp.K_f, T, lp.mss)
    return X[ix.los_theta], X[ix.los_psi], q_ref, r_ref


@kernel
def autopilot_controller(y, X, E, dX, sig, pr, mp, T: float):
    """Guidance (through the LOS observer if the method has one) and MSS's fin autopilots on the measured state
    y: returns the rpm, stern-plane and rudder commands (and zeros for the observer's model terms); writes the
    autopilots' and the virtual target's rates into dX and the signals into sig (auvbench.model.control.autopilot)."""
    cp = mp.control
    xe, ye, ze, theta_f, psi_f, speed, theta_d, psi_d, theta_e, psi_e, d_theta, d_psi = guidance_stage(y, X, dX, pr, mp)
    q_d = r_d = 0.0  # without the observer: no rate reference
    if mp.los.on:
        theta_d, psi_d, q_d, r_d = los_stage(X, dX, theta_d, psi_d, mp.los, T)
    r_d = saturate(r_d, cp.ap_r_max)
    U_r = relative_speed(y[ix.u_r], y[ix.v_r], y[ix.w_r])
    u_F = virtual_target_speed(cp.k_b, cp.k_1, U_r, psi_e, theta_e, xe)
    delta_r, e_psi = ismc_heading(
        y[ix.psi], y[ix.r], psi_d, r_d, 0.0, X[ix.int_psi], cp.ap_K_d, cp.ap_K_sigma, cp.ap_lambda, cp.ap_phi_b,
        cp.ap_K, cp.ap_T,
    )  # fmt: skip
    delta_s, e_theta = pid_pitch(y[ix.theta], y[ix.q], theta_d, X[ix.int_theta], cp.ap_kp, cp.ap_kd, cp.ap_ki)
    dX[ix.s] = u_F / speed
    dX[ix.int_psi], dX[ix.int_theta] = e_psi, e_theta
    for j in range(ix.xi_theta, ix.delta_hat_3 + 1):  # no command filters, NDO or adaptive bounds
        dX[j] = 0.0
    sig[sx.sat_prop] = sig[sx.sat_stern] = sig[sx.sat_rudder] = 0.0  # the actuators' own limits set these
    sig[sx.x_e], sig[sx.y_e], sig[sx.z_e] = xe, ye, ze
    sig[sx.theta_f], sig[sx.psi_f], sig[sx.theta_d], sig[sx.psi_d] = theta_f, psi_f, theta_d, psi_d
    sig[sx.theta_e], sig[sx.psi_e], sig[sx.delta_theta], sig[sx.delta_psi] = theta_e, psi_e, d_theta, d_psi
    sig[sx.U_r], sig[sx.u_F], sig[sx.q_d], sig[sx.r_d] = U_r, u_F, q_d, r_d
    sig[sx.theta_d_dot] = sig[sx.psi_d_dot] = sig[sx.q_d_dot] = sig[sx.r_d_dot] = 0.0
    sig[sx.tau_hat_u] = sig[sx.tau_hat_q] = sig[sx.tau_hat_r] = 0.0
    sig[sx.X_cmd], sig[sx.M_cmd], sig[sx.N_cmd] = cp.ap_rpm, delta_s, delta_r
    return cp.ap_rpm, delta_s, delta_r, 0.0, 0.0, 0.0


@kernel
def references(X, dX, theta_d: float, psi_d: float, mp, T: float):
    """The angles the kinematic control tracks: the guidance law's, or with a LOS observer its estimates (their
    rates are not used here; the ideal pieces take :func:`law_references`)."""
    if mp.los.on:
        theta_d, psi_d, _, _ = los_stage(X, dX, theta_d, psi_d, mp.los, T)
    return theta_d, psi_d


@kernel
def law_references(X, dX, theta_d: float, psi_d: float, mp, T: float):
    """:func:`references` of a method without a LOS observer: the law's angles."""
    return theta_d, psi_d
