"""Tables of the stored metrics in the layout of the paper's Tables 2-3, beside the published values.

Reads only what runs wrote (metrics.json); never runs anything.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.methods import PAPER_LABELS, PAPER_METHODS
from auvbench.metrics import relative_deviation
from auvbench.results import ResultsError, atomic_write_text, read_metrics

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
#: Rows of Tables 2-3: (metrics.json key, label).
INDICATORS = (
    ("y_e_mae", "y_e MAE (m)"),
    ("y_e_rmse", "y_e RMSE (m)"),
    ("z_e_mae", "z_e MAE (m)"),
    ("z_e_rmse", "z_e RMSE (m)"),
)
FORMATS = ("markdown", "csv", "latex")
_SUFFIX = {"markdown": "md", "csv": "csv", "latex": "tex"}


def paper_value(case: str, method: str, key: str) -> float | None:
    """The published value of one cell, or None if the paper has none."""
    row = PAPER_VALUES.get(case, {}).get(method)
    if row is None:
        return None
    return row[[k for k, _ in INDICATORS].index(key)]


def _ordered(names, preferred) -> list[str]:
    return [n for n in preferred if n in names] + sorted(n for n in names if n not in preferred)


def method_label(name: str) -> str:
    return PAPER_LABELS.get(name, name)


def collect(out: Path) -> tuple[list[str], list[str], dict[tuple[str, str], dict[str, Any]]]:
    """Cases, methods (paper order first) and records of every stored run under out."""
    records = read_metrics(out)
    if not records:
        raise ResultsError(f"{out}: no results found; run `auvbench run all --method all` first")
    by_key = {(r["scenario"], r["method"]): r for r in records}
    cases = _ordered({c for c, _ in by_key}, ("case1", "case2"))
    methods = _ordered({m for _, m in by_key}, PAPER_METHODS)
    return cases, methods, by_key


def metrics_table(out: Path, paper: bool = False):
    """The Tables 2-3 layout as a DataFrame: one row per (case, indicator), one column per method.

    With ``paper``, each method gets two more columns: the published value and our relative deviation.
    """
    import pandas as pd

    cases, methods, by_key = collect(out)
    rows = []
    for case in cases:
        for key, label in INDICATORS:
            row: dict[str, Any] = {"case": case, "indicator": label}
            for m in methods:
                rec = by_key.get((case, m))
                ours = None if rec is None else rec.get(key)
                col = method_label(m)
                if rec is not None and rec.get("diverged"):
                    row[col] = f"failed at {rec['t_diverged']:.2f} s"
                else:
                    row[col] = ours
                if paper:
                    ref = paper_value(case, m, key)
                    row[f"{col} paper"] = ref
                    ok = isinstance(ours, float) and ref is not None
                    row[f"{col} dev"] = relative_deviation(ours, ref) if ok else None
            rows.append(row)
    return pd.DataFrame(rows)


def window_note(out: Path) -> str:
    """One line saying which window, step and variants the stored metrics used."""
    _, _, by_key = collect(out)
    parts = sorted(
        {
            f"t in [{r['window_start']:g}, {r['window_end']:g}] s at every step of dt = {r['dt']:g} s, "
            f"frame = {r['frame']}, sgn = {r['sgn']}"
            for r in by_key.values()
        }
    )
    return "Metrics over " + "; ".join(parts) + "."


def _cell(value: Any, kind: str) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:+.1%}" if kind == "dev" else f"{value:.4f}"
    return str(value)


def _merged(df):
    """One text cell per method: ours, then the paper's value and our deviation when the table has them."""
    shown = df[["case", "indicator"]].copy()
    for col in df.columns[2:]:
        if col.endswith((" paper", " dev")):
            continue
        cells = [_cell(v, "value") for v in df[col]]
        if f"{col} paper" in df.columns:
            cells = [
                f"{c} (paper {_cell(p, 'value')}, {_cell(d, 'dev')})" if p is not None else c
                for c, p, d in zip(cells, df[f"{col} paper"], df[f"{col} dev"], strict=True)
            ]
        shown[col] = cells
    return shown


def render(df, fmt: str, note: str = "") -> str:
    """The table as markdown, csv or latex text (csv keeps ours, paper and deviation in separate columns)."""
    if fmt == "csv":
        return df.to_csv(index=False, float_format="%.6g")
    shown = _merged(df)
    if fmt == "markdown":
        text = shown.to_markdown(index=False)
        return text + (f"\n\n{note}\n" if note else "\n")
    if fmt == "latex":
        body = shown.to_latex(index=False, escape=True)
        return body + (f"% {note}\n" if note else "")
    raise ValueError(f"unknown table format {fmt!r}; expected one of {', '.join(FORMATS)}")


def write_tables(out: Path, paper: bool = False) -> dict[str, Path]:
    """Write results/table.{md,csv,tex}; returns the paths by format."""
    df = metrics_table(out, paper=paper)
    note = window_note(out)
    written = {}
    for fmt in FORMATS:
        path = Path(out) / f"table.{_SUFFIX[fmt]}"
        atomic_write_text(path, render(df, fmt, note))
        written[fmt] = path
    return written


# --------------------------------------------------------------------------------- paper orderings


def orderings(out: Path) -> list[dict[str, Any]]:
    """For every (case, indicator), does the paper's ranking of the four methods hold in our results?

    The paper's claim is that the proposed method is best in every cell; we report that and the full
    ranking, ours beside the paper's.
    """
    _, _, by_key = collect(out)
    rows = []
    for case in PAPER_VALUES:
        for i, (key, label) in enumerate(INDICATORS):
            recs = {m: by_key.get((case, m)) for m in PAPER_METHODS}
            if any(r is None or r.get("diverged") for r in recs.values()):
                continue
            ours = sorted(PAPER_METHODS, key=lambda m: recs[m][key])
            theirs = sorted(PAPER_METHODS, key=lambda m: PAPER_VALUES[case][m][i])
            rows.append(
                {
                    "case": case,
                    "indicator": label,
                    "ours": ours,
                    "paper": theirs,
                    "same_ranking": ours == theirs,
                    "proposed_best": ours[0] == "ndo-absc",
                }
            )
    return rows
