"""'Is IV better than the current state of the art?': the claims against the 2024 ALOS, judged on the paired draws
of a small study of MSS's mission (its first waypoint switch included), checked against the runs table."""

from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from auvbench.cli import app
from auvbench.report.claims import HELD, NOT_HELD, TIE
from auvbench.report.contenders import TITLE, contender_blocks, contender_claims, contender_finding
from auvbench.report.evidence import Cell
from auvbench.report.realism import finished_studies
from auvbench.studies.stats import wilson

ROOT = Path(__file__).resolve().parents[2]
METHODS = ["alos3d-smc", "alos3d-bs", "ndo-absc", "ndo-absc-projected"]


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("contenders")
    sc = yaml.safe_load((ROOT / "scenarios" / "remus-mss-waypoints.yaml").read_text())
    sc["duration"] = 150.0  # past the first waypoint (201 m at about 1.7 m/s)
    (tmp / "mission.yaml").write_text(yaml.safe_dump(sc))
    st = yaml.safe_load((ROOT / "scenarios" / "studies" / "remus-mss-waypoints.yaml").read_text())
    st.update(scenario=str(tmp / "mission.yaml"), methods=METHODS, runs=6, chunk_size=6)
    (tmp / "study.yaml").write_text(yaml.safe_dump(st))
    res = CliRunner().invoke(app, ["montecarlo", str(tmp / "study.yaml"), "--out", str(tmp / "results")])
    assert res.exit_code in (0, 1), res.output
    return tmp / "results"


def test_the_claims_are_judged_on_the_paired_draws(out):
    rows = contender_claims(out)
    # per error (y_e, z_e RMSE): IV as published and bounded against alos3d-smc, and the guidance alone
    assert len(rows) == 6 and {r["verdict"] for r in rows} <= {HELD, NOT_HELD, TIE}
    assert sum("than MSS's 2024 ALOS" in r["claim"] for r in rows) == 4
    assert sum("with the paper's controller" in r["claim"] for r in rows) == 2
    study = finished_studies(out, "montecarlo")["mission"]
    table = study.table
    for r in rows:
        key = "y_e_rmse" if "y_e RMSE" in r["claim"] else "z_e_rmse"
        a = "ndo-absc-projected" if ("bounded" in r["claim"] or "IV projected" in r["claim"]) else "ndo-absc"
        b = "alos3d-bs" if "paper's controller" in r["claim"] else "alos3d-smc"
        wide = {m: g.set_index("run") for m, g in table.groupby("method")}
        va = np.where(wide[a]["diverged"].astype(bool), np.inf, wide[a][key])
        vb = np.where(wide[b]["diverged"].astype(bool), np.inf, wide[b][key])
        both = ~(np.isinf(va) & np.isinf(vb))
        wins, n = int((va < vb)[both].sum()), int(((va < vb) | (vb < va))[both].sum())
        lo, hi = wilson(wins, n)
        expected = HELD if lo > 0.5 else (NOT_HELD if hi < 0.5 else TIE)
        assert r["verdict"] == expected, r
        assert f"in {wins / n:.0%} [{lo:.0%}, {hi:.0%}] of {n} draws" in r["evidence"]
        judged = Cell("mission", key, {}, study, failed_loses=True).judged_by
        assert r["judged by"] == judged + "; a failed draw loses to a survivor"


def test_the_section_and_the_finding(out):
    blocks = contender_blocks(out)
    assert blocks[0] == ("h3", TITLE) and "alos3d-smc" in blocks[1][1]
    assert [k for k, _ in blocks] == ["h3", "p", "p", "table"]
    finding = contender_finding(out)
    assert finding.startswith("against the 2024 ALOS as MSS flies REMUS 100,") and "of 4 claims" in finding


def test_no_study_with_the_contenders_no_section(tmp_path):
    assert contender_claims(tmp_path) == [] and contender_blocks(tmp_path) == []
    assert contender_finding(tmp_path) is None
