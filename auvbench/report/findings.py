"""The report's first section: what the study found, one sentence a finding, each with its numbers and a
link to its evidence. Every sentence is computed from the stored results (nothing is written by hand); a
finding whose evidence is missing is left out."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.config.labels import method_label, short_label
from auvbench.core.jsonfile import read_json, reading, reads
from auvbench.model.paper import PAPER_CASES, PAPER_METHODS, PROPOSED
from auvbench.report.claims import HELD, NOT_HELD, cell_values, judge
from auvbench.report.contenders import contender_finding
from auvbench.report.evidence import Cell, paper_studies
from auvbench.report.learned import learned_finding
from auvbench.report.realism import realism_finding
from auvbench.report.remus import remus_finding
from auvbench.report.suite import suite_finding
from auvbench.report.tables import stored_metrics
from auvbench.report.tuning import untuned
from auvbench.runs.results import read_manifest

OTHERS = [m for m in PAPER_METHODS if m != PROPOSED]
_WORD = {HELD: "holds", NOT_HELD: "does not hold", "TIE": "is a tie"}


def _lead(by_key, studies, key: str, what: str) -> str | None:
    """IV's lead (or not) in one metric over both paper cases, in one sentence."""
    parts, verdicts = [], []
    for case in PAPER_CASES:
        nominal = cell_values(by_key, case, key)
        if nominal is None:
            return None
        cell = Cell(case, key, nominal, studies.get(case))
        verdict, _ = judge(cell, [(PROPOSED, m) for m in OTHERS])
        verdicts.append(verdict)
        best_other = min(OTHERS, key=nominal.get)
        text = f"{case} {nominal[PROPOSED]:.4f} m against {nominal[best_other]:.4f} m for {short_label(best_other)}"
        if cell.study is not None:
            _, evidence = cell.compare(PROPOSED, best_other)
            text += f" ({evidence})"
        parts.append(text)
    if all(v == HELD for v in verdicts):
        head = f"the proposed method (IV) has the smallest {what} in both cases"
    elif all(v == NOT_HELD for v in verdicts):
        head = f"the proposed method (IV) does not have the smallest {what} in either case"
    elif all(v == "TIE" for v in verdicts):
        head = f"in {what} the proposed method (IV) does not lead: in both cases another method is as good"
    else:
        said = ", ".join(f"in {c} it {_WORD[v]}" for c, v in zip(PAPER_CASES, verdicts, strict=True))
        head = f"the claim that the proposed method (IV) has the smallest {what}: {said}"
    return f"{head} — {'; '.join(parts)} ([claims](#the-papers-claims-checked))."


def _torque(out: Path, by_key) -> str | None:
    peaks = [by_key[c, m]["peak_N"] for c in PAPER_CASES for m in PAPER_METHODS if (c, m) in by_key]
    peaks = [p for p in peaks if p is not None]
    if not peaks:
        return None
    limits = read_manifest(out, *next(iter(by_key)))["scenario_config"]["vehicle"].get("actuator_limits")
    text = (
        "with the shared untuned gains (docs/model.md §6) every method asks for a start-up yaw torque of "
        f"{min(peaks):.0f}-{max(peaks):.0f} N m"
    )
    if limits:
        low, high = min(peaks) / limits["N"], max(peaks) / limits["N"]
        text += f", {low:.0f}-{high:.0f}x the {limits['N']:g} N m the vehicle file allows"
    cal = Path(out) / "calibration.json"
    if cal.is_file():
        with reading(cal, "calibration record"):
            records = {r["paper_name"]: r for r in read_json(cal, kind="calibration record")["records"]}
            cells = records[PROPOSED]["cells"].values() if PROPOSED in records else []
            n = [float(c["peak_N"]) for c in cells if not c["diverged"]]
        if n:
            where = " ([calibration](calibration.md))" if (Path(out) / "calibration.md").is_file() else ""
            text += f"; calibrated to reproduce Tables 2-3, IV needs {max(n):,.0f} N m{where}"
    return text + "."


def _numeral(name: str) -> str:
    """'II' for los-ndobs or los-ndobs-tuned."""
    return short_label(untuned(name))


@reads("tuning summary", "tuned/summary.json")
def _tuning(out: Path) -> str | None:
    path = Path(out) / "tuned" / "summary.json"
    if not path.is_file():
        return None
    h = read_json(path, {"type": "object"}, "tuning summary").get("heldout")
    if not h:
        return None
    stats, rk = h["stats"], h["rankings"]
    y, z = rk["y_e_rmse"]["tuned"], rk["z_e_rmse"]["tuned"]
    ys = ", ".join(f"{_numeral(n)} {stats[n]['y_e_rmse']['mean']:.3f}" for n in y)
    text = (
        f"tuned with one budget for all and a penalty on torques above the vehicle's limits, the cross-track "
        f"order on {h['runs']} held-out case-2 draws becomes {' < '.join(map(_numeral, y))} (y_e RMSE in m: {ys}) "
        f"and the depth order {' < '.join(map(_numeral, z))}"
    )
    tuned_iv = f"{PROPOSED}-tuned"
    if PROPOSED in stats and tuned_iv in stats:
        text += (
            f"; IV's median peak |N_tau| goes from {stats[PROPOSED]['peak_N']['median']:.0f} to "
            f"{stats[tuned_iv]['peak_N']['median']:.0f} N m"
        )
        limit = _yaw_limit(out)
        if limit is not None and stats[tuned_iv]["peak_N"]["median"] > limit:
            text += f", still above the {limit:g} N m the vehicle file allows (the penalty is not a limit)"
    return text + " ([tuning](#how-the-ranking-depends-on-tuning))."


def _yaw_limit(out: Path) -> float | None:
    """The yaw-moment limit N of the paper cases' vehicle file (None without one)."""
    _, _, by_key = stored_metrics(out)
    keys = [k for k in by_key if k[0] in PAPER_CASES]
    if not keys:
        return None
    limits = read_manifest(out, *keys[0])["scenario_config"]["vehicle"].get("actuator_limits")
    return float(limits["N"]) if limits else None


def _robustness(studies: dict[str, Any]) -> str | None:
    parts = []
    for case, study in studies.items():
        failed = study.table.groupby("method", sort=False)["diverged"].sum().astype(int)
        worst = failed.idxmax()
        rest = int(failed.drop(worst).max())
        parts.append(
            f"over {study.runs} perturbed draws of {case} ([{study.name}]({study.summary_link})), "
            f"{method_label(worst)} fails in {failed[worst]} ({failed[worst] / study.runs:.0%}) and no other "
            f"method in more than {rest}"
        )
    return ("; ".join(parts) + ".") if parts else None


def findings(out: Path) -> list[str]:
    """The findings, as markdown sentences ('**Topic**: ...'), in the order a reader needs them."""
    _, _, by_key = stored_metrics(out)
    studies = paper_studies(out)
    found = [
        ("Depth", _lead(by_key, studies, "z_e_rmse", "vertical error (z_e RMSE)")),
        ("Cross-track", _lead(by_key, studies, "y_e_rmse", "cross-track error (y_e RMSE)")),
        ("Torque", _torque(out, by_key)),
        ("Tuning", _tuning(out)),
        ("Robustness", _robustness(studies)),
        ("Real vehicle", realism_finding(out)),
        ("Second vehicle", remus_finding(out)),
        ("Suite", suite_finding(out)),
        ("State of the art", contender_finding(out)),
        ("Learned", learned_finding(out)),
    ]
    return [f"**{topic}**: {text[0].upper()}{text[1:]}" for topic, text in found if text]
