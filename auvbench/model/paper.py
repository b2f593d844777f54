"""What the paper says: its cases, its four methods and their numerals, Tables 2-3, and its rankings.

Every comparison with the published study goes through this module: the values of a cell, the ranking of
the four methods in a cell (ours or the paper's), and the per-cell comparison of the two rankings.
"""

from __future__ import annotations

from typing import Any

#: The paper's two cases (bundled scenarios of the same names).
PAPER_CASES = ("case1", "case2")
#: The four methods of the paper, in the order of its tables (Method I, II, III, proposed).
PAPER_METHODS = ("alos-bs", "los-ndobs", "ilos-ndobs", "ndo-absc")
#: The proposed method (IV).
PROPOSED = "ndo-absc"
#: The paper's numbering of its four (their labels are their method files', auvbench.config.labels).
PAPER_NUMERALS = {"alos-bs": "I", "los-ndobs": "II", "ilos-ndobs": "III", "ndo-absc": "IV"}

#: Rows of Tables 2-3: (metrics.json key, label).
INDICATORS = (
    ("y_e_mae", "y_e MAE (m)"),
    ("y_e_rmse", "y_e RMSE (m)"),
    ("z_e_mae", "z_e MAE (m)"),
    ("z_e_rmse", "z_e RMSE (m)"),
)
INDICATOR_KEYS = tuple(k for k, _ in INDICATORS)

#: The paper's Tables 2 (case 1) and 3 (case 2): y_e MAE, y_e RMSE, z_e MAE, z_e RMSE in m.
PAPER_VALUES: dict[str, dict[str, tuple[float, float, float, float]]] = {
    "case1": {
        "alos-bs": (0.2723, 0.3117, 0.1659, 0.2346),
        "los-ndobs": (0.2726, 0.3882, 0.4080, 0.4328),
        "ilos-ndobs": (0.1848, 0.2431, 0.0992, 0.1711),
        "ndo-absc": (0.0753, 0.1460, 0.0502, 0.1029),
    },
    "case2": {
        "alos-bs": (0.3297, 0.3880, 0.4310, 0.5055),
        "los-ndobs": (0.2697, 0.3518, 0.2973, 0.3478),
        "ilos-ndobs": (0.2004, 0.2552, 0.2089, 0.2685),
        "ndo-absc": (0.0758, 0.1381, 0.0834, 0.1396),
    },
}


def paper_value(case: str, method: str, key: str) -> float | None:
    """The published value of one cell, or None if the paper has none."""
    row = PAPER_VALUES.get(case, {}).get(method)
    return None if row is None else row[INDICATOR_KEYS.index(key)]


def ordered(names, preferred=PAPER_METHODS) -> list[str]:
    """Names in the paper's order first, then the others sorted."""
    names = set(names)
    return [n for n in preferred if n in names] + sorted(n for n in names if n not in preferred)


def rank(values: dict[str, float]) -> list[str]:
    """Method names, best (smallest) first; ties keep the order of ``values``."""
    return sorted(values, key=values.get)


def paper_ranking(case: str, key: str) -> list[str]:
    """The paper's ranking of the four methods in one cell of Tables 2-3."""
    return rank({m: paper_value(case, m, key) for m in PAPER_METHODS})


def compare_rankings(cells: dict[str, dict[str, dict[str, float]]]) -> list[dict[str, Any]]:
    """Per (case, indicator): our ranking of the four methods beside the paper's.

    ``cells[case][method][key]`` holds our values; a case with a method missing is skipped. Every row says
    whether the rankings are the same and whether the proposed method is ours best.
    """
    rows = []
    for case in PAPER_CASES:
        recs = cells.get(case, {})
        if not all(m in recs for m in PAPER_METHODS):
            continue
        for key, label in INDICATORS:
            ours = rank({m: recs[m][key] for m in PAPER_METHODS})
            theirs = paper_ranking(case, key)
            rows.append(
                {
                    "case": case,
                    "key": key,
                    "indicator": label,
                    "ours": ours,
                    "paper": theirs,
                    "same_ranking": ours == theirs,
                    "proposed_best": ours[0] == PROPOSED,
                }
            )
    return rows
