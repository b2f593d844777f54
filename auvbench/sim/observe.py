"""What a learned controller sees at a control sample: one observation vector, computed in one place for the
Gymnasium environment (auvbench.gym) and the engine's policy controller (:func:`policy_commands`).

The 19 values (float64, SI units and radians), all measured through the scenario's sensors at the sample:
0-2 the errors x_e, y_e, z_e to the virtual target in its path frame; 3-4 the path frame's pitch and heading
less the vehicle's (wrapped); 5-6 the method's guidance angles theta_d - theta and psi_d - psi (wrapped); 7-11
u_r, v_r, w_r, q, r; 12-14 the actuator states as fractions of their limits (rpm, delta_s, delta_r; on an
ideal vehicle the applied X, M, N where the method's actuators are rate-limited, else 0); 15-18 the path's
curvature: the path frame's heading and pitch rates per metre of arc, c_u and c_f of eq. (6), at the virtual
target and about ``CURVATURE_AHEAD`` metres of arc ahead of it (the path, not the vehicle: no sensor error).

A network's input is the observation divided by ``OBS_SCALE`` (errors of 10 m, angles of 1 rad, speeds of
2 m/s, rates of 0.5 rad/s, curvatures of 0.2 rad/m, about the 5.1-m radius of eq. (37)'s tightest bend, and the
actuator fractions themselves are 1), so that every input is of order one or less.
"""

from __future__ import annotations

from auvbench.core.angles import wrap
from auvbench.core.jit import kernel
from auvbench.core.layout import ix, sx
from auvbench.model.actuators import FINS
from auvbench.model.control.policy import mlp
from auvbench.model.paths import frame_rates, path_point
from auvbench.sim.stages import path_frame

N_OBS = 19
OBS_SCALE = (10.0, 10.0, 10.0, 1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 0.5, 0.5, 1.0, 1.0, 1.0, 0.2, 0.2, 0.2, 0.2)
CURVATURE_AHEAD = 10.0  # m of arc: where the second curvature is taken


@kernel
def observation(y, X, sig, pr, frame: int, scale, out) -> None:
    """The observation (module docstring) into ``out``, from the measured plant state y (its first 10 entries),
    the augmented state X (the virtual target s, the actuator states), the controller's signals sig (its
    guidance angles) and the command limits ``scale``."""
    xe, ye, ze, theta_f, psi_f, c_f, c_u, speed = path_frame(pr, frame, y[ix.x], y[ix.y], y[ix.z], X[ix.s])
    th, ps = y[ix.theta], y[ix.psi]
    out[0], out[1], out[2] = xe, ye, ze
    out[3], out[4] = wrap(theta_f - th), wrap(psi_f - ps)
    out[5], out[6] = wrap(sig[sx.theta_d] - th), wrap(sig[sx.psi_d] - ps)
    out[7], out[8], out[9], out[10], out[11] = y[ix.u_r], y[ix.v_r], y[ix.w_r], y[ix.q], y[ix.r]
    if pr.actuation == FINS:
        out[12], out[13], out[14] = X[ix.n_prop] / scale[0], X[ix.delta_s] / scale[1], X[ix.delta_r] / scale[2]
    else:
        out[12], out[13], out[14] = X[ix.X_act] / scale[0], X[ix.M_act] / scale[1], X[ix.N_act] / scale[2]
    _, _, _, x1, y1, z1, x2, y2, z2 = path_point(pr.path_kind, pr.path_prm, X[ix.s] + CURVATURE_AHEAD / speed)
    cf_ahead, cu_ahead, _ = frame_rates(x1, y1, z1, x2, y2, z2)
    out[15], out[16], out[17], out[18] = c_u, c_f, cu_ahead, cf_ahead


@kernel
def policy_commands(y, X, sig, pr, mp, hold) -> None:
    """The policy's commands (rpm, delta_s, delta_r, or X, M, N) into ``hold``: its network on the scaled
    observation, times the command limits; with the actuator signals a run records of commands."""
    p = mp.policy
    obs = p.work  # its first N_OBS entries (auvbench.model.control.policy.work_array)
    observation(y, X, sig, pr, mp.frame, p.scale, obs)
    for j in range(N_OBS):
        obs[j] = obs[j] / OBS_SCALE[j]
    mlp(p, obs, hold)
    for i in range(3):
        hold[i] = hold[i] * p.scale[i]
    if pr.actuation == FINS:
        sig[sx.n_cmd], sig[sx.delta_s_cmd], sig[sx.delta_r_cmd] = hold[0], hold[1], hold[2]
    else:
        sig[sx.X_cmd], sig[sx.M_cmd], sig[sx.N_cmd] = hold[0], hold[1], hold[2]
    sig[sx.sat_prop] = sig[sx.sat_stern] = sig[sx.sat_rudder] = 0.0  # within the limits by construction
