"""Actuators: what turns a controller's command into the forces and moments the plant receives.

This module is the registry of the actuation kinds a scenario chooses (``actuators:``):

- ``ideal`` (the default): the commanded X_tau, M_tau, N_tau, with a method's thrust_limits and thrust_rates
  (:mod:`.forces`);
- ``vehicle``: the propeller, stern planes and rudder the vehicle file declares (:mod:`.fins`): an allocation
  turns the command into rpm and deflections, whose servo and rpm dynamics are states of their own.

A new kind is one file with its maps and one entry here (its code in ACTUATIONS, its branch in the engine's
``actuate``).
"""

from __future__ import annotations

import math
from typing import Any

from auvbench.model.actuators.fins import FinsModel
from auvbench.model.registry import ACTUATIONS, FINS, IDEAL

__all__ = ["ACTUATIONS", "FINS", "IDEAL"]


#: Density of sea water (kg/m^3), as in Fossen's REMUS 100 model.
RHO = 1026.0
#: The allocation inverts the fin maps at no less than this relative speed (m/s): below it fins give little.
U_MIN = 0.3

#: The placeholder of a run with ideal actuators (the engine's Problem always carries the record): no fin
#: area and no propeller, harmless values elsewhere (x < 0 as a fin's position must be).
NO_FINS = FinsModel(**dict.fromkeys(FinsModel._fields, 0.0))._replace(
    rho=RHO, diameter=1.0, kt_0=1.0, kt_max=1.0, kq_0=1.0, kq_max=1.0, j_max=1.0,
    t_prop=1.0, t_s=1.0, t_r=1.0, x_s=-1.0, x_r=-1.0, stall_s=math.inf, stall_r=math.inf, u_min=U_MIN,
)  # fmt: skip


def fins_model(spec: dict[str, Any], scale: float = 1.0) -> FinsModel:
    """The engine record of a vehicle file's resolved `actuators:` section; ``scale`` multiplies the fin areas
    (the authority: the `actuators.scale` a sweep may vary)."""
    p, s, r = spec["propeller"], spec["stern_planes"], spec["rudder"]

    def stall(fin):
        return math.inf if fin.get("stall_deg") is None else math.radians(fin["stall_deg"])

    def rate(fin):
        return math.inf if fin.get("rate_deg_s") is None else math.radians(fin["rate_deg_s"])

    area = scale * spec.get("scale", 1.0)
    return FinsModel(
        rho=RHO,
        diameter=p["diameter"],
        kt_0=p["kt_0"],
        kt_max=p["kt_max"],
        kq_0=p["kq_0"],
        kq_max=p["kq_max"],
        j_max=p["j_max"],
        wake=p["wake_fraction"],
        thrust_deduction=p["thrust_deduction"],
        max_rpm=p["max_rpm"],
        t_prop=p["time_constant"],
        area_s=area * s["area"],
        lift_s=s["lift_slope"],
        x_s=s["x"],
        max_s=math.radians(s["max_deg"]),
        rate_s=rate(s),
        t_s=s["time_constant"],
        stall_s=stall(s),
        area_r=area * r["area"],
        lift_r=r["lift_slope"],
        x_r=r["x"],
        max_r=math.radians(r["max_deg"]),
        rate_r=rate(r),
        t_r=r["time_constant"],
        stall_r=stall(r),
        u_min=U_MIN,
        side=1.0,
    )
