"""Path-following metrics of docs/model.md §8: MAE and RMSE of the errors, peak inputs, and their accumulators.

The engine accumulates sums at every integration step (so the metrics never depend on how densely the
trajectory is stored) into the slots named by :data:`ACC`; :func:`from_accumulators` turns them into the
flat record of metrics.json. The array functions :func:`mae` and :func:`rmse` are the same definitions for
stored signals.
"""

from __future__ import annotations

import math

import numpy as np

#: Keys of metrics.json that carry numbers (None when the run failed), in a stable order.
METRIC_KEYS = tuple("x_e_mae x_e_rmse y_e_mae y_e_rmse z_e_mae z_e_rmse peak_X peak_M peak_N".split())

#: Accumulator slots (engine.accumulate fills them at every step inside the window): the sample count,
#: the sums of |e| and e^2 of x_e, y_e, z_e, and the running peaks of |X_tau|, |M_tau|, |N_tau|.
ACC = tuple(
    "n x_e_abs x_e_sq y_e_abs y_e_sq z_e_abs z_e_sq peak_X peak_M peak_N "
    "sat_prop sat_stern sat_rudder travel_stern travel_rudder abs_stern abs_rudder "
    "out_0.5 out_0.2 out_0.1".split()
)
N_ACC = len(ACC)
A_N = ACC.index("n")
A_XE_ABS = ACC.index("x_e_abs")
A_XE_SQ = ACC.index("x_e_sq")
A_YE_ABS = ACC.index("y_e_abs")
A_YE_SQ = ACC.index("y_e_sq")
A_ZE_ABS = ACC.index("z_e_abs")
A_ZE_SQ = ACC.index("z_e_sq")
A_PEAK_X = ACC.index("peak_X")
A_PEAK_M = ACC.index("peak_M")
A_PEAK_N = ACC.index("peak_N")
A_SAT_PROP = ACC.index("sat_prop")  # the vehicle's actuators: steps at a limit, fin travel, sum of |delta|
A_SAT_STERN = ACC.index("sat_stern")
A_SAT_RUDDER = ACC.index("sat_rudder")
A_TRAVEL_STERN = ACC.index("travel_stern")
A_TRAVEL_RUDDER = ACC.index("travel_rudder")
A_ABS_STERN = ACC.index("abs_stern")
A_ABS_RUDDER = ACC.index("abs_rudder")

#: Fixed targets (COCO-style): the path error eps, m, that a run must enter and then stay within, both
#: |y_e| <= eps and |z_e| <= eps. The accumulator out_<eps> holds 1 + the last step at which a run was
#: outside (0: never), over every step from t = 0, the metrics window aside.
TARGETS = (0.5, 0.2, 0.1)
A_OUT = tuple(ACC.index(f"out_{eps:g}") for eps in TARGETS)
#: The keys of the fixed-target times: s from t = 0 until the run is within the target for good.
TARGET_KEYS = tuple(f"t_within_{eps:g}" for eps in TARGETS)

#: Metrics of runs with the vehicle's actuators: the share of steps at which each actuator's command hit its
#: limit, the fin travel (integral of |delta'| dt, rad) and the mean |delta| (rad).
ACTUATOR_METRIC_KEYS = tuple(
    "sat_prop sat_stern sat_rudder travel_stern travel_rudder mean_abs_stern mean_abs_rudder".split()
)


def mae(e) -> float:
    """Mean absolute error, mean |e| (docs/model.md §8)."""
    e = np.asarray(e, dtype=float)
    return float(np.mean(np.abs(e)))


def rmse(e) -> float:
    """Root-mean-square error, sqrt(mean e^2) (docs/model.md §8), scaled by max |e| so tiny errors do not underflow."""
    e = np.asarray(e, dtype=float)
    peak = float(np.max(np.abs(e)))
    if peak == 0.0 or not math.isfinite(peak):
        return peak
    return peak * float(np.sqrt(np.mean((e / peak) ** 2)))


def from_accumulators(acc) -> dict[str, float]:
    """MAE, RMSE and peaks from the engine's accumulators (slots named by ACC)."""
    n = acc[A_N]
    out = {}
    for name, a_abs, a_sq in (("x_e", A_XE_ABS, A_XE_SQ), ("y_e", A_YE_ABS, A_YE_SQ), ("z_e", A_ZE_ABS, A_ZE_SQ)):
        out[f"{name}_mae"] = float(acc[a_abs] / n)
        out[f"{name}_rmse"] = math.sqrt(float(acc[a_sq] / n))
    out["peak_X"], out["peak_M"], out["peak_N"] = float(acc[A_PEAK_X]), float(acc[A_PEAK_M]), float(acc[A_PEAK_N])
    return out


def actuator_metrics(acc, dt: float) -> dict[str, float]:
    """ACTUATOR_METRIC_KEYS from the accumulators (slots named by ACC); dt converts the travel sums."""
    n = acc[A_N]
    return {
        "sat_prop": float(acc[A_SAT_PROP] / n),
        "sat_stern": float(acc[A_SAT_STERN] / n),
        "sat_rudder": float(acc[A_SAT_RUDDER] / n),
        "travel_stern": float(acc[A_TRAVEL_STERN] * dt),
        "travel_rudder": float(acc[A_TRAVEL_RUDDER] * dt),
        "mean_abs_stern": float(acc[A_ABS_STERN] / n),
        "mean_abs_rudder": float(acc[A_ABS_RUDDER] / n),
    }


def target_times(acc, dt: float, n_steps: int, failed: bool) -> dict[str, float]:
    """TARGET_KEYS: the time after which the run stays within each target to its end (0 if never outside;
    inf if outside at its last step, or failed); the accumulator counts steps, so the time is that count x dt."""
    out = {}
    for key, slot in zip(TARGET_KEYS, A_OUT, strict=True):
        steps = acc[slot]
        out[key] = math.inf if failed or steps > n_steps else float(steps * dt)
    return out


def relative_deviation(ours: float, paper: float) -> float:
    """(ours - paper) / paper: the deviation printed beside the paper's values."""
    return (ours - paper) / paper
