"""A method = guidance law + controller + gains + variants; the registries that turn names into engine codes.

The four methods of the paper are bundled as method files (``scenarios/methods/*.yaml``); this module turns
any validated :class:`auvbench.config.Method` into the plain :class:`MethodParams` record the engine reads.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from auvbench import control, guidance
from auvbench.config import Method
from auvbench.paths import FRAMES
from auvbench.vehicle import Vehicle

#: Guidance names of method files -> engine codes (SPEC §3).
GUIDANCE_CODES = {"none": guidance.NONE, "los": guidance.LOS, "ilos": guidance.ILOS, "alos": guidance.ALOS}
#: Controller names of method files -> engine codes (SPEC §4-5, and the open-loop plant check).
CONTROLLER_CODES = {
    "backstepping": control.BACKSTEPPING,
    "open-loop": control.OPEN_LOOP,
    "python": control.OPEN_LOOP,
}  # a python law's inputs enter like an open-loop schedule's

#: The four methods of the paper, in the order of its tables (Method I, II, III, proposed).
PAPER_METHODS = ("alos-bs", "los-ndobs", "ilos-ndobs", "ndo-absc")
PAPER_NUMERALS = {"alos-bs": "I", "los-ndobs": "II", "ilos-ndobs": "III", "ndo-absc": "IV"}
PAPER_LABELS = {"alos-bs": "I ALOS+BS", "los-ndobs": "II LOS+NDOBS", "ilos-ndobs": "III ILOS+NDOBS",
                "ndo-absc": "IV NDO-ABSC"}  # fmt: skip


class MethodParams(NamedTuple):
    """Everything the engine needs of a method, as codes and floats (units SI, angles rad)."""

    guidance: int
    controller: int
    observer: bool
    frame: int
    sgn: int
    l: float  # ALOS look-ahead unit of eq. (12): the vehicle length L
    k_alpha: float
    k_beta: float
    k_ct: float
    k_cu: float
    alos_bound: float  # projection bound of the ALOS estimates [rad]; inf = eq. (16) as printed
    delta: float  # LOS/ILOS constant look-ahead [m]
    sigma_y: float
    sigma_z: float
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
    X_max: float  # symmetric thrust limits; inf = none
    M_max: float
    N_max: float
    rate_limited: bool  # whether thrust_rates are set (then the actuator states carry the applied inputs)
    X_rate: float  # N/s, N m/s; inf = none
    M_rate: float
    N_rate: float
    act_T: float  # s, time constant of a rate-limited actuator


def method_params(method: Method, vehicle: Vehicle) -> MethodParams:
    """The engine record of a validated method; look-ahead distances are scaled by the vehicle length."""
    g = {k: float(v) for k, v in method.guidance_params.items() if v is not None}
    c = {k: (v if isinstance(v, bool) else float(v)) for k, v in method.controller_params.items()
         if isinstance(v, (int, float))}  # fmt: skip

    def lim(key: str) -> float:
        v = method.thrust_limits[key]
        return math.inf if v is None else float(v)

    def rate(key: str) -> float:
        v = method.thrust_rates[key]
        return math.inf if v is None else float(v)

    return MethodParams(
        guidance=GUIDANCE_CODES[method.guidance],
        controller=CONTROLLER_CODES[method.controller],
        observer=bool(c.get("observer", False)),
        frame=FRAMES[method.frame],
        sgn=control.SGN_VARIANTS[method.sgn],
        l=vehicle.L,
        k_alpha=g.get("k_alpha", 0.0), k_beta=g.get("k_beta", 0.0),
        k_ct=g.get("k_ct", 0.0), k_cu=g.get("k_cu", 0.0),
        alos_bound=g.get("projection", math.inf),  # None (off) was dropped above
        delta=g.get("lookahead", 2.5) * vehicle.L,
        sigma_y=g.get("sigma_y", 0.0), sigma_z=g.get("sigma_z", 0.0),
        k_b=c.get("k_b", 1.0), k_1=c.get("k_1", 1.0),
        k_theta=c.get("k_theta", 0.0), k_psi=c.get("k_psi", 0.0),
        k_u=c.get("k_u", 0.0), k_q=c.get("k_q", 0.0), k_r=c.get("k_r", 0.0),
        h_1=c.get("h_1", 0.0), h_2=c.get("h_2", 0.0), h_3=c.get("h_3", 0.0),
        k_delta_1=c.get("k_delta_1", 0.0), k_delta_2=c.get("k_delta_2", 0.0), k_delta_3=c.get("k_delta_3", 0.0),
        epsilon=c.get("epsilon", 0.05), T_f=c["T_f"], u_d=c.get("u_d", 0.0),
        X_max=lim("X"), M_max=lim("M"), N_max=lim("N"),
        rate_limited=any(v is not None for v in method.thrust_rates.values()),
        X_rate=rate("X"), M_rate=rate("M"), N_rate=rate("N"), act_T=float(method.actuator_time_constant),
    )  # fmt: skip
