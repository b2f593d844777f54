"""'Is IV better than the current state of the art?': the paper's proposed method judged against Fossen &
Aguiar's 2024 ALOS (Automatica 163, 111556; MSS's ``ALOS3D``) on every stored paired study that ran them.

Two questions, each on paired draws (a failed draw loses to a survivor, as in the other claims):

1. Against the state of the art as MSS flies REMUS 100 (``alos3d-smc``: the 2024 ALOS, the LOS observer and fin
   autopilots): does IV, as published or with a bounded ALOS, have the smaller error? Both the guidance and the
   controller differ here.
2. With the controller fixed (the paper's NDO backstepping, ``alos3d-bs``), does IV's ALOS with its bound
   (``ndo-absc-projected``) beat the 2024 law? Only the guidance differs, both bounded.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.config.labels import method_label
from auvbench.model.paper import PROPOSED
from auvbench.report.antiwindup import PROJECTED
from auvbench.report.claims import HELD, judge
from auvbench.report.evidence import Cell
from auvbench.report.realism import KEYS, claims_blocks, finished_studies

STATE_OF_THE_ART = "alos3d-smc"  # MSS's REMUS 100 configuration
GUIDANCE_2024 = "alos3d-bs"  # the 2024 ALOS with the paper's controller
IV_FORMS = (PROPOSED, PROJECTED, "ndo-absc-conditional")  # as published, bounded, conditional
IV_BOUNDED = PROJECTED
LABELS = {"y_e_rmse": "y_e RMSE", "z_e_rmse": "z_e RMSE"}
TITLE = "Is IV better than the current state of the art?"


def _claim(study, key: str, a: str, b: str, claim: str) -> dict[str, Any]:
    cell = Cell(study.scenario, key, {}, study, failed_loses=True)
    verdict, evidence = judge(cell, [(a, b)])
    judged = cell.judged_by + "; a failed draw loses to a survivor"
    return {"verdict": verdict, "claim": claim, "evidence": evidence, "judged by": judged}


def contender_claims(out: Path) -> list[dict[str, Any]]:
    """The judged claims of both questions on every stored Monte Carlo study that ran the contenders."""
    rows = []
    for scenario, study in sorted(finished_studies(out, "montecarlo").items()):
        ran = set(study.methods)
        for key in KEYS:
            lab = LABELS[key]
            if STATE_OF_THE_ART in ran:
                for iv in (m for m in IV_FORMS if m in ran):
                    text = f"{scenario}: {method_label(iv)} has a smaller {lab} than MSS's 2024 ALOS on fin autopilots"
                    rows.append(_claim(study, key, iv, STATE_OF_THE_ART, text))
            if GUIDANCE_2024 in ran and IV_BOUNDED in ran:
                text = f"{scenario}: with the paper's controller, IV's bounded ALOS has a smaller {lab} than 2024's"
                rows.append(_claim(study, key, IV_BOUNDED, GUIDANCE_2024, text))
    return rows


def contender_blocks(out: Path) -> list[tuple[str, Any]]:
    """The heading, counts and table of the judged claims (nothing when no study ran the contenders)."""
    blocks = claims_blocks(contender_claims(out), TITLE, "on the paired studies that ran the 2024 ALOS")
    if blocks:
        blocks.insert(
            1,
            (
                "p",
                f"{method_label(STATE_OF_THE_ART)} (`{STATE_OF_THE_ART}`) is Fossen & Aguiar's 2024 ALOS through "
                "MSS's LOS observer into integral-SMC heading and PID pitch autopilots on the fins (MSS's REMUS 100 "
                f"configuration): guidance and controller both differ from IV's. {method_label(GUIDANCE_2024)} "
                f"(`{GUIDANCE_2024}`) keeps the paper's NDO backstepping and swaps only the guidance, so IV's bounded "
                f"ALOS ({method_label(IV_BOUNDED)}) against it compares the guidance laws "
                "alone. MSS's autopilots have no anti-windup: remus-case2 starts about 60° off its path, the "
                "heading integral winds up while the rudder is at its limit and REMUS circles before it settles "
                "(docs/formats.md, the contenders' method files), so that study judges the start as much as the "
                "tracking; remus-mss-waypoints starts on its path.",
            ),
        )
    return blocks


def contender_finding(out: Path) -> str | None:
    """One sentence for the findings: how often IV's forms beat the state of the art on MSS's own mission."""
    rows = [r for r in contender_claims(out) if "than MSS's" in r["claim"]]
    if not rows:
        return None
    held = sum(r["verdict"] == HELD for r in rows)
    anchor = TITLE.lower().replace(" ", "-").replace("?", "")
    return (
        f"against the 2024 ALOS as MSS flies REMUS 100, {held} of {len(rows)} claims that a form of IV has the "
        f"smaller error hold on the paired draws ([state of the art](#{anchor}))."
    )
