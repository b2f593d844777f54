"""The realism section: realistic cases beside the ideal ones, failures counted, claims re-judged."""

import re
from pathlib import Path

import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

from auvbench.cli import app
from auvbench.report.claims import HELD, NOT_HELD, TIE
from auvbench.report.evidence import Cell, Study
from auvbench.report.realism import TITLE, realism_blocks, realistic_cases

ROOT = Path(__file__).resolve().parents[2]
DURATION = 30.0


def _ok(args):
    res = CliRunner().invoke(app, args)
    assert res.exit_code in (0, 1), res.output  # 1: some runs failed, which is what realism shows
    return res


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    """Short ideal and realistic case-2 runs, a small paired realism study and a two-point authority sweep."""
    tmp = tmp_path_factory.mktemp("realism")
    out = tmp / "results"
    sc = yaml.safe_load((ROOT / "scenarios" / "realistic-case2.yaml").read_text())
    sc["duration"] = DURATION
    (tmp / "realistic-case2.yaml").write_text(yaml.safe_dump(sc))
    _ok(["run", "case2", "-m", "all", "--out", str(out), "--set", f"case2.duration={DURATION}"])
    _ok(["run", str(tmp / "realistic-case2.yaml"), "-m", "all", "--out", str(out), "--figures"])
    study = yaml.safe_load((ROOT / "scenarios" / "studies" / "realism-case2.yaml").read_text())
    study.update(scenario=str(tmp / "realistic-case2.yaml"), runs=4, chunk_size=4)
    (tmp / "small.yaml").write_text(yaml.safe_dump(study))
    _ok(["montecarlo", str(tmp / "small.yaml"), "--out", str(out), "--jobs", "2"])
    sweep = yaml.safe_load((ROOT / "scenarios" / "studies" / "authority-case2.yaml").read_text())
    sweep.update(scenario=str(tmp / "realistic-case2.yaml"), runs=1, sweep={"actuators.scale": [0.5, 2.0, 2]})
    (tmp / "authority.yaml").write_text(yaml.safe_dump(sweep))
    _ok(["sweep", str(tmp / "authority.yaml"), "--out", str(out), "--jobs", "2"])
    res = CliRunner().invoke(app, ["report", "--out", str(out)])
    assert res.exit_code == 0, res.output
    return out


def test_realistic_cases_are_found_by_their_content_and_paired_by_name(out):
    assert realistic_cases(out) == [("realistic-case2", "case2")]


def test_the_report_answers_the_question_in_its_own_section(out):
    md = (out / "report.md").read_text()
    assert f"## {TITLE}" in md and "Contents:" in md and "(#does-the-ranking-survive-a-real-vehicle)" in md
    assert "\n## realistic-case2\n" not in md  # not a paper case: no 'beside the paper' section
    assert "\n## case2\n" in md
    assert "**Real vehicle**" in md  # a finding
    assert "curvature 0.197 1/m" in md  # the feasibility numbers, from the stored configuration
    assert "Fin authority:" in md and "actuators.scale" in md


def test_every_realistic_claim_is_classified_and_judged_with_failures(out):
    blocks = realism_blocks(out)
    tables = [v for k, v in blocks if k == "table" and "verdict" in v]
    assert tables, "no claims table"
    claims = tables[-1]
    assert len(claims) == 4 and set(claims["verdict"]) <= {HELD, NOT_HELD, TIE}
    assert all("a failed draw loses to a survivor" in j for j in claims["judged by"])


def test_the_html_shows_the_realistic_inputs_with_their_limits(out):
    html = (out / "report.html").read_text()
    assert re.search(r'alt="realistic-case2: inputs"', html)
    assert (out / "realistic-case2" / "figures" / "inputs.png").is_file()


def _study(rows):
    df = pd.DataFrame(rows, columns=["run", "method", "y_e_rmse", "diverged"])
    return Study("s", Path("x"), int(df["run"].nunique()), df)


def test_a_failed_draw_loses_to_a_survivor_only_when_failures_count():
    rows = [
        (0, "a", 1.0, False),
        (0, "b", 2.0, False),  # a wins
        (1, "a", None, True),
        (1, "b", 2.0, False),  # b wins when failures count
        (2, "a", None, True),
        (2, "b", None, True),  # both failed: left out
    ]
    strict = Cell("c", "y_e_rmse", {}, _study(rows), failed_loses=True)
    assert len(strict.pairs("a", "b")) == 2
    assert strict.compare("a", "b")[1].startswith("a better than b in 50%")
    lenient = Cell("c", "y_e_rmse", {}, _study(rows))
    assert len(lenient.pairs("a", "b")) == 1
