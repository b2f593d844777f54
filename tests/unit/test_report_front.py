"""The report's first screen: the suite verdict and the tally by hand, the two figures, the committed key
figures (screen-sized, deterministic, stale ones removed)."""

import io

import matplotlib.pyplot as plt
import numpy as np
import pytest
from PIL import Image

from auvbench.report.claims import HELD, NOT_HELD, TIE
from auvbench.report.figures.verdicts import fig_verdict_grid, fig_win_rates
from auvbench.report.front import screen_png, write_key_figures
from auvbench.report.verdicts import (
    IV_FAILED,
    NOT_JUDGED,
    VERDICT_COLOURS,
    VERDICTS,
    suite_verdict,
    tally,
    tally_sentence,
)

METHODS = ["alos-bs", "los-ndobs", "ilos-ndobs", "ndo-absc", "other"]


def _board(iv_over, iv_failure_rate=0.0):
    """A scoreboard with IV's probability-of-improvement intervals over I, II, III, IV, other."""
    aggregate = [{"method": m, "failure_rate": iv_failure_rate if m == "ndo-absc" else 0.0} for m in METHODS]
    poi = [{"method": m, "over": [[0.5, 0.5, 0.5]] * len(METHODS)} for m in METHODS]
    poi[3]["over"] = [*iv_over, [0.5, 0.5, 0.5], [0.1, 0.05, 0.15]]  # against itself; against a non-paper method
    return {"methods": METHODS, "aggregate": aggregate, "poi": poi}


@pytest.mark.parametrize(
    ("over", "failure", "expected"),
    [
        ([[0.6, 0.55, 0.65], [0.7, 0.6, 0.8], [0.6, 0.51, 0.7]], 0.0, HELD),
        ([[0.6, 0.55, 0.65], [0.5, 0.4, 0.6], [0.6, 0.51, 0.7]], 0.0, TIE),
        ([[0.6, 0.55, 0.65], [0.3, 0.2, 0.4], [0.6, 0.51, 0.7]], 0.0, NOT_HELD),
        ([[0.6, 0.55, 0.65], [0.7, 0.6, 0.8], [0.6, 0.51, 0.7]], 0.5, IV_FAILED),
    ],
)
def test_the_suite_verdict_by_hand(over, failure, expected):
    """Only the paper's other three count (the non-paper method IV loses to does not)."""
    assert suite_verdict(_board(over, failure)) == expected


def test_a_suite_without_the_papers_four_is_not_judged():
    board = _board([[0.6, 0.55, 0.65]] * 3)
    board["methods"] = ["los-ndobs", "ilos-ndobs", "ndo-absc", "other", "x"]
    assert suite_verdict(board) == NOT_JUDGED


def test_the_tally_counts_the_judged_cells():
    cells = [[HELD, TIE, NOT_JUDGED], [IV_FAILED, HELD, NOT_HELD]]
    assert tally(cells) == {HELD: 2, NOT_HELD: 1, TIE: 1, IV_FAILED: 1}
    assert tally_sentence(cells) == (
        "Of 5 judgements of the claim that IV has the smallest error, 2 hold, 1 do not, 1 are ties, and in 1 IV "
        "itself failed."
    )


def test_the_grid_colours_every_cell_by_its_verdict():
    cells = [list(VERDICTS), [NOT_JUDGED] * 4]
    fig = fig_verdict_grid(["a", "b"], ["c1", "c2", "c3", "c4"], cells, "t")
    faces = [p.get_facecolor() for p in fig.axes[0].patches]
    expected = [VERDICT_COLOURS[v][0] for row in cells for v in row]
    assert [tuple(np.round(f[:3], 3)) for f in faces] == [
        tuple(np.round(plt.matplotlib.colors.to_rgb(c), 3)) for c in expected
    ]
    assert [t.get_text() for t in fig.axes[0].texts] == [v for row in cells for v in row]
    plt.close(fig)


def test_the_forest_plot_draws_each_pair_and_says_where_there_is_none():
    groups = [("case2, ideal", ["I", "II"]), ("case2, REMUS 100", ["I"])]
    values = {("case2, ideal", "I"): (0.4, 0.3, 0.5, 100), ("case2, ideal", "II"): (0.9, 0.85, 0.95, 200)}
    fig = fig_win_rates(groups, [("y", values), ("z", dict(values))], "t")
    ax = fig.axes[0]
    assert len(ax.lines) == 2 * 2 + 1  # an interval and a point per pair, and the line at one half
    assert [t.get_text() for t in ax.get_yticklabels()] == ["vs I (100)", "vs II (200)", "vs I"]
    assert any("no draw" in t.get_text() for t in ax.texts)
    plt.close(fig)


def _png(width, height, seed=0):
    rng = np.random.default_rng(seed)
    img = Image.fromarray(rng.integers(0, 255, (height, width, 3), dtype=np.uint8))
    buf = io.BytesIO()
    img.save(buf, format="PNG")
    return buf.getvalue()


@pytest.mark.parametrize(("width", "target", "expected"), [(2160, 1080, 1080), (2160, 720, 720), (1800, 720, 600),
                                                          (500, 720, 500)])  # fmt: skip
def test_a_screen_png_is_at_most_its_width_by_an_integer_factor_and_deterministic(width, target, expected):
    data = _png(width, 40)
    small = screen_png(data, target)
    with Image.open(io.BytesIO(small)) as img:
        assert img.width == expected and img.mode == "P"
    assert screen_png(data, target) == small


def test_key_figures_replace_stale_ones_and_leave_identical_files_untouched(tmp_path):
    folder = tmp_path / "figures"
    folder.mkdir()
    (folder / "stale.png").write_bytes(b"old")
    (folder / "same.png").write_bytes(b"A")
    before = (folder / "same.png").stat().st_mtime_ns
    figures = [("same.png", lambda: b"A", "c", None), ("new.png", lambda: b"B", "c", None)]
    write_key_figures(tmp_path, figures)
    assert sorted(p.name for p in folder.iterdir()) == ["new.png", "same.png"]
    assert (folder / "same.png").stat().st_mtime_ns == before and (folder / "new.png").read_bytes() == b"B"


def test_the_committed_key_figures_fit_the_repository_page():
    """At most 12 PNGs, 3 MB together, each at most a screen wide (make run writes them: results/figures/)."""
    from pathlib import Path

    from auvbench.report.front import SCREEN_PX

    files = sorted((Path(__file__).resolve().parents[2] / "results" / "figures").glob("*.png"))
    assert 6 <= len(files) <= 12
    assert sum(f.stat().st_size for f in files) <= 3_000_000
    for f in files:
        with Image.open(f) as img:
            assert img.width <= SCREEN_PX, f.name


def test_the_html_colours_a_verdict_as_the_grid_figure_does():
    from auvbench.report.document import _STYLE, _table_html

    for verdict in VERDICTS:
        face, ink = VERDICT_COLOURS[verdict]
        assert f"background:{face};color:{ink}" in _STYLE
    import pandas as pd

    html = _table_html(pd.DataFrame({"claim": ["a"], "where": [IV_FAILED]}))
    assert f'<td class="failed">{IV_FAILED}</td>' in html
