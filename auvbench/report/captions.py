"""Captions that state what a figure shows, not only what it is: each from the numbers the figure draws.

A case figure's caption names the extremes of the quantity it shows (the runs' metrics, or an RMS or peak
of the plotted signal after the start-up transient the figures draw apart, from the stored trajectories) and
the runs that failed; a study's box plot its medians and failure rates (its summary.csv); a sweep's figure the
medians at its two ends; a suite's figures their leaders (its scoreboard.json).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from auvbench.config.labels import short_label
from auvbench.model.paper import ordered
from auvbench.report.figures.style import T_START, wrapped_deg
from auvbench.report.tables import stored_metrics
from auvbench.runs.results import read_trajectory


def _spread(values: dict[str, float], fmt: str, unit: str) -> str:
    """'from 0.14 m (IV) to 0.39 m (I)'; '0.0096 (II, III, IV alike)' when they agree to the digits shown."""
    if not values:
        return "no method finished"
    lo, hi = min(values, key=values.get), max(values, key=values.get)
    if f"{values[lo]:{fmt}}" == f"{values[hi]:{fmt}}":
        alike = ", ".join(map(short_label, ordered(values)))
        return f"{values[lo]:{fmt}}{unit} ({alike}{' alike' if len(values) > 1 else ''})"
    return f"from {values[lo]:{fmt}}{unit} ({short_label(lo)}) to {values[hi]:{fmt}}{unit} ({short_label(hi)})"


def _rms(x) -> float:
    return float(math.sqrt((x**2).mean())) if len(x) else math.nan


def case_messages(out: Path, case: str) -> dict[str, str]:
    """{figure name: its message} for one case's figures (auvbench.report.figures.FIGURES)."""
    _, _, by_key = stored_metrics(out)
    runs = {m: r for (c, m), r in by_key.items() if c == case}
    done = {m: r for m, r in runs.items() if not r.get("diverged")}
    failed = ", ".join(f"{short_label(m)} failed at {r['t_diverged']:.0f} s" for m, r in runs.items() if m not in done)
    after: dict[str, Any] = {}
    for m, r in done.items():
        df = read_trajectory(out, case, m)
        after[m] = df[df["t"] >= max(T_START, r["window_start"])]
    start = f"after {max([T_START, *(r['window_start'] for r in done.values())]):g} s"  # the start-up apart

    def metric(key: str) -> dict[str, float]:
        return {m: r[key] for m, r in done.items()}

    def rms(col: str, ref: str | None = None, scale=None, keep=lambda d: True) -> dict[str, float]:
        got = {}
        for m, d in after.items():
            if col in d and (ref is None or ref in d) and keep(d):
                x = d[col] - d[ref] if ref else d[col]
                got[m] = _rms(scale(x.to_numpy()) if scale else x.to_numpy())
        return got

    def peak(col: str) -> dict[str, float]:
        return {m: float(d[col].abs().max()) for m, d in after.items() if col in d}

    observer = lambda d: "tau_hat_r" in d and bool(d["tau_hat_r"].abs().max() > 0)  # noqa: E731
    alos = lambda d: "beta_hat" in d and bool(d["beta_hat"].abs().max() > 0)  # noqa: E731
    ndo = rms("tau_hat_r", "tau_r", keep=observer)
    beta = rms("beta_hat", "beta", scale=wrapped_deg, keep=alos)
    messages = {
        "path-3d": f"cross-track RMSE {_spread(metric('y_e_rmse'), '.2f', ' m')}",
        "path-projections": f"depth error RMSE {_spread(metric('z_e_rmse'), '.2f', ' m')}",
        "errors": f"y_e RMSE {_spread(metric('y_e_rmse'), '.2f', ' m')}, z_e RMSE "
        f"{_spread(metric('z_e_rmse'), '.2f', ' m')}",
        "heading": f"RMS of ψ − ψ_d {start} {_spread(rms('psi', 'psi_d', wrapped_deg), '.1f', '°')}",
        "pitch": f"RMS of θ − θ_d {start} {_spread(rms('theta', 'theta_d', wrapped_deg), '.1f', '°')}",
        "angle-estimates": (
            f"RMS of β̂ − β {start} {_spread(beta, '.1f', '°')}" if beta else "no ALOS method among the runs"
        ),
        "velocities": f"peak |v_r| {start} {_spread(peak('v_r'), '.3f', ' m/s')}",
        "rates": f"peak |r| {start} {_spread(peak('r'), '.3f', ' rad/s')}",
        "disturbances": (
            f"RMS of τ̂_r − τ_r {start} {_spread(ndo, '.3g', '')} (the methods with an observer)"
            if ndo
            else "no method with an observer among the runs"
        ),
        "inputs": f"peak |N_τ| {_spread(metric('peak_N'), '.1f', ' N m')}",
    }
    return {k: f"{v}; {failed}" if failed else v for k, v in messages.items()}


