"""The report's first screen: where each of the paper's claims that IV has the smallest error holds, as a
grid of verdicts (claims x where they were judged), its tally, and IV's paired win rates as a forest plot.

Columns, left to right, move away from the paper's setting: the nominal ideal runs (a tie within
:data:`auvbench.report.evidence.TOLERANCE`), the paired Monte Carlo draws of the ideal case (robustness-caseN),
the realistic Table 1 vehicle (propeller and fins, 10 Hz control, navigation errors) and REMUS 100 (on their
paired draws where a study was run, else the nominal run; a failed draw loses to a survivor), and the
suites (IV against each of the paper's other three over every paired draw of every family, failures losing:
the scoreboard's probability of improvement). A cell is "IV failed" when IV failed its nominal run, or half
or more of the draws, there; "·" where nothing was judged. Every verdict is the one the sections below give
(the same functions: auvbench.report.claims.judge, auvbench.report.realism.judged_claims).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.config.labels import short_label
from auvbench.model.paper import INDICATORS, PAPER_CASES, PAPER_METHODS, PROPOSED
from auvbench.report.antiwindup import REMEDIES
from auvbench.report.claims import HELD, NOT_HELD, TIE, cell_values, judge
from auvbench.report.evidence import Cell, Study, paper_studies
from auvbench.report.realism import PREFIX, finished_studies, judged_claims
from auvbench.report.remus import REMUS_PREFIX
from auvbench.report.tables import stored_metrics
from auvbench.studies.scoreboard import read_scoreboard

IV_FAILED, NOT_JUDGED = "IV failed", "·"
VERDICTS = (HELD, NOT_HELD, TIE, IV_FAILED)
#: A verdict's cell colour and text colour, in the grid figure and in the HTML tables alike.
VERDICT_COLOURS = {
    HELD: ("#b7e1b7", "black"),
    NOT_HELD: ("#f2b8b8", "black"),
    TIE: ("#f7e3a8", "black"),
    IV_FAILED: ("#8b1a1a", "white"),
    NOT_JUDGED: ("#f2f2f2", "#999999"),
}
#: IV counts as failed where it failed at least this share of the draws (or its one nominal run).
IV_FAILS_AT = 0.5
NOMINAL, PAIRED, REALISTIC, REMUS, SUITE = (
    "ideal, nominal",
    "ideal, paired draws",
    "realistic vehicle",
    "REMUS 100",
    "suite",
)
COLUMNS = (NOMINAL, PAIRED, REALISTIC, REMUS, SUITE)
#: The suites of the grid's last rows: (scoreboard folder under suites/, row label).
SUITES = (("standard", "all 9 standard-suite families"), ("fin-vehicles", "the 3 fin-vehicle families"))


def _iv_failed(by_key, case: str, study: Study | None) -> bool:
    """IV failed there: IV_FAILS_AT of the study's draws or more, or (no study) its nominal run."""
    if study is not None and PROPOSED in study.methods:
        shares = study.failure_shares()
        return PROPOSED in shares and shares[PROPOSED] >= IV_FAILS_AT
    rec = by_key.get((case, PROPOSED))
    return rec is not None and bool(rec.get("diverged"))


def _vehicle_column(by_key, mc: dict[str, Study], case: str) -> dict[str, str]:
    """{indicator key: verdict} of 'IV has the smallest ...' on a vehicle's case, as its section judges it."""
    study = mc.get(case)
    rows = judged_claims(by_key, case, study)
    if not rows:
        return {}
    failed = _iv_failed(by_key, case, study)
    return {key: IV_FAILED if failed else r["verdict"] for (key, _), r in zip(INDICATORS, rows, strict=True)}


