"""Path-following metrics of SPEC §8: MAE and RMSE of the errors, peak inputs, and the failure record.

The engine accumulates sums at every integration step (so the metrics never depend on how densely the
trajectory is stored); :func:`from_accumulators` turns them into the flat record of metrics.json. The array
functions :func:`mae` and :func:`rmse` are the same definitions for stored signals.
"""

from __future__ import annotations

import math

import numpy as np

#: Keys of metrics.json that carry numbers (None when the run failed), in a stable order.
METRIC_KEYS = (
    "x_e_mae", "x_e_rmse", "y_e_mae", "y_e_rmse", "z_e_mae", "z_e_rmse", "peak_X", "peak_M", "peak_N",
)  # fmt: skip


def mae(e) -> float:
    """Mean absolute error, mean |e| (SPEC §8)."""
    e = np.asarray(e, dtype=float)
    return float(np.mean(np.abs(e)))


def rmse(e) -> float:
    """Root-mean-square error, sqrt(mean e^2) (SPEC §8), scaled by max |e| so tiny errors do not underflow."""
    e = np.asarray(e, dtype=float)
    peak = float(np.max(np.abs(e)))
    if peak == 0.0 or not math.isfinite(peak):
        return peak
    return peak * float(np.sqrt(np.mean((e / peak) ** 2)))


def from_accumulators(acc) -> dict[str, float]:
    """MAE, RMSE and peaks from the engine's accumulators (see engine.ACC for their order)."""
    n = acc[0]
    out = {}
    for i, name in enumerate(("x_e", "y_e", "z_e")):
        out[f"{name}_mae"] = float(acc[1 + 2 * i] / n)
        out[f"{name}_rmse"] = math.sqrt(float(acc[2 + 2 * i] / n))
    out["peak_X"], out["peak_M"], out["peak_N"] = float(acc[7]), float(acc[8]), float(acc[9])
    return out


def relative_deviation(ours: float, paper: float) -> float:
    """(ours - paper) / paper: the deviation printed beside the paper's values."""
    return (ours - paper) / paper
