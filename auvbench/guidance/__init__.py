"""Guidance laws: desired pitch and yaw from the path errors (eqs 11, 12, 16; LOS and ILOS of SPEC §3).

Each law is a set of plain-float functions; the engine dispatches on the codes below, which the method
registry (:mod:`auvbench.methods`) maps from the names used in method files.
"""

NONE = 0  # theta_d = theta_f, psi_d = psi_f (open-loop runs: errors are still reported)
LOS = 1
ILOS = 2
ALOS = 3
