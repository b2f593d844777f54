"""The navigation solution the controllers see: the true state plus sensor errors, at every control sample.

Each group of measured values has white noise (sigma), a constant bias, and optionally a first-order
Gauss-Markov drift (sigma, tau: the stationary standard deviation and correlation time, started at 0 — an
INS aligned at the start drifts from there):

=========  ===============================  ======================================================
group      values                           a sensor of that class
=========  ===============================  ======================================================
position   x, y (m)                         DVL-aided INS: slow drift of ~0.1-1 % of the distance
depth      z (m)                            pressure sensor: centimetres
pitch      theta (rad)                      INS / AHRS
yaw        psi (rad)                        INS / AHRS heading
rates      q, r (rad/s)                     gyros
velocity   u_r, v_r, w_r (m/s)              DVL (water track), millimetres to centimetres per second
=========  ===============================  ======================================================

Every error is drawn before the run from ``default_rng([seed, run, SALT])`` in a fixed order, so a run's
measurements depend only on the scenario's seed and the run index: not on the executor or --jobs.
"""

from __future__ import annotations

import math

import numpy as np

from auvbench.core.layout import PLANT_STATES, ix

GROUPS = {
    "position": (ix.x, ix.y),
    "depth": (ix.z,),
    "pitch": (ix.theta,),
    "yaw": (ix.psi,),
    "rates": (ix.q, ix.r),
    "velocity": (ix.u_r, ix.v_r, ix.w_r),
}
SALT = 0x5E45  # keeps the sensors' random stream apart from a study's draws of the same (seed, run)
N_MEASURED = len(PLANT_STATES)


def offsets(groups: dict[str, dict], n_samples: int, period: float, seed: int, run: int = 0) -> np.ndarray:
    """The (n_samples, 10) errors added to the true plant state at each control sample (layout order)."""
    rng = np.random.default_rng([seed, run, SALT])
    white = rng.standard_normal((n_samples, N_MEASURED))
    innovations = rng.standard_normal((n_samples, N_MEASURED))
    out = np.zeros((n_samples, N_MEASURED))
    for name, idx in GROUPS.items():
        spec = groups.get(name)
        if not spec:
            continue
        cols = list(idx)
        out[:, cols] += spec.get("bias", 0.0) + spec.get("sigma", 0.0) * white[:, cols]
        drift = spec.get("drift")
        if drift:
            phi = math.exp(-period / drift["tau"])
            scale = drift["sigma"] * math.sqrt(1.0 - phi * phi)
            d = np.zeros(len(cols))
            for k in range(n_samples):
                out[k, cols] += d
                d = phi * d + scale * innovations[k, cols]
    return out
