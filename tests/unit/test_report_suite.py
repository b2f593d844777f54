"""The suite's report: scoreboard.md, the three figures and the report section, from a hand-made scoreboard."""

import json

import pytest

from auvbench.report import figures
from auvbench.report.suite import (
    comparison_text,
    draw_missing_suite_figures,
    scoreboard_markdown,
    suite_blocks,
    suite_finding,
    write_suite_report,
)
from auvbench.studies.scoreboard import build, compare, to_json_data
from tests.unit.test_scoreboard import _runs, _suite


@pytest.fixture(scope="module")
def board():
    suite, fam = _suite()
    return to_json_data(build(suite, [(fam, _runs())]))


def test_scoreboard_markdown_shows_the_standing_first_and_every_family(board):
    md = scoreboard_markdown(board)
    assert md.index("## Standing") < md.index("## Per family") < md.index("## Fixed targets")
    standing = md[md.index("## Standing") : md.index("## Per family")]
    rows = [line for line in standing.splitlines() if line.startswith("| ") and "method" not in line]
    assert [r.split("|")[1].strip() for r in rows] == ["b1", "law", "b2"]  # best IQM score first (0, 0, -0.07)
    b2 = next(line for line in md.splitlines() if line.startswith("| g / fam") and "| b2 " in line)
    assert "1/2 [" in b2  # b2's failure with its Wilson interval
    assert "never" in md  # b1 never reaches the 0.1 m target
    assert "## Probability of improvement" in md and "## Performance profiles" in md
    suite, fam = _suite()
    raw = scoreboard_markdown(build(suite, [(fam, _runs())]))  # as `auvbench suite` writes it: inf, not null
    assert "never" in raw and "inf s" not in raw and raw == md


def test_figures_are_drawn_from_the_json(board, tmp_path):
    written = write_suite_report(tmp_path, board)
    assert [p.name for p in written] == ["scoreboard.md", "profiles.png", "ecdf.png", "poi.png"]
    for fig in (figures.fig_profiles(board), figures.fig_target_ecdf(board), figures.fig_poi(board)):
        assert fig.axes
        figures.plt.close(fig)


def test_report_section_reads_the_stored_standard_scoreboard(board, tmp_path):
    assert suite_blocks(tmp_path) == [] and suite_finding(tmp_path) is None  # nothing stored: no section
    folder = tmp_path / "suites" / "standard"
    folder.mkdir(parents=True)
    (folder / "scoreboard.json").write_text(json.dumps(board))
    draw_missing_suite_figures(tmp_path)
    assert all((folder / f"{n}.png").is_file() for n in ("profiles", "ecdf", "poi"))
    blocks = suite_blocks(tmp_path)
    assert blocks[0] == ("h2", "Where the methods stand across a suite")
    tables = [v for k, v in blocks if k == "table"]
    assert list(tables[0]["method"]) == ["b1", "law", "b2"]
    assert set(tables[1].columns) == {"family", "b1", "b2", "law"}
    finding = suite_finding(tmp_path)  # b1 and law tie at IQM 0; b2 fails half its draws
    assert finding.startswith("across the 1 scenario families") and "b2 fails 50%" in finding


def test_comparison_text_counts_and_names_the_significant(board):
    other = json.loads(json.dumps(board))
    other["draws_hash"] = "2" * 64
    row = other["rows"][0]
    row["score_iqm"], row["score_iqm_low"], row["score_iqm_high"] = 7.0, 6.0, 8.0
    text = comparison_text(compare(board, other))
    assert text.splitlines()[0].startswith("note: not the same draws")
    assert f"significant: fam / {row['method']} / IQM normalised score" in text
    assert text.splitlines()[-1].startswith("1 significant difference(s)")


def test_the_reported_suites_methods_are_what_make_suite_runs():
    """The report names each suite's methods as `make suite` runs them (the Makefile's variables expanded)."""
    import re
    from pathlib import Path

    from auvbench.report.suite import REPORTED_SUITES

    makefile = (Path(__file__).resolve().parents[2] / "Makefile").read_text()
    variables = dict(re.findall(r"^(\w+) = (\S+)$", makefile, flags=re.M))
    ran = {
        name: re.sub(r"\$\((\w+)\)", lambda m: variables[m.group(1)], methods)
        for name, methods in re.findall(r"auvbench suite (\S+) --method (\S+)", makefile)
    }
    assert ran == {name: methods for name, (methods, _) in REPORTED_SUITES.items()}
