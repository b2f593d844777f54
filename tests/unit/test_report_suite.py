"""The suite's report: scoreboard.md, the three figures and the report section, from a hand-made scoreboard."""

import json

import pytest

from auvbench.report import figures
from auvbench.report.suite import (
    comparison_text,
    draw_missing_suite_figures,
    order_note,
    scoreboard_markdown,
    standing,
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
    assert [r.split("|")[2].strip() for r in rows] == ["b1", "law", "b2"]  # best mean score first (0, 0, -0.07)
    b2 = next(line for line in md.splitlines() if line.startswith("| g / fam") and "| b2 " in line)
    assert "1/2 [" in b2  # b2's failure with its Wilson interval
    assert "never" in md  # b1 never reaches the 0.1 m target
    assert "## Probability of improvement" in md and "## Performance profiles" in md
    suite, fam = _suite()
    raw = scoreboard_markdown(build(suite, [(fam, _runs())]))  # as `auvbench suite` writes it: inf, not null
    assert "never" in raw and "inf s" not in raw and raw == md


def test_figures_are_drawn_from_the_json(board, tmp_path):
    written = write_suite_report(tmp_path, board)
    names = ["scoreboard.md", "aggregates.png", "scores.png", "profiles.png", "ecdf.png", "poi.png"]
    assert [p.name for p in written] == names
    from PIL import Image

    for path in written[1:]:  # each a picture, not an empty canvas
        with Image.open(path) as im:
            assert im.width > 500 and len(im.getcolors(1 << 16) or range(1 << 16)) > 8


def test_report_section_reads_the_stored_standard_scoreboard(board, tmp_path):
    assert suite_blocks(tmp_path) == [] and suite_finding(tmp_path) is None  # nothing stored: no section
    folder = tmp_path / "suites" / "standard"
    folder.mkdir(parents=True)
    (folder / "scoreboard.json").write_text(json.dumps(board))
    draw_missing_suite_figures(tmp_path)
    assert all((folder / f"{n}.png").is_file() for n in ("aggregates", "scores", "profiles", "ecdf", "poi"))
    blocks = suite_blocks(tmp_path)
    assert blocks[0] == ("h2", "Where the methods stand across a suite")
    tables = [v for k, v in blocks if k == "table"]
    assert list(tables[0]["method"]) == ["b1", "law", "b2"]
    assert set(tables[1].columns) == {"family", "b1", "b2", "law"}
    finding = suite_finding(tmp_path)  # b1 and law tie at a mean of 0; b2 fails half its draws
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


def test_the_standing_is_by_the_mean_and_says_when_the_iqm_orders_otherwise():
    rows = [
        {"method": "a", "score_mean": 0.1, "score_iqm": 0.6, "failures": 20, "n": 100},
        {"method": "b", "score_mean": 0.3, "score_iqm": 0.4, "failures": 0, "n": 100},
        {"method": "c", "score_mean": 0.2, "score_iqm": 0.2, "failures": 0, "n": 100},
    ]
    for r in rows:
        r.update(failure_rate=r["failures"] / 100, failure_rate_low=0.0, failure_rate_high=0.3)
    header, body = standing(rows)
    assert [b[1] for b in body] == ["b", "c", "a"] and [b[0] for b in body] == ["1", "2", "3"]
    assert [b[3].endswith(f"({k})") for b, k in zip(body, (2, 3, 1), strict=True)] == [True] * 3  # the IQM's own ranks
    note = order_note(rows)
    assert note.startswith("The IQM orders a, b, c otherwise (a > b > c)")
    assert order_note([rows[1], rows[2]]) is None  # the same order both ways: nothing to say


def test_equal_iqms_keep_the_means_order_and_say_nothing():
    """Two methods failing most runs both sit at the IQM floor: not a disagreement with the mean."""
    rows = [
        {"method": "x", "score_mean": -0.98, "score_iqm": -1.0},
        {"method": "y", "score_mean": -0.99, "score_iqm": -1.0},
        {"method": "z", "score_mean": 0.5, "score_iqm": 0.5},
    ]
    assert order_note(rows) is None


def test_the_target_ecdf_pools_families_of_one_duration_on_a_log_axis():
    from types import SimpleNamespace

    suite, fam = _suite()
    other = SimpleNamespace(name="fam2", group="g2", study=fam.study, excluded=())
    board = to_json_data(build(suite, [(fam, _runs()), (other, _runs())]))
    fig = figures.fig_target_ecdf(board)
    first = fig.axes[0]
    assert first.get_title() == "all 2 families pooled (log t)" and first.get_xscale() == "log"
    assert [ax.get_title() for ax in fig.axes[1:3]] == ["fam", "fam2"]
    line = first.get_lines()[0]  # the pooled curve of two identical families is each family's own
    own = board["families"][0]["ecdf"][board["families"][0]["methods"][0]]
    assert list(line.get_ydata()) == pytest.approx(own[1:])
    figures.plt.close(fig)


def test_an_undefined_statistic_reads_the_same_before_and_after_json():
    from auvbench.report.suite import _ci

    assert _ci({"k": float("nan"), "k_low": float("nan"), "k_high": float("nan")}, "k") == "—"
    assert _ci({"k": None}, "k") == "—" and _ci({"k": 1.0, "k_low": 0.5, "k_high": 2.0}, "k") == "1.000 [0.500, 2.000]"
