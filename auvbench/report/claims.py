"""The paper's claims about Tables 2-3 and Figs 12/18, each checked against our stored results."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.errors import ResultsError
from auvbench.paper import INDICATORS, PAPER_CASES, PAPER_METHODS, PROPOSED, compare_rankings, numeral, rank
from auvbench.report.tables import stored_metrics
from auvbench.results import read_trajectory


def cell_values(by_key, case: str, key: str) -> dict[str, float] | None:
    """The four paper methods' values of one cell, or None if one is missing or failed."""
    recs = {m: by_key.get((case, m)) for m in PAPER_METHODS}
    if any(r is None or r.get("diverged") for r in recs.values()):
        return None
    return {m: r[key] for m, r in recs.items()}


def paper_cells(by_key) -> dict[str, dict[str, dict[str, float]]]:
    """{case: {method: metrics}} of the paper cases in which all four methods ran without failing."""
    out = {}
    for case in PAPER_CASES:
        recs = {m: by_key.get((case, m)) for m in PAPER_METHODS}
        if all(r is not None and not r.get("diverged") for r in recs.values()):
            out[case] = recs
    return out


def orderings(out: Path) -> list[dict[str, Any]]:
    """For every (case, indicator), our ranking of the four methods beside the paper's (paper.compare_rankings)."""
    _, _, by_key = stored_metrics(out)
    return compare_rankings(paper_cells(by_key))


def _estimation_claim(out: Path, case: str) -> dict[str, Any] | None:
    import numpy as np

    try:
        df = read_trajectory(out, case, PROPOSED)
    except ResultsError:
        return None
    late = df[df["t"] >= 10.0]
    parts, worst = [], 0.0
    for c in "uqr":
        err = np.sqrt(np.mean((late[f"tau_hat_{c}"] - late[f"tau_{c}"]) ** 2))
        ref = np.sqrt(np.mean(late[f"tau_{c}"] ** 2))
        worst = max(worst, err / ref)
        parts.append(f"tau_d{c}: {err / ref:.1%}")
    return {
        "claim": f"{case}: the NDO estimates the disturbances well (Figs 12, 18); criterion: RMS estimation "
        "error below 20 % of the disturbance's RMS after t = 10 s",
        "held": bool(worst < 0.2),
        "evidence": "IV, relative RMS error " + ", ".join(parts),
    }


def claims(out: Path) -> list[dict[str, Any]]:
    """Every checked claim: what the paper says (and where), whether it held, and the evidence."""
    _, _, by_key = stored_metrics(out)
    rows: list[dict[str, Any]] = []
    for case in PAPER_CASES:
        for key, lab in INDICATORS:
            cells = cell_values(by_key, case, key)
            if cells is None:
                continue
            ranking = rank(cells)
            rows.append(
                {
                    "claim": f"{case}: the proposed method (IV) has the smallest {lab} (Tables 2-3)",
                    "held": ranking[0] == PROPOSED,
                    "evidence": "ours: " + " < ".join(f"{numeral(m)} {cells[m]:.4f}" for m in ranking),
                }
            )
    for key, lab in INDICATORS:
        cells = cell_values(by_key, "case1", key)
        if cells is None:
            continue
        ranking = rank(cells)
        worst = ranking[-1]
        rows.append(
            {
                "claim": f"case1: method II (LOS) has the worst {lab} (text after Table 2)",
                "held": worst == "los-ndobs",
                "evidence": f"worst is {numeral(worst)} ({cells[worst]:.4f})",
            }
        )
        rows.append(
            {
                "claim": f"case1: method III (ILOS) is the closest to the proposed method in {lab} "
                "(text after Table 2)",
                "held": ranking[:2] == [PROPOSED, "ilos-ndobs"],
                "evidence": "ours: " + " < ".join(numeral(m) for m in ranking),
            }
        )
    for key, lab in INDICATORS:
        c1, c2 = cell_values(by_key, "case1", key), cell_values(by_key, "case2", key)
        if c1 is None or c2 is None:
            continue
        rise = {m: c2[m] - c1[m] for m in PAPER_METHODS}
        rows.append(
            {
                "claim": f"case2 vs case1: the proposed method's {lab} grows least under time-varying currents "
                "(Sec. IV-B)",
                "held": rank(rise)[0] == PROPOSED,
                "evidence": ", ".join(f"{numeral(m)} {rise[m]:+.4f}" for m in PAPER_METHODS),
            }
        )
    for case in PAPER_CASES:
        row = _estimation_claim(out, case)
        if row is not None:
            rows.append(row)
    return rows