def study_message(study) -> str:
    """A study's box plot: the median y_e RMSE of each method over its first point, and who fails how often."""
    s = study.summary
    rows = s[(s["point"] == 0) & (s["metric"] == "y_e_rmse")].set_index("method")
    medians = {m: float(r["median"]) for m, r in rows.iterrows() if r["n_ok"] > 0}
    failing = [f"{short_label(m)} fails {r['failure_rate']:.0%}" for m, r in rows.iterrows() if r["failure_rate"] > 0]
    text = f"{study.runs} paired draws: median y_e RMSE {_spread(medians, '.2f', ' m')}"
    return text + (f"; {', '.join(failing)}" if failing else "; no draw failed")


def sweep_message(study, param: str) -> str:
    """A one-parameter sweep's figure: per method, its median y_e RMSE at the two ends of the sweep, or the
    points at which it fails."""
    s = study.summary
    ends = (0, len(study.points) - 1)
    at = [f"{study.points[p][param]:.3g}" for p in ends]
    parts = []
    for m in study.methods:
        rows = s[(s["method"] == m) & (s["metric"] == "y_e_rmse")].set_index("point")
        failed = [p for p in range(len(study.points)) if rows.loc[p, "failure_rate"] >= 1.0]
        if len(failed) == len(study.points):
            parts.append(f"{short_label(m)} fails at every point")
            continue
        first, last = (rows.loc[p, "median"] if rows.loc[p, "n_ok"] else math.nan for p in ends)
        text = f"{short_label(m)} {first:.2f} → {last:.2f} m"
        if failed:
            text += f" (every draw fails at {', '.join(f'{study.points[p][param]:.3g}' for p in failed)})"
        parts.append(text)
    return f"median y_e RMSE from {param} = {at[0]} to {at[1]}: " + "; ".join(parts)


def aggregate_message(board: dict[str, Any]) -> str:
    """A suite's aggregate figure: who leads by the mean (failures counted) and by the IQM."""
    rows = board["aggregate"]
    by_mean = max(rows, key=lambda r: r["score_mean"])
    by_iqm = max(rows, key=lambda r: r["score_iqm"])
    text = f"by the mean {short_label(by_mean['method'])} leads ({by_mean['score_mean']:.2f})"
    if by_iqm["method"] != by_mean["method"]:
        text += f", by the IQM {short_label(by_iqm['method'])} ({by_iqm['score_iqm']:.2f})"
    failing = [f"{short_label(r['method'])} {r['failure_rate']:.0%}" for r in rows if r["failure_rate"] > 0.05]
    return text + (f"; failed runs: {', '.join(failing)}" if failing else "")


def score_message(board: dict[str, Any], tau: float = 0.5) -> str:
    """A suite's score distributions: the share of each method's runs scoring above ``tau``, best first."""
    dist = board["score_distributions"]
    i = min(range(len(dist["taus"])), key=lambda k: abs(dist["taus"][k] - tau))
    shares = {m: c["fraction"][i] for m, c in dist["curves"].items() if c["fraction"][i] is not None}
    order = sorted(shares, key=lambda m: -shares[m])
    listed = ", ".join(f"{short_label(m)} {shares[m]:.0%}" for m in order)
    return f"runs scoring above {dist['taus'][i]:g}: {listed}"


def profile_message(board: dict[str, Any]) -> str:
    """A suite's performance profiles: the share of the draws on which each method has the smallest error
    (tau = 1), most first."""
    curves = board["profiles"]["curves"]
    best = {m: c[0] for m, c in curves.items() if c and c[0] is not None}
    listed = ", ".join(f"{short_label(m)} {best[m]:.0%}" for m in sorted(best, key=lambda m: -best[m]))
    return f"the smallest path error of a draw (tau = 1): {listed}"


def poi_message(board: dict[str, Any]) -> str:
    """A suite's probability-of-improvement matrix: for each method, the one it beats most surely."""
    methods = board["methods"]
    parts = []
    for row in board["poi"]:
        over = {m: c[0] for m, c in zip(methods, row["over"], strict=True) if m != row["method"] and c[0] is not None}
        if over:
            m = max(over, key=over.get)
            parts.append(f"{short_label(row['method'])} over {short_label(m)} {over[m]:.2f}")
    return "each method's surest win: " + "; ".join(parts)


def ecdf_message(board: dict[str, Any]) -> str:
    """A suite's fixed-target ECDFs: per family, the method that ends within the targets most often."""
    parts = []
    for fam in board["families"]:
        final = {m: v[-1] for m, v in fam["ecdf"].items() if v and v[-1] is not None}
        if final:
            top = f"{max(final.values()):.0%}"
            leaders = [short_label(m) for m in ordered(final) if f"{final[m]:.0%}" == top]
            who = ", ".join(leaders) if len(leaders) <= 2 else f"{len(leaders)} methods"
            parts.append(f"{fam['name']} {who} {top}")
    return "the most (run, target) pairs reached by the end: " + "; ".join(parts)


__all__ = [
    "aggregate_message",
    "case_messages",
    "ecdf_message",
    "poi_message",
    "profile_message",
    "score_message",
    "study_message",
    "sweep_message",
]
