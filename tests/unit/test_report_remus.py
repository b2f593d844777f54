"""The REMUS 100 section: the four methods on the 6-DOF plant beside the Table 1 vehicle, roll reported, the
open-loop turning circle read from its run."""

from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from auvbench.cli import app
from auvbench.report.claims import HELD, NOT_HELD, TIE
from auvbench.report.realism import realistic_cases
from auvbench.report.remus import TITLE, remus_blocks, remus_cases

ROOT = Path(__file__).resolve().parents[2]
DURATION = 20.0


def _ok(args):
    res = CliRunner().invoke(app, args)
    assert res.exit_code in (0, 1), res.output  # 1: some runs failed
    return res


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("remus")
    out = tmp / "results"
    for name in ("realistic-case2", "remus-case2"):
        sc = yaml.safe_load((ROOT / "scenarios" / f"{name}.yaml").read_text())
        sc["duration"] = DURATION
        (tmp / f"{name}.yaml").write_text(yaml.safe_dump(sc))
        _ok(["run", str(tmp / f"{name}.yaml"), "-m", "all", "--out", str(out)])
    _ok(["run", "remus-open-loop", "-m", "remus-turn", "--out", str(out), "--set", "remus-open-loop.duration=60.0"])
    res = CliRunner().invoke(app, ["report", "--out", str(out)])
    assert res.exit_code == 0, res.output
    return out


def test_remus_cases_are_found_by_their_vehicle_model(out):
    assert remus_cases(out) == {"closed": ["remus-case2"], "open": ["remus-open-loop"]}
    assert realistic_cases(out) == [("realistic-case2", None)]  # REMUS runs are not in the realism section


def test_the_report_has_the_remus_section_beside_table1(out):
    md = (out / "report.md").read_text()
    assert f"## {TITLE}" in md and "(#a-second-vehicle-remus-100)" in md
    assert "remus-case2 beside realistic-case2 (Table 1 vehicle)" in md
    assert "max |phi| (deg)" in md and "y_e_rmse REMUS" in md and "y_e_rmse Table 1" in md
    assert "\n## remus-case2\n" not in md and "**Second vehicle**" in md
    assert "remus-open-loop / open-loop turn" in md and "turning radius of" in md


def test_the_remus_claims_are_judged(out):
    tables = [v for k, v in remus_blocks(out) if k == "table" and "verdict" in v]
    assert tables and len(tables[-1]) == 4 and set(tables[-1]["verdict"]) <= {HELD, NOT_HELD, TIE}
