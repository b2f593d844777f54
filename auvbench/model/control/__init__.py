"""Controllers: kinematic (eq. 15) and dynamic (eqs 20-35) backstepping, the NDO, and input schedules.

This module is the registry of the controllers. :data:`CONTROLLERS` names each one with its engine code,
the parameters a method file may give it (with SPEC §6's defaults) and a description;
:func:`control_params` turns a method's resolved parameters into the engine's record, and
:func:`dynamic_inputs` evaluates the law a record names. A new controller is one file with its equations
and one entry here: its spec, its gains in :class:`ControlParams` and :func:`control_params`, and its
branch in :func:`dynamic_inputs`.
"""

from __future__ import annotations

from typing import NamedTuple

from auvbench.core.jit import kernel
from auvbench.model.control.dynamic import SGN_SIGN, SGN_TANH, SGN_VARIANTS, backstepping_input, smooth_sign
from auvbench.model.registry import BACKSTEPPING, BACKSTEPPING_DEFAULTS, CONTROLLERS, SCHEDULE, Controller

__all__ = [
    "BACKSTEPPING",
    "BACKSTEPPING_DEFAULTS",
    "CONTROLLERS",
    "SCHEDULE",
    "SGN_SIGN",
    "SGN_TANH",
    "SGN_VARIANTS",
    "Controller",
]


class ControlParams(NamedTuple):
    """What the engine needs of a controller, as codes and floats (SI units)."""

    code: int
    observer: bool
    sgn: int
    k_b: float
    k_1: float
    k_theta: float
    k_psi: float
    k_u: float
    k_q: float
    k_r: float
    h_1: float
    h_2: float
    h_3: float
    k_delta_1: float
    k_delta_2: float
    k_delta_3: float
    epsilon: float
    T_f: float
    u_d: float


def control_params(name: str, params: dict, sgn: str) -> ControlParams:
    """The engine record of a controller from its resolved method-file parameters and the `sgn` variant."""
    c = {k: (v if isinstance(v, bool) else float(v)) for k, v in params.items() if isinstance(v, (int, float))}
    return ControlParams(
        code=CONTROLLERS[name].code,
        observer=bool(c.get("observer", False)),
        sgn=SGN_VARIANTS[sgn],
        k_b=c.get("k_b", 1.0),
        k_1=c.get("k_1", 1.0),
        k_theta=c.get("k_theta", 0.0),
        k_psi=c.get("k_psi", 0.0),
        k_u=c.get("k_u", 0.0),
        k_q=c.get("k_q", 0.0),
        k_r=c.get("k_r", 0.0),
        h_1=c.get("h_1", 0.0),
        h_2=c.get("h_2", 0.0),
        h_3=c.get("h_3", 0.0),
        k_delta_1=c.get("k_delta_1", 0.0),
        k_delta_2=c.get("k_delta_2", 0.0),
        k_delta_3=c.get("k_delta_3", 0.0),
        epsilon=c.get("epsilon", 0.05),
        T_f=c["T_f"],
        u_d=c.get("u_d", 0.0),
    )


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
