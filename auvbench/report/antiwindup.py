"""Which anti-windup remedy of eq. (16) lets the proposed method (IV) survive a real vehicle, and where it then
ranks: one sentence per paired Monte Carlo study that ran IV beside its remedies (issue 24).

The remedies are the bundled method files of IV with one change each to its ALOS law (their files give the
sources): ``ndo-absc-projected`` (projection), ``ndo-absc-leakage`` (sigma-modification) and
``ndo-absc-conditional`` (conditional integration).
"""

from __future__ import annotations

from auvbench.config.labels import short_label
from auvbench.model.paper import PROPOSED
from auvbench.report.evidence import Study

#: IV with its ALOS estimates projected onto a bound: the remedy that saves it on the real vehicles.
PROJECTED = "ndo-absc-projected"
#: IV and its remedies: method name -> what it changes in eq. (16).
REMEDIES = {
    PROPOSED: "as printed",
    PROJECTED: "projection",
    "ndo-absc-leakage": "sigma-modification",
    "ndo-absc-conditional": "conditional integration",
}
#: A method that fails no more than this share of the draws is ranked among the survivors.
SURVIVES = 0.05


def _row(study: Study, method: str, key: str):
    s = study.summary
    return s[(s["method"] == method) & (s["point"] == 0) & (s["metric"] == key)].iloc[0]


def remedy_sentence(study: Study) -> str | None:
    """IV's failure rate as printed and with each remedy over the study's paired draws, and the ranking by mean
    y_e and z_e RMSE of every method that fails at most SURVIVES of them; None without a remedy in the study."""
    remedies = [m for m in REMEDIES if m in study.methods and m != PROPOSED]
    if not remedies or study.summary is None:
        return None
    rates = {m: _row(study, m, "y_e_rmse")["failure_rate"] for m in study.methods}
    failing = ", ".join(f"{REMEDIES[m]} {rates[m]:.0%}" for m in REMEDIES if m in study.methods)
    alive = [m for m in study.methods if rates[m] <= SURVIVES]
    ranks = []
    for key in ("y_e_rmse", "z_e_rmse"):
        means = {m: _row(study, m, key)["mean"] for m in alive}
        order = sorted(alive, key=lambda m: means[m])
        ranks.append(f"{key} " + " < ".join(f"{short_label(m)} {means[m]:.3g}" for m in order))
    return (
        f"Anti-windup of IV's ALOS estimates over the {study.runs} paired draws of {study.name}: IV fails "
        f"{failing} of them. Among the methods that fail at most {SURVIVES:.0%} of the draws, by mean: "
        + "; ".join(ranks)
        + " m."
    )
