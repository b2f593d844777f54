"""The paper's claims about Tables 2-3 and Figs 12/18, each checked against our stored results.

A claim about the order of methods is a set of pairwise requirements ("IV is better than I, II and III");
each pair is judged by :class:`auvbench.report.evidence.Cell` — over the paired Monte Carlo draws of the case
where a study was run, else on the nominal values with a relative tolerance. The claim is HELD when every
requirement is met, NOT HELD when one is reversed, and a TIE otherwise.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.config.labels import short_label
from auvbench.core.errors import ResultsError
from auvbench.model.paper import INDICATORS, PAPER_CASES, PAPER_METHODS, PROPOSED, compare_rankings
from auvbench.report.evidence import TOLERANCE, Cell, paper_studies
from auvbench.report.tables import stored_metrics
from auvbench.runs.results import read_trajectory

HELD, NOT_HELD, TIE = "HELD", "NOT HELD", "TIE"
#: The NDO claim's criterion: RMS estimation error below this share of the disturbance's RMS after 10 s.
NDO_CRITERION = 0.2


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


def judge(cell: Cell, better: list[tuple[str, str]]) -> tuple[str, str]:
    """The verdict on requirements (a better than b, ...) in one cell, and the evidence of each pair."""
    signs, parts = [], []
    for a, b in better:
        sign, text = cell.compare(a, b)
        signs.append(sign)
        parts.append(text)
    verdict = HELD if all(s < 0 for s in signs) else (NOT_HELD if any(s > 0 for s in signs) else TIE)
    return verdict, "; ".join(parts)


def _row(claim: str, verdict: str, evidence: str, judged: str) -> dict[str, Any]:
    return {"claim": claim, "verdict": verdict, "held": verdict == HELD, "evidence": evidence, "judged": judged}


def _ndo_claim(out: Path, case: str) -> dict[str, Any] | None:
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
    return _row(
        f"{case}: the NDO estimates the disturbances well (Figs 12, 18)",
        HELD if worst < NDO_CRITERION else NOT_HELD,
        "IV, relative RMS estimation error " + ", ".join(parts),
        f"criterion: below {NDO_CRITERION:.0%} of the disturbance's RMS after t = 10 s",
    )


def _growth_claim(c1: dict[str, float], c2: dict[str, float], lab: str) -> dict[str, Any]:
    rise = {m: c2[m] - c1[m] for m in PAPER_METHODS}
    others = [m for m in PAPER_METHODS if m != PROPOSED]
    scale = max(abs(v) for v in c2.values())
    gaps = [rise[m] - rise[PROPOSED] for m in others]
    verdict = (
        HELD
        if all(g > TOLERANCE * scale for g in gaps)
        else (NOT_HELD if any(g < -TOLERANCE * scale for g in gaps) else TIE)
    )
    return _row(
        f"case2 vs case1: the proposed method's {lab} grows least under time-varying currents (Sec. IV-B)",
        verdict,
        ", ".join(f"{short_label(m)} {rise[m]:+.4f}" for m in PAPER_METHODS),
        f"nominal values, tie within {TOLERANCE:.0%} of the largest case-2 value",
    )


def claims(out: Path) -> list[dict[str, Any]]:
    """Every checked claim: what the paper says (and where), the verdict, the evidence and how it was judged."""
    _, _, by_key = stored_metrics(out)
    studies = paper_studies(out)
    rows: list[dict[str, Any]] = []
    cells = {}
    for case in PAPER_CASES:
        for key, _ in INDICATORS:
            nominal = cell_values(by_key, case, key)
            if nominal is not None:
                cells[case, key] = Cell(case, key, nominal, studies.get(case))
    others = [m for m in PAPER_METHODS if m != PROPOSED]
    for case in PAPER_CASES:
        for key, lab in INDICATORS:
            if (case, key) in cells:
                cell = cells[case, key]
                verdict, evidence = judge(cell, [(PROPOSED, m) for m in others])
                rows.append(
                    _row(
                        f"{case}: the proposed method (IV) has the smallest {lab} (Tables 2-3)",
                        verdict,
                        evidence,
                        cell.judged_by,
                    )
                )
    for key, lab in INDICATORS:
        if ("case1", key) not in cells:
            continue
        cell = cells["case1", key]
        verdict, evidence = judge(cell, [(m, "los-ndobs") for m in PAPER_METHODS if m != "los-ndobs"])
        rows.append(
            _row(f"case1: method II (LOS) has the worst {lab} (text after Table 2)", verdict, evidence, cell.judged_by)
        )
        pairs = [(PROPOSED, "ilos-ndobs"), ("ilos-ndobs", "alos-bs"), ("ilos-ndobs", "los-ndobs")]
        verdict, evidence = judge(cell, pairs)
        rows.append(
            _row(
                f"case1: method III (ILOS) is second only to the proposed method in {lab} (text after Table 2)",
                verdict,
                evidence,
                cell.judged_by,
            )
        )
    for key, lab in INDICATORS:
        if ("case1", key) in cells and ("case2", key) in cells:
            rows.append(_growth_claim(cells["case1", key].nominal, cells["case2", key].nominal, lab))
    for case in PAPER_CASES:
        row = _ndo_claim(out, case)
        if row is not None:
            rows.append(row)
    return rows
