"""Controllers: kinematic (eq. 15) and dynamic (eqs 20-35) backstepping, the NDO, and input schedules.

The controllers are declared in :mod:`auvbench.model.registry` (:data:`CONTROLLERS`: each one's engine code
and its parameters, a pydantic model with docs/model.md §6's defaults, from which the engine record
:data:`ControlParams` is generated); :func:`dynamic_inputs` evaluates the law a record names. A new
controller is one file with its equations, its class and entry in the registry, and its branch in
:func:`dynamic_inputs`.
"""

from __future__ import annotations

from auvbench.core.jit import kernel
from auvbench.model.control.dynamic import backstepping_input, smooth_sign
from auvbench.model.registry import (
    AUTOPILOT,
    BACKSTEPPING,
    BACKSTEPPING_DEFAULTS,
    CONTROLLERS,
    SCHEDULE,
    SGN_SIGN,
    SGN_TANH,
    SGN_VARIANTS,
    Controller,
    ControlParams,
    control_record,
)

__all__ = [
    "AUTOPILOT",
    "BACKSTEPPING",
    "BACKSTEPPING_DEFAULTS",
    "CONTROLLERS",
    "SCHEDULE",
    "SGN_SIGN",
    "SGN_TANH",
    "SGN_VARIANTS",
    "ControlParams",
    "Controller",
    "control_record",
]


@kernel
def dynamic_inputs(
    cp: ControlParams, md, f1, f2, f3, dh1, dh2, dh3, u_e, q_e, r_e, thu, thq, thr, qdd, rdd, sX, sM, sN
):
    """The inputs (X_tau, M_tau, N_tau) of the controller ``cp.code``, before any saturation.

    Backstepping applies eqs (24), (29), (34) on the nominal model ``md`` with the adaptive bounds dh*, the
    disturbance estimates th* and the filtered rates of q_d, r_d; a schedule passes (sX, sM, sN) through.
    """
    if cp.code == BACKSTEPPING:
        Xt = backstepping_input(md.m1, f1, dh1, smooth_sign(u_e, cp.sgn, cp.epsilon), thu, 0.0, cp.k_u, u_e)
        Mt = backstepping_input(md.m4, f2, dh2, smooth_sign(q_e, cp.sgn, cp.epsilon), thq, qdd, cp.k_q, q_e)
        Nt = backstepping_input(md.m5, f3, dh3, smooth_sign(r_e, cp.sgn, cp.epsilon), thr, rdd, cp.k_r, r_e)
        return Xt, Mt, Nt
    return sX, sM, sN
