"""The report's first screen and its committed figures: the evidence where the reader is.

`auvbench report` writes a few key figures to ``<results>/figures/`` (committed: the repository page shows
them in report.md) at screen resolution: the verdict grid and IV's paired win rates (drawn here), and copies
of the figures behind the verdicts (a paper case's paths and errors, the box plots of the paired studies, the
suite's probability of improvement, a training curve), each reduced from its print-resolution original. Each
caption says what the figure shows, with its numbers read from the same files.
"""

from __future__ import annotations

import io
from collections.abc import Callable
from pathlib import Path
from typing import Any

from auvbench.config.labels import method_label, short_label
from auvbench.core.io import atomic_write_bytes, read_bytes
from auvbench.model.paper import PAPER_METHODS
from auvbench.report.captions import case_messages
from auvbench.report.evidence import paper_studies
from auvbench.report.realism import PREFIX, finished_studies
from auvbench.report.remus import REMUS_PREFIX
from auvbench.report.verdicts import COLUMNS, tally_sentence, verdict_grid, win_rates
from auvbench.studies.scoreboard import read_scoreboard

FOLDER = "figures"  # under the results folder
#: Screen width of a committed figure (px): the print PNGs (300 dpi, 7.2 in) reduced by an integer factor.
SCREEN_PX = 1080
COLOURS = 96  # palette size of a committed PNG (lines and fills, not photographs: no visible banding)


