"""The report opens with its findings, classifies every claim, and every link and image resolves."""

import base64
import html
import io
import json
import re
import shutil
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from auvbench.cli import app
from auvbench.report import figures
from auvbench.report.claims import HELD, NOT_HELD, TIE, claims
from auvbench.report.document import GALLERY_PX, inline_html, report_blocks, slug
from auvbench.report.front import SCREEN_PX

ROOT = Path(__file__).resolve().parents[2]
DURATION = 40.0


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    """Short paper runs, a small paired study of the same case 2, and the committed tuning records."""
    tmp = tmp_path_factory.mktemp("report")
    out = tmp / "results"
    sets = ["--set", f"case1.duration={DURATION}", "--set", f"case2.duration={DURATION}"]
    assert CliRunner().invoke(app, ["run", "all", "-m", "all", "--out", str(out), *sets]).exit_code == 0
    case2 = yaml.safe_load((ROOT / "scenarios" / "case2.yaml").read_text())
    case2["duration"] = DURATION
    (tmp / "case2.yaml").write_text(yaml.safe_dump(case2))
    study = yaml.safe_load((ROOT / "scenarios" / "studies" / "robustness-case2.yaml").read_text())
    study.update(scenario=str(tmp / "case2.yaml"), runs=12, chunk_size=6)
    (tmp / "small.yaml").write_text(yaml.safe_dump(study))
    res = CliRunner().invoke(app, ["montecarlo", str(tmp / "small.yaml"), "--out", str(out), "--jobs", "2"])
    assert res.exit_code == 0, res.output
    shutil.copy(ROOT / "results" / "calibration.json", out / "calibration.json")
    shutil.copy(ROOT / "results" / "calibration.md", out / "calibration.md")
    (out / "tuned").mkdir()
    for path in (ROOT / "results" / "tuned").glob("*.*"):  # the summary and the tuned method files
        shutil.copy(path, out / "tuned" / path.name)
    res = CliRunner().invoke(app, ["report", "--out", str(out)])
    assert res.exit_code == 0, res.output
    return out


def test_the_report_opens_with_the_verdict_grid_then_its_findings_then_the_claims(out):
    md = (out / "report.md").read_text()
    heads = re.findall(r"^## (.+)$", md, re.M)
    assert heads[:3] == ["Findings", "The evidence in figures", "The paper's claims, checked"]
    assert md.index("![Figure 1](figures/verdict-grid.png)") < md.index("![Figure 2](figures/win-rates.png)")
    assert md.index("figures/win-rates.png") < md.index("Contents: [Findings](#findings)") < md.index("## Findings")
    assert re.search(r"Of \d+ judgements of the claim that IV has the smallest error, \d+ hold", md.split("##")[0])
    findings = re.search(r"## Findings\n\n(.*?)\n\n## ", md, re.S).group(1).splitlines()
    topics = [re.match(r"- \*\*(\w[\w-]*)\*\*: ", f).group(1) for f in findings]
    assert topics == ["Depth", "Cross-track", "Torque", "Tuning", "Robustness"]
    assert all(re.search(r"\d", f) and "](" in f for f in findings)  # each with its numbers and a link


def test_every_claim_is_classified_and_case_2_is_judged_over_the_paired_draws(out):
    rows = claims(out)
    assert len(rows) == 22 and {r["verdict"] for r in rows} <= {HELD, NOT_HELD, TIE}
    case2 = [r for r in rows if r["claim"].startswith("case2: the proposed method")]
    assert case2 and all(r["judged"].startswith("paired Monte Carlo: small, 12 draws") for r in case2)
    case1 = [r for r in rows if r["claim"].startswith("case1: the proposed method")]
    assert all(r["judged"].startswith("nominal values, tie within 5%") for r in case1)
    md = (out / "report.md").read_text()
    table = md[md.index("| verdict") : md.index("## How the ranking")]
    verdicts = re.findall(r"^\| (HELD|NOT HELD|TIE) +\|", table, re.M)
    assert len(verdicts) == 22


