"""The controllers' 5-DOF model (Table 1's form, :mod:`auvbench.model.vehicle`) of a 6-DOF REMUS hull, by one rule.

The paper's controllers are designed on eqs (3)-(4); on REMUS they get the Table 1 entries that best describe
the 6-DOF model near straight, level flight at the design speed u_d:

- m, L, z_g and G = W as they are; I_yy, I_zz the pitch and yaw inertias about the origin;
- added masses X_udot = -A_11, Y_vdot = -A_22, Z_wdot = -A_33, M_qdot = -A_55, N_rdot = -A_66;
- linear damping from D at u_d: X_u = -D_11 exp(-f u_d), Y_v = -D_22 exp(-f u_d) (the fade), Z_w = -D_33 -
  1/2 rho S C_Lalpha u_d (the hull's lift in heave, 1/2 rho U^2 S C_Lalpha alpha with alpha ~ w/u, is
  linear in w at speed u_d), M_q = -D_55, N_r = -D_66;
- quadratic damping: X_uu = -1/2 rho S C_D0 (hull drag at zero incidence), Y_vv and N_rr the cross-flow
  strips' sums at r = 0 and at v = 0; Z_ww = M_qq = 0 (the 6-DOF model has no such terms).
"""

from __future__ import annotations

import math

from auvbench.model.plants.remus100 import Remus


def nominal_table1(rm: Remus, u_d: float) -> dict[str, float]:
    """The 21 Table 1 entries of the controllers' model of ``rm`` at the design speed ``u_d`` [m/s]."""
    fade = math.exp(-rm.fade * u_d)
    dx = rm.L / rm.strips
    xs = [-rm.L / 2.0 + i * dx for i in range(rm.strips + 1)]
    k = 0.5 * rm.rho * rm.diam * rm.cd_2d * dx
    return {
        "m": rm.m,
        "L": rm.L,
        "z_g": rm.z_g,
        "G": rm.W,
        "X_u": -rm.D_1 * fade,
        "Y_v": -rm.D_2 * fade,
        "Z_w": -rm.D_3 - 0.5 * rm.rho * rm.S * rm.CL_alpha * u_d,
        "M_q": -rm.D_5,
        "N_r": -rm.D_6,
        "X_udot": -rm.A_1,
        "Y_vdot": -rm.A_2,
        "Z_wdot": -rm.A_3,
        "M_qdot": -rm.A_5,
        "N_rdot": -rm.A_6,
        "X_uu": -0.5 * rm.rho * rm.S * rm.CD_0,
        "Y_vv": -k * len(xs),
        "Z_ww": 0.0,
        "M_qq": 0.0,
        "N_rr": -k * sum(x * x * abs(x) for x in xs),
        "I_yy": rm.I_y,
        "I_zz": rm.I_z,
    }
