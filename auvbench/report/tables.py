"""Tables of the stored metrics in the layout of the paper's Tables 2-3, beside the published values.

Reads only what runs wrote (metrics.json); never runs anything.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.config.labels import method_label
from auvbench.core.errors import ResultsError
from auvbench.core.io import atomic_write_text, remove_stale_temporaries
from auvbench.core.metrics import relative_deviation
from auvbench.model.paper import INDICATORS, PAPER_CASES, ordered, paper_value
from auvbench.runs.results import read_metrics

FORMATS = ("markdown", "csv", "latex")
_SUFFIX = {"markdown": "md", "csv": "csv", "latex": "tex"}


def stored_metrics(out: Path) -> tuple[list[str], list[str], dict[tuple[str, str], dict[str, Any]]]:
    """Cases, methods (paper order first) and the metrics record of every stored run under out."""
    records = read_metrics(out)
    if not records:
        raise ResultsError(f"{out}: no results found; run `auvbench run all --method all` first")
    by_key = {(r["scenario"], r["method"]): r for r in records}
    cases = ordered({c for c, _ in by_key}, PAPER_CASES)
    methods = ordered({m for _, m in by_key})
    return cases, methods, by_key


def metrics_table(out: Path, paper: bool = False, paper_cases: bool = False):
    """The Tables 2-3 layout as a DataFrame: one row per (case, indicator), one column per method that ran
    on one of its cases.

    With ``paper``, each method gets two more columns: the published value and our relative deviation. With
    ``paper_cases``, only the paper's cases are shown (when any is stored).
    """
    import pandas as pd

    cases, methods, by_key = stored_metrics(out)
    if paper_cases and any(c in PAPER_CASES for c in cases):
        cases = [c for c in cases if c in PAPER_CASES]
    methods = [m for m in methods if any((c, m) in by_key for c in cases)]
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


def window_note(out: Path, cases=None) -> str:
    """One line saying which window, step and variants the stored metrics (of ``cases``, default all) used."""
    _, _, by_key = stored_metrics(out)
    parts = sorted(
        {
            f"t in [{r['window_start']:g}, {r['window_end']:g}] s at every step of dt = {r['dt']:g} s, "
            f"frame = {r['frame']}, sgn = {r['sgn']}"
            for (case, _), r in by_key.items()
            if cases is None or case in cases
        }
    )
    return "Metrics over " + "; ".join(parts) + "."


def _cell(value: Any, kind: str) -> str:
    if value is None or (isinstance(value, float) and value != value):  # not run, or NaN in a float column
        return "-"
    if isinstance(value, float):
        return f"{value:+.1%}" if kind == "dev" else f"{value:.4f}"
    return str(value)


def merged(df):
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
    shown = merged(df)
    if fmt == "markdown":
        text = shown.to_markdown(index=False)
        return text + (f"\n\n{note}\n" if note else "\n")
    if fmt == "latex":
        body = shown.to_latex(index=False, escape=True)
        return body + (f"% {note}\n" if note else "")
    raise ValueError(f"unknown table format {fmt!r}; expected one of {', '.join(FORMATS)}")


def write_tables(out: Path, paper: bool = False) -> dict[str, Path]:
    """Write results/table.{md,csv,tex}; returns the paths by format."""
    df = metrics_table(out, paper=paper, paper_cases=paper)
    note = window_note(out, set(df["case"]))
    remove_stale_temporaries(Path(out))
    written = {}
    for fmt in FORMATS:
        path = Path(out) / f"table.{_SUFFIX[fmt]}"
        atomic_write_text(path, render(df, fmt, note))
        written[fmt] = path
    return written