def suite_verdict(board: dict[str, Any]) -> str:
    """IV against each of the paper's other three over the suite's paired draws (probability of improvement,
    failures losing): HELD when every interval lies above one half, NOT HELD when one lies below."""
    methods = board["methods"]
    if not set(PAPER_METHODS) <= set(methods):
        return NOT_JUDGED
    agg = {r["method"]: r for r in board["aggregate"]}
    if (agg[PROPOSED].get("failure_rate") or 0.0) >= IV_FAILS_AT:
        return IV_FAILED
    over = next(r["over"] for r in board["poi"] if r["method"] == PROPOSED)
    ci = [over[methods.index(m)] for m in PAPER_METHODS if m != PROPOSED]
    if any(v is None or None in v for v in ci):
        return NOT_JUDGED
    return HELD if all(lo > 0.5 for _, lo, _ in ci) else NOT_HELD if any(hi < 0.5 for _, _, hi in ci) else TIE


def _boards(out: Path) -> list[tuple[str, dict[str, Any]]]:
    paths = [(Path(out) / "suites" / folder / "scoreboard.json", label) for folder, label in SUITES]
    return [(label, read_scoreboard(path)) for path, label in paths if path.is_file()]


def verdict_grid(out: Path) -> tuple[list[str], list[list[str]]]:
    """The grid: row labels and, per row, one verdict per column of :data:`COLUMNS` (the report computes it
    once and hands it to the first screen, its figure and the claims section)."""
    _, _, by_key = stored_metrics(out)
    studies, mc = paper_studies(out), finished_studies(out, "montecarlo")
    labels, cells = [], []
    for case in PAPER_CASES:
        nominal = cell_values(by_key, case, INDICATORS[0][0]) is not None
        vehicles = (_vehicle_column(by_key, mc, PREFIX + case), _vehicle_column(by_key, mc, REMUS_PREFIX + case))
        for key, lab in INDICATORS:
            values = cell_values(by_key, case, key)
            row = [NOT_JUDGED] * len(COLUMNS)
            if nominal and values is not None:
                against = [(PROPOSED, m) for m in PAPER_METHODS if m != PROPOSED]
                row[0] = judge(Cell(case, key, values), against)[0]
                if case in studies:
                    row[1] = judge(Cell(case, key, values, studies[case]), against)[0]
            row[2], row[3] = (v.get(key, NOT_JUDGED) for v in vehicles)
            labels.append(f"{case}: smallest {lab.split(' (')[0]}")
            cells.append(row)
    for label, board in _boards(out):
        labels.append(f"IV wins most paired draws, {label}")
        cells.append([NOT_JUDGED] * (len(COLUMNS) - 1) + [suite_verdict(board)])
    return labels, cells


def tally(cells: list[list[str]]) -> dict[str, int]:
    """How many cells of the grid hold each verdict."""
    flat = [v for row in cells for v in row]
    return {v: flat.count(v) for v in VERDICTS}


def tally_sentence(cells: list[list[str]]) -> str:
    t = tally(cells)
    judged = sum(t.values())
    return (
        f"Of {judged} judgements of the claim that IV has the smallest error, {t[HELD]} hold, {t[NOT_HELD]} do "
        f"not, {t[TIE]} are ties, and in {t[IV_FAILED]} IV itself failed."
    )


def win_rates(out: Path, keys=("y_e_rmse", "z_e_rmse")):
    """The forest plot's data: [(where, [against])] and per metric {(where, against): (share, low, high, n)},
    from the same paired draws as the grid (ideal: failed draws left out; vehicles: a failed draw loses)."""
    studies, mc = paper_studies(out), finished_studies(out, "montecarlo")
    places = [(f"{case}, ideal", studies.get(case), False) for case in PAPER_CASES]
    places += [(f"{case}, {what}", mc.get(prefix + case), True) for what, prefix in (("realistic", PREFIX),
               ("REMUS 100", REMUS_PREFIX)) for case in PAPER_CASES]  # fmt: skip
    groups, panels = [], [(k, {}) for k in keys]
    for where, study, failed_loses in places:
        if study is None or PROPOSED not in study.methods:
            continue
        against = [m for m in study.methods if m not in REMEDIES]  # IV against the others, not its own remedies
        groups.append((where, [short_label(m) for m in against]))
        for key, values in panels:
            cell = Cell(study.scenario, key, {}, study, failed_loses=failed_loses)
            for m in against:
                wins, n, lo, hi = cell.win_rate(PROPOSED, m)
                if n:
                    values[where, short_label(m)] = (wins / n, lo, hi, n)
    return groups, panels