def test_every_link_of_the_report_resolves(out):
    md = (out / "report.md").read_text()
    anchors = {slug(h) for h in re.findall(r"^#+ (.+)$", md, re.M)}
    links = re.findall(r"\]\(([^)\s]+)\)", md)
    assert links
    for link in links:
        if link.startswith("#"):
            assert link[1:] in anchors, link
        else:
            assert (out / link).is_file(), link
    shown = re.findall(r"!\[Figure (\d+)\]\(([^)]+)\)", md)
    assert [int(n) for n, _ in shown] == list(range(1, len(shown) + 1))  # numbered in order
    assert all(p.startswith("figures/") for _, p in shown)  # the committed key figures, nothing else
    assert {p for _, p in shown} == {f"figures/{f.name}" for f in (out / "figures").glob("*.png")}


def test_the_html_embeds_every_figure_small_and_keeps_no_markdown(out):
    from PIL import Image

    text = (out / "report.html").read_text()
    blocks = report_blocks(out)
    shown = [v for k, v in blocks if k in ("figure", "image")]
    images = re.findall(r'src="data:image/png;base64,([^"]+)"', text)
    assert len(images) == len(shown) >= 2 * len(figures.FIGURES) + 2  # both cases' figures, the grid, the rates
    widths = [Image.open(io.BytesIO(base64.b64decode(i))).width for i in images]
    assert all(w <= SCREEN_PX for w in widths)
    assert sum(w <= GALLERY_PX for w in widths) == sum(k == "image" for k, _ in blocks)  # galleries: smaller
    captions = re.findall(r"<figcaption>(?:<strong>)?Figure (\d+)\.", text)
    assert [int(n) for n in captions] == list(range(1, len(shown) + 1))
    assert text.count("<details>") >= 2  # the cases' galleries, collapsed
    visible = html.unescape(re.sub(r"<[^>]+>", " ", re.sub(r'src="[^"]+"', "", text)))
    assert "`" not in visible and "**" not in visible and "](" not in visible
    assert 'class="held"' in text or 'class="not-held"' in text or 'class="tie"' in text
    for h in re.findall(r'href="#([^"]+)"', text):
        assert f'id="{h}"' in text


def test_inline_markdown_becomes_html():
    got = inline_html("see **this** in `x < y` and [the table](calibration.md)")
    assert got == 'see <strong>this</strong> in <code>x &lt; y</code> and <a href="calibration.md">the table</a>'


def test_a_study_of_another_version_of_the_case_is_no_evidence(out, tmp_path):
    other = tmp_path / "results"
    shutil.copytree(out, other)
    for path in other.glob("studies/*/*/study.json"):
        record = json.loads(path.read_text())
        record["config"]["scenario"]["duration"] = 300.0
        path.write_text(json.dumps(record))
    assert all(r["judged"].startswith(("nominal", "criterion")) for r in claims(other))


def test_report_without_results(tmp_path):
    res = CliRunner().invoke(app, ["report", "--out", str(tmp_path)])
    assert res.exit_code == 2 and "no results found" in res.output


def test_the_verdict_grid_gives_the_claims_verdicts_of_each_column(out):
    from auvbench.report.verdicts import COLUMNS, NOT_JUDGED, VERDICTS, tally, verdict_grid

    labels, cells = verdict_grid(out)
    assert len(labels) == len(cells) == 8 and all(len(r) == len(COLUMNS) for r in cells)  # no suite stored
    assert {v for r in cells for v in r} <= {*VERDICTS, NOT_JUDGED}
    by_claim = {r["claim"]: r for r in claims(out)}
    for lab, row in zip(labels, cells, strict=True):
        case, what = lab.split(": smallest ")
        claim = next(
            c
            for c in by_claim.values()
            if c["claim"].startswith(f"{case}: the proposed method (IV) has the smallest {what} ")
        )
        judged_by_study = claim["judged"].startswith("paired Monte Carlo")
        assert row[1] == (claim["verdict"] if judged_by_study else NOT_JUDGED), lab  # the claims table's verdict
        if not judged_by_study:
            assert row[0] == claim["verdict"], lab  # nominal: the same judgement
        assert row[2:] == [NOT_JUDGED] * 3  # no realistic, REMUS or suite result stored
    assert sum(tally(cells).values()) == sum(v != NOT_JUDGED for r in cells for v in r)


