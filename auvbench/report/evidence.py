"""What a verdict rests on: the paired Monte Carlo study of a paper case where one was run, else the nominal
values with a stated relative tolerance.

Two methods are compared in one cell (a case and a metric) by :meth:`Cell.compare`, which says which is
better or that they are tied, and why:

- over a study's paired draws: the share of draws in which one beats the other (ties and failed runs left
  out), with its 95 % Wilson interval; one is better if the interval lies above one half, a tie if it
  contains one half;
- without a study: the nominal values; within :data:`TOLERANCE` of each other (relative to the smaller)
  they are a tie. The evidence gives a's difference from b relative to the smaller value, with the sign the
  paper-deviation columns use: + means a's error is the larger one (a is worse), − the smaller.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from auvbench.config.labels import short_label
from auvbench.core.errors import AuvbenchError
from auvbench.core.jsonfile import read_json
from auvbench.model.paper import PAPER_CASES, PAPER_METHODS
from auvbench.runs.results import read_manifest
from auvbench.studies.stats import wilson

#: Relative difference below which two nominal values are a tie (where no paired study exists).
TOLERANCE = 0.05


@dataclass(frozen=True)
class Study:
    """A finished study stored under a results folder: its record, runs table and summary table."""

    name: str
    folder: Path  # relative to the results folder
    runs: int
    table: Any  # DataFrame: point, run, method, metrics, diverged, ...
    scenario: str = ""
    methods: tuple[str, ...] = ()
    points: tuple[dict, ...] = ()
    summary: Any = None  # DataFrame of summary.csv: point, method, metric, statistics
    record: Any = None  # study.json

    @property
    def summary_link(self) -> str:
        return (self.folder / "summary.md").as_posix()

    @property
    def first_point(self):
        """The runs table of the study's first point (a Monte Carlo study has only that one)."""
        return self.table[self.table["point"] == 0] if "point" in self.table else self.table

    def failure_shares(self):
        """Per method, the share of its draws (of the first point) that failed."""
        return self.first_point.groupby("method")["diverged"].mean()


def _read_table(path: Path):
    """A stored table (CSV or Parquet) through the checked reader (a regular file within the size limit)."""
    import io

    import pandas as pd

    from auvbench.core.errors import ResultsError
    from auvbench.core.io import read_bytes

    raw = io.BytesIO(read_bytes(path, "RESULT_MB", ResultsError))
    return pd.read_parquet(raw) if path.suffix == ".parquet" else pd.read_csv(raw)


def _read_runs(folder: Path, record: dict):
    name = record["runs_table"]
    if not isinstance(name, str) or Path(name).name != name or name in ("", ".", ".."):
        raise ValueError(f"runs_table: expected a file name in the study's folder, got {name!r}")
    return _read_table(folder / name)


def read_study(out: Path, path: Path) -> Study | None:
    """The finished study whose study.json is at path (under out), or None if it is not one of ours."""

    try:
        record = read_json(path, {"type": "object"}, "study record")
        folder = Path(path).parent
        summary = _read_table(folder / "summary.csv") if (folder / "summary.csv").exists() else None
        return Study(
            record["study"],
            folder.relative_to(out),
            int(record["runs"]),
            _read_runs(folder, record),
            record["config"]["scenario"]["scenario"],
            tuple(record["methods"]),
            tuple(record["points"]),
            summary,
            record,
        )
    except (OSError, KeyError, ValueError, TypeError, AuvbenchError):
        return None  # not a finished study of ours: it is no evidence


def paper_studies(out: Path) -> dict[str, Study]:
    """Per paper case, the Monte Carlo study (the most runs) of exactly its stored scenario with the four methods."""
    found: dict[str, Study] = {}
    for path in sorted(Path(out).glob("studies/*/montecarlo-*/study.json")):
        study = read_study(out, path)
        if study is None or study.scenario not in PAPER_CASES or not set(PAPER_METHODS) <= set(study.methods):
            continue
        try:
            stored = read_manifest(out, study.scenario, PAPER_METHODS[0])["scenario_config"]
        except AuvbenchError:
            continue
        if study.record["config"]["scenario"] != stored:
            continue  # a study of another version of the case says nothing about these runs
        if study.scenario not in found or found[study.scenario].runs < study.runs:
            found[study.scenario] = study
    return found


@dataclass(frozen=True)
class Cell:
    """One (case, metric) of the paper's tables: our nominal values, and the paired draws if a study exists."""

    case: str
    key: str
    nominal: dict[str, float]
    study: Study | None = None
    failed_loses: bool = False  # a failed draw loses to a survivor (else draws with a failure are left out)

    def pairs(self, a: str, b: str):
        """The values of a and b over the study's draws in which both ran without failing; with
        ``failed_loses``, a failed run counts as +inf (draws in which both failed are left out)."""
        import numpy as np

        df = self.study.first_point
        failed = df["diverged"].astype(bool)
        if self.failed_loses:
            df = df.assign(**{self.key: df[self.key].where(~failed, np.inf)})
        else:
            df = df[~failed]
        wide = df.pivot(index="run", columns="method", values=self.key)
        d = wide[[a, b]].dropna()
        return d[~(np.isinf(d[a]) & np.isinf(d[b]))]

    def win_rate(self, a: str, b: str) -> tuple[int, int, float, float]:
        """Over the study's paired draws: the draws a wins, the draws one of them wins (ties left out), and the
        95 % Wilson interval of a's share (nan, nan when there is none)."""
        d = self.pairs(a, b)
        wins_a, wins_b = int((d[a] < d[b]).sum()), int((d[b] < d[a]).sum())
        n = wins_a + wins_b
        lo, hi = wilson(wins_a, n)
        return wins_a, n, lo, hi

    def compare(self, a: str, b: str) -> tuple[int, str]:
        """-1 if a is better (smaller), +1 if b is, 0 for a tie; and the evidence in words."""
        if self.study is not None:
            wins_a, n, lo, hi = self.win_rate(a, b)
            if n == 0:
                return 0, f"{short_label(a)} and {short_label(b)}: no paired draw to compare"
            sign = -1 if lo > 0.5 else (1 if hi < 0.5 else 0)
            share = f"{wins_a / n:.0%} [{lo:.0%}, {hi:.0%}]"
            return sign, f"{short_label(a)} better than {short_label(b)} in {share} of {n} draws"
        va, vb = self.nominal[a], self.nominal[b]
        rel = (va - vb) / min(abs(va), abs(vb)) if min(abs(va), abs(vb)) > 0 else 0.0  # + : a larger (worse)
        sign = 0 if abs(rel) <= TOLERANCE else (-1 if va < vb else 1)
        return sign, f"{short_label(a)} {va:.4f} vs {short_label(b)} {vb:.4f} ({rel:+.1%})"

    @property
    def judged_by(self) -> str:
        if self.study is not None:
            return f"paired Monte Carlo: {self.study.name}, {self.study.runs} draws (95 % Wilson interval)"
        return f"nominal values, tie within {TOLERANCE:.0%}"
