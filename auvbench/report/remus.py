"""'A second vehicle: REMUS 100': the four methods on Fossen's 6-DOF REMUS beside the Table 1 vehicle.

Reads what `make run` stores: the runs of every scenario whose vehicle file names a model other than table1
(remus-case1, remus-case2, remus-survey, and the open-loop checks), the paired study of such a scenario,
and the equal-budget tuning on it (`make tune`: <results>/remus/tuned/summary.json). A REMUS case
``remus-<case>`` is shown beside ``realistic-<case>`` (the Table 1 vehicle with realistic actuators, control
and navigation) when that is stored.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from auvbench.config.labels import method_label
from auvbench.model.paper import PAPER_METHODS, ordered
from auvbench.report.antiwindup import remedy_sentence
from auvbench.report.captions import study_message
from auvbench.report.contenders import contender_blocks
from auvbench.report.factors import factor_blocks
from auvbench.report.realism import (
    KEYS,
    PREFIX,
    case_errors_image,
    claims_blocks,
    finished_studies,
    judged_claims,
    metric_value,
    plant_model,
    ranking,
    run_status,
    study_table,
    tuned_blocks,
    vehicle_sentence,
)
from auvbench.report.sweeps import sweep_blocks
from auvbench.report.tables import stored_metrics
from auvbench.runs.results import read_manifest, read_trajectory

TITLE = "A second vehicle: REMUS 100"
REMUS_PREFIX = "remus-"
TUNED = Path("remus") / "tuned" / "summary.json"


def remus_cases(out: Path) -> dict[str, list[str]]:
    """Stored cases of a 6-DOF plant: closed loop (the four methods ran) and open loop, {kind: [case]}."""
    cases, methods, by_key = stored_metrics(out)
    found: dict[str, list[str]] = {"closed": [], "open": []}
    for case in cases:
        manifests = [read_manifest(out, case, m) for m in methods if (case, m) in by_key]
        if plant_model(manifests[0]["scenario_config"]) == "table1":
            continue
        open_loop = all(man["method_config"]["controller"]["type"] == "open-loop" for man in manifests)
        found["open" if open_loop else "closed"].append(case)
    return found


def _max_roll(out: Path, case: str, method: str) -> float | None:
    df = read_trajectory(out, case, method)
    return float(df["phi"].abs().max()) if "phi" in df else None


def _table(out: Path, case: str, table1: str | None, by_key):
    import pandas as pd

    rows = []
    for m in ordered({m for c, m in by_key if c == case}):
        rec, base = by_key[case, m], by_key.get((table1, m)) if table1 else None
        row = {"method": method_label(m)}
        for key in KEYS:
            if table1:
                row[f"{key} Table 1"] = metric_value(base, key)
            row[f"{key} REMUS"] = metric_value(rec, key)
        row["REMUS run"] = run_status(rec)
        roll = _max_roll(out, case, m)
        row["max |phi| (deg)"] = "-" if roll is None else f"{math.degrees(roll):.1f}"
        if not rec.get("diverged") and rec.get("sat_stern") is not None:
            row["saturated: prop / stern / rudder"] = (
                f"{rec['sat_prop']:.0%} / {rec['sat_stern']:.0%} / {rec['sat_rudder']:.0%}"
            )
        rows.append(row)
    return pd.DataFrame(rows).fillna("-")


def _open_loop_lines(out: Path, cases: list[str], by_key) -> list[str]:
    """The turning circle and roll of each stored open-loop run (steady over its last 30 s)."""
    lines = []
    for case in cases:
        for m in sorted(m for c, m in by_key if c == case):
            df = read_trajectory(out, case, m)
            tail = df[df["t"] >= df["t"].iloc[-1] - 30.0]
            u, r = float(tail["u"].mean()), float(tail["r"].mean())
            radius = f"a turning radius of {abs(u / r):.1f} m" if abs(r) > 1e-6 else "no turn"
            lines.append(
                f"{case} / {method_label(m)}: after {df['t'].iloc[-1]:.0f} s, u = {u:.2f} m/s and r = {r:.3f} "
                "rad/s over the last "
                f"30 s ({radius}), max |phi| {math.degrees(df['phi'].abs().max()):.1f} deg, "
                f"rpm {df['n_prop'].iloc[-1]:.0f}"
            )
    return lines


def remus_blocks(out: Path) -> list[tuple[str, Any]]:
    """The section, or nothing when no 6-DOF run is stored."""

    found = remus_cases(out)
    if not found["closed"] and not found["open"]:
        return []
    cases, _, by_key = stored_metrics(out)
    mc = finished_studies(out, "montecarlo")
    blocks: list[tuple[str, Any]] = [
        ("h2", TITLE),
        (
            "p",
            "Fossen's REMUS 100 (Handbook 2021, §8.4; the Python Vehicle Simulator's remus100, term by term; see "
            "scenarios/vehicles/remus100.yaml for what was kept and changed): 6-DOF with roll, its published "
            "propeller and fins (lift slopes 0.5 and 0.7, ±15°, 0.1 s servo; 0-1,525 rpm, 1 s). The controllers "
            "keep the paper's 5-DOF design on a nominal model derived from the hull by one stated rule "
            "(auvbench/model/plants/nominal.py), so the mismatch is real: roll, the zeroed Munk moments, faded "
            "damping, the fins' own forces. Roll is left to its passive stability. Control at 10 Hz with the DVL-INS "
            "errors of the realistic Table 1 cases; the allocation inverts the fin maps as there.",
        ),
    ]
    if found["open"]:
        blocks += [("h3", "The plant on its own (open loop)"), ("list", _open_loop_lines(out, found["open"], by_key))]
    claims: list[dict[str, Any]] = []
    for case in found["closed"]:
        base = PREFIX + case[len(REMUS_PREFIX) :] if case.startswith(REMUS_PREFIX) else None
        base = base if base in cases else None
        blocks.append(("h3", f"{case}" + (f" beside {base} (Table 1 vehicle)" if base else "")))
        blocks.append(("table", _table(out, case, base, by_key)))
        ranks = [f"{key}: REMUS {ranking(by_key, case, key)}" for key in KEYS]
        if base:
            ranks = [f"{r}; Table 1 {ranking(by_key, base, k)}" for r, k in zip(ranks, KEYS, strict=True)]
        blocks.append(("list", ranks))
        study = mc.get(case)
        if study is not None:
            blocks.append(
                (
                    "p",
                    f"Over the paired Monte Carlo draws of {study.name} ({study.runs} per method; "
                    f"`{study.summary_link}`): mean [95 % CI] over the draws that did not fail, failure rate.",
                )
            )
            blocks.append(("table", study_table(study, None, "REMUS")))
            boxes = (study.folder / "figures" / "boxes.png").as_posix()
            blocks.append(("image", (boxes, f"{study.name}, box plots: {study_message(study)}")))
            remedies = remedy_sentence(study)
            if remedies:
                blocks.append(("p", remedies))
        if set(PAPER_METHODS) <= {m for c, m in by_key if c == case}:
            claims += judged_claims(by_key, case, study)
        blocks += factor_blocks(out, case)
        blocks.append(case_errors_image(case))
    closed_cases = set(found["closed"])
    blocks += sweep_blocks(out, lambda name: name in closed_cases)
    blocks += tuned_blocks(out, TUNED, "Gains tuned on REMUS 100")
    blocks += claims_blocks(claims, "Which of the paper's claims survive on REMUS 100", "on the REMUS cases")
    return blocks + contender_blocks(out)


def remus_finding(out: Path) -> str | None:
    """One sentence for the report's findings: what became of the paper's four on REMUS 100."""
    found = remus_cases(out)["closed"]
    if not found:
        return None
    _, _, by_key = stored_metrics(out)
    text = vehicle_sentence(by_key, found, finished_studies(out, "montecarlo"), "REMUS 100")
    anchor = TITLE.lower().replace(" ", "-").replace(":", "")
    return text + f" ([REMUS 100](#{anchor}))."


__all__ = ["TITLE", "remus_blocks", "remus_cases", "remus_finding"]