def screen_png(data: bytes, width: int = SCREEN_PX) -> bytes:
    """A print-resolution PNG reduced (by the smallest integer factor that makes it at most ``width`` wide) and
    quantised to a palette: a tenth of its print size, for a screen. Deterministic (same bytes in, same out)."""
    from PIL import Image  # a dependency of matplotlib

    with Image.open(io.BytesIO(data)) as img:
        factor = max(1, -(-img.width // width))
        small = img.convert("RGB").reduce(factor).quantize(colors=COLOURS, method=Image.Quantize.MEDIANCUT)
        buf = io.BytesIO()
        small.save(buf, format="PNG", optimize=True)
    return buf.getvalue()


def _drawn(fig) -> bytes:
    from auvbench.report.figures.style import PNG_DPI, plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=PNG_DPI, metadata={"Software": None})
    plt.close(fig)
    return screen_png(buf.getvalue())


def _failures(study) -> str:
    rate = study.failure_shares()
    failed = [f"{short_label(m)} {rate[m]:.0%}" for m in study.methods if m in rate and rate[m] > 0]
    return ("failed: " + ", ".join(failed)) if failed else "no method failed a draw"


def _grid_figure(grid) -> tuple[bytes, str]:
    from auvbench.report.figures.verdicts import fig_verdict_grid

    labels, cells = grid
    fig = fig_verdict_grid(labels, list(COLUMNS), cells, "Does IV have the smallest error? (the paper's claim)")
    return _drawn(fig), (
        "Where the paper's claim that IV has the smallest error holds, from its own setting (left) to real "
        f"vehicles and suites (right). {tally_sentence(cells)}"
    )


def _forest_figure(out: Path) -> tuple[bytes, str] | None:
    from auvbench.report.figures import METRIC_LABELS
    from auvbench.report.figures.verdicts import fig_win_rates

    groups, panels = win_rates(out)
    if not groups:
        return None
    signs = [(lo > 0.5) - (hi < 0.5) for _, values in panels for _, lo, hi, _ in values.values()]

    panels = [(METRIC_LABELS.get(k, k), v) for k, v in panels]
    fig = fig_win_rates(groups, panels, "IV against each method, draw by draw")
    return _drawn(fig), (
        "IV's share of the paired draws it wins, with 95 % Wilson intervals (ideal: draws with a failure left "
        "out; vehicles: a failed draw loses to a survivor). Of "
        f"{len(signs)} comparisons, IV is better in {signs.count(1)}, worse in {signs.count(-1)} and not "
        f"distinguishable in {signs.count(0)}."
    )


def _suite_caption(board: dict[str, Any]) -> str:
    from auvbench.report.suite import by_iqm, ranked

    mean, iqm = ranked(board["aggregate"])[0]["method"], by_iqm(board["aggregate"])[0]["method"]
    return (
        f"The standard suite over its {len(board['common_families'])} families: each method's mean, IQM and "
        "median normalised score with 95 % stratified-bootstrap intervals (1: no error; a failed run scores "
        f"-1). {method_label(mean)} leads by the mean"
        + ("." if iqm == mean else f", {method_label(iqm)} by the IQM, which does not see its failures.")
    )


def _copied(path: Path) -> Callable[[], bytes]:
    """How to make a copy of the print-resolution figure ``path`` at screen resolution."""
    from auvbench.core.errors import ResultsError

    return lambda: screen_png(read_bytes(path, "RESULT_MB", ResultsError), SCREEN_PX)


def key_figures(out: Path, grid=None) -> list[tuple[str, Callable[[], bytes], str, str | None]]:
    """The committed figures: (file name, how to make its bytes, caption, the figure it copies relative to
    ``out`` or None when drawn here), in the order the report shows them (``grid``: verdict_grid(out), read
    when not given);
    a figure whose source is not stored is left out. A case's and a suite's figures count as stored when the
    case or the scoreboard is (`auvbench report` draws those that are missing before it copies them)."""
    from auvbench.report.figures import FIGURES
    from auvbench.report.tables import stored_metrics

    out = Path(out)
    found: list[tuple[str, Callable[[], bytes], str, str | None]] = []
    drawn = [("verdict-grid.png", _grid_figure(verdict_grid(out) if grid is None else grid))]
    forest = _forest_figure(out)
    if forest:
        drawn.append(("win-rates.png", forest))
    for name, (data, caption) in drawn:
        found.append((name, lambda data=data: data, caption, None))
    case2_stored = "case2" in stored_metrics(out)[0]
    numbers = case_messages(out, "case2") if case2_stored else {}
    for fig, message in (
        ("path-3d", "the four methods' paths beside the S-curve"),
        ("errors", "cross-track and vertical errors against time"),
    ):
        src = out / "case2" / "figures" / f"{fig}.png"
        if case2_stored:
            what, _, paper = FIGURES[fig]
            caption = f"Case 2 (time-varying current), {message}: {numbers[fig]} ({what}; the paper's Fig. {paper})."
            found.append((f"case2-{fig}.png", _copied(src), caption, f"case2/figures/{fig}.png"))
    studies = {**finished_studies(out, "montecarlo"), **paper_studies(out)}
    for case, where in (("case2", "the ideal vehicle"), (PREFIX + "case2", "the realistic Table 1 vehicle"),
                        (REMUS_PREFIX + "case2", "REMUS 100")):  # fmt: skip
        study = studies.get(case)
        src = out / study.folder / "figures" / "boxes.png" if study else None
        if src is not None and src.is_file():
            caption = (
                f"Case 2 on {where}: the errors over {study.runs} paired draws ({study.name}); {_failures(study)}."
            )
            found.append((f"{study.name}-boxes.png", _copied(src), caption, src.relative_to(out).as_posix()))
    board_path = out / "suites" / "standard" / "scoreboard.json"
    if board_path.is_file():
        found.append(("suite-aggregates.png", _copied(board_path.with_name("aggregates.png")),
                      _suite_caption(read_scoreboard(board_path)), "suites/standard/aggregates.png"))  # fmt: skip
    curve = out / "learned" / "policy-tuning-remus-case2-curve.png"
    if curve.is_file():
        caption = "Training a learned policy for REMUS 100: its objective against the simulations spent."
        found.append(("learned-remus-curve.png", _copied(curve), caption, curve.relative_to(out).as_posix()))
    return found


def write_key_figures(out: Path, figures) -> None:
    """Write the key figures (:func:`key_figures`) to <out>/figures/, removing those of an earlier report that
    are not among them; a file that holds the same bytes already is left untouched."""
    folder = Path(out) / FOLDER
    made = {name: make() for name, make, _, _ in figures}  # every source read before anything is written
    folder.mkdir(parents=True, exist_ok=True)
    for old in folder.glob("*.png"):
        if old.name not in made:
            old.unlink()
    for name, data in made.items():
        if not (folder / name).is_file() or (folder / name).read_bytes() != data:
            atomic_write_bytes(folder / name, data)


def front_blocks(grid, figures: list[tuple[str, str]]) -> list[tuple[str, Any]]:
    """Screen one (``grid``: verdict_grid's): what was compared, the tally, the verdict grid and the forest
    plot."""
    _, cells = grid
    first = [f for f in figures if f[0].endswith(("verdict-grid.png", "win-rates.png"))]
    methods = ", ".join(method_label(m) for m in PAPER_METHODS)
    return [
        (
            "p",
            f"The paper compares four path-following laws for an underactuated AUV ({methods}; IV is its "
            "proposal) on a 3-D S-curve under currents and disturbances, and claims IV has "
            "the smallest errors. This report checks that claim where the paper made it and beyond: on paired "
            "random draws, on a vehicle with fins, a propeller, sampled control and navigation errors, on REMUS "
            "100, and across a suite. " + tally_sentence(cells),
        ),
        *[("figure", f) for f in first],
    ]