def test_the_win_rates_are_the_paired_draws_of_the_study(out):
    from auvbench.report.verdicts import win_rates

    groups, panels = win_rates(out)
    assert groups == [("case2, ideal", ["I", "II", "III"])]  # the small study is of case 2
    for _, values in panels:
        for share, lo, hi, n in values.values():
            assert 0 < n <= 12 and lo <= share <= hi and 0 <= lo <= hi <= 1


def test_a_table_shows_no_undefined_cell_and_no_empty_column():
    import pandas as pd

    from auvbench.report.document import clean_table

    df = pd.DataFrame({"method": ["a", "b"], "x": [1.0, float("nan")], "empty": ["-", "—"], "dots": ["·", None]})
    got = clean_table(df)
    assert list(got.columns) == ["method", "x"] and list(got["x"]) == [1.0, "—"]
    names = pd.DataFrame({"case": ["-", "-"], "v": [1, 2]})
    assert list(clean_table(names).columns) == ["case", "v"]  # the first column stays, whatever it holds


def test_repeated_headings_get_unique_ids():
    from auvbench.report.document import to_html

    text = to_html([("h3", "Figures"), ("p", "x"), ("h3", "Figures")], Path("."))
    assert 'id="figures"' in text and 'id="figures-2"' in text


def test_every_method_is_named_by_its_files_label(out):
    """No table cell and no sentence calls a method by its identifier where its file gives a label (commands
    and file names in code spans excepted)."""
    from auvbench.config.labels import bundled, method_label, register_folder

    register_folder(out)
    tuned = [p.stem + "-tuned" for p in (out / "tuned").glob("*.yaml")]
    names = {n for n in [*bundled(), *tuned] if method_label(n) != n}
    assert "alos-bs-tuned" in names
    md = (out / "report.md").read_text()
    cells = {c.strip() for line in md.splitlines() if line.startswith("|") for c in line.strip("|").split("|")}
    assert not cells & names
    assert {"I ALOS+BS", "I ALOS+BS, tuned"} <= cells
    prose = re.sub(r"`[^`]*`|\]\([^)]*\)", "", md)  # without code spans and link targets
    used = {n for n in names if re.search(rf"(?<![\w/.-]){re.escape(n)}(?![\w.-])", prose)}
    assert not used


def test_every_case_figure_caption_states_its_numbers(out):
    blocks = report_blocks(out)
    captions = [caption for kind, (path, caption) in ((k, v) for k, v in blocks if k == "image") if "/figures/" in path]
    assert len(captions) == 2 * len(figures.FIGURES)
    for caption in captions:
        assert re.search(r"\d\.\d", caption) and re.search(r"\((I|II|III|IV)[,)]", caption), caption
    assert any("cross-track RMSE from " in c for c in captions)


def test_the_html_keeps_within_its_budget_and_says_so_when_it_does_not(out, monkeypatch):
    from auvbench.report import document

    path = out / "report.html"
    assert path.stat().st_size <= document.HTML_BUDGET_MB * 1e6
    assert document.size_note(path) == f"{path.stat().st_size / 1e6:.1f} MB"
    monkeypatch.setattr(document, "HTML_BUDGET_MB", path.stat().st_size / 2e6)
    assert "over its" in document.size_note(path) and "over" not in document.size_note(out / "report.md")
