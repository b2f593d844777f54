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
    _ok(["factors", str(tmp / "realistic-case2.yaml"), "-m", "los-ndobs,ndo-absc", "--out", str(out)])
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


def test_the_html_shows_a_realistic_cases_errors_and_points_to_its_other_figures(out):
    html = (out / "report.html").read_text()
    assert re.search(r'alt="realistic-case2: the errors x_e, y_e, z_e against time; its inputs, pitch', html)
    assert "realistic-case2/figures/" in html
    assert (out / "realistic-case2" / "figures" / "inputs.png").is_file()  # drawn, with its limits, not shown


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


def test_the_section_shows_the_factor_attribution_and_the_anti_windup_remedies(out):
    from auvbench.report.antiwindup import remedy_sentence
    from auvbench.report.evidence import read_study
    from auvbench.report.factors import factors_sentence, read_factors

    md = (out / "report.md").read_text()
    rows = read_factors(out, "realistic-case2")
    assert "### What breaks which method: realistic-case2" in md and factors_sentence(rows) in md
    images = [v[0] for k, v in realism_blocks(out) if k == "image"]  # the markdown leaves figures to the HTML
    assert "factors/realistic-case2/factors.png" in images and (out / "factors/realistic-case2/factors.png").is_file()
    study = read_study(out, next(out.glob("studies/*/montecarlo-*/study.json")))
    sentence = remedy_sentence(study)
    assert sentence and sentence in md and "conditional integration" in sentence


def _rows(spec):
    return [
        {"configuration": c, "group": "fins" if "," in c else "factors", "method": m, "failed": f,
         "t_failed": 10.0 if f else None, "y_e_rmse": 1.0, "z_e_rmse": 0.5}
        for c, fails in spec for m, f in zip(("los-ndobs", "ndo-absc"), fails, strict=True)
    ]  # fmt: skip


def test_the_factors_sentence_by_hand():
    from auvbench.report.factors import factors_sentence

    rows = _rows(
        [
            ("ideal", (False, False)),
            ("actuators", (False, True)),
            ("sampling (10 Hz)", (False, False)),
            ("navigation", (True, False)),
            ("actuators + sampling (10 Hz) + navigation", (False, True)),
            ("actuators, no lags", (False, True)),
            ("actuators, no side forces", (False, False)),
        ]
    )
    assert factors_sentence(rows) == (
        "actuators alone: IV fails; sampling (10 Hz) alone: no method fails; navigation alone: II fails; of the "
        "methods the actuators fail, with no lags: none survive, with no side forces: IV survives; all together: "
        "IV fails."
    )


def test_the_remedy_sentence_by_hand():
    from auvbench.report.antiwindup import remedy_sentence

    rates = {"los-ndobs": 0.0, "ndo-absc": 1.0, "ndo-absc-projected": 0.0, "ndo-absc-conditional": 0.5}
    means = {"los-ndobs": (0.8, 0.2), "ndo-absc": (None, None), "ndo-absc-projected": (1.2, 0.7)}
    means["ndo-absc-conditional"] = (0.9, 0.3)
    summary = pd.DataFrame(
        [
            {"point": 0, "method": m, "metric": k, "failure_rate": rates[m], "mean": means[m][i]}
            for m in rates for i, k in enumerate(("y_e_rmse", "z_e_rmse"))
        ]
    )  # fmt: skip
    study = Study("s", Path("x"), 10, None, "sc", tuple(rates), ({},), summary)
    assert remedy_sentence(study) == (
        "Anti-windup of IV's ALOS estimates over the 10 paired draws of s: IV fails as printed 100%, projection "
        "0%, conditional integration 50% of them. Among the methods that fail at most 5% of the draws, by mean: "
        "y_e_rmse II 0.8 < IV projected 1.2; z_e_rmse II 0.2 < IV projected 0.7 m."
    )
    assert remedy_sentence(Study("s", Path("x"), 10, None, "sc", ("los-ndobs",), ({},), summary)) is None


def test_the_vehicle_finding_by_hand():
    """I and IV fail (IV on one case only), III leads one case and II the other, the remedy finishes both."""
    from auvbench.report.realism import vehicle_sentence

    rec = {"y_e_rmse": 1.0}
    by_key = {
        ("a", "alos-bs"): {"diverged": True},
        ("b", "alos-bs"): {"diverged": True},
        ("a", "los-ndobs"): {"y_e_rmse": 2.0},
        ("b", "los-ndobs"): {"y_e_rmse": 0.5},
        ("a", "ilos-ndobs"): rec,
        ("b", "ilos-ndobs"): rec,
        ("a", "ndo-absc"): {"diverged": True},
        ("b", "ndo-absc"): {"y_e_rmse": 3.0},
        ("a", "ndo-absc-projected"): rec,
        ("b", "ndo-absc-projected"): rec,
    }
    study = _study([(0, "alos-bs", None, True), (0, "ndo-absc", 1.0, False), (1, "alos-bs", None, True),
                    (1, "ndo-absc", None, True)])  # fmt: skip
    text = vehicle_sentence(by_key, ["a", "b"], {"a": study}, "V")
    assert text == (
        "On V (a, b) I fails every nominal run (100% of the 2 draws of s) and IV fails 1 of 2 nominal runs (50% of "
        "the 2 draws of s); of the survivors the smallest y_e RMSE is III's on a and II's on b"
    )
    by_key["b", "ndo-absc"] = {"diverged": True}  # now IV fails both: the remedy is worth a word
    assert vehicle_sentence(by_key, ["a", "b"], {}, "V").endswith(
        "IV with the projected anti-windup remedy finishes 2 of its 2"
    )


def test_a_nominal_comparison_is_signed_as_the_paper_deviations_are():
    """+ means the first value is the larger error (worse), relative to the smaller; within 5 % a tie."""
    cell = Cell("c", "y_e_rmse", {"alos-bs": 2.0, "los-ndobs": 1.0, "ilos-ndobs": 1.04})
    assert cell.compare("alos-bs", "los-ndobs") == (1, "I 2.0000 vs II 1.0000 (+100.0%)")
    assert cell.compare("los-ndobs", "alos-bs") == (-1, "II 1.0000 vs I 2.0000 (-100.0%)")
    assert cell.compare("ilos-ndobs", "los-ndobs")[0] == 0  # 4 % apart
