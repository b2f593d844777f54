"""How every figure looks: one colour and line style per method (distinct for up to eight methods, and in
greyscale), labels in mathtext with units, the legend below the axes, and print resolution."""

from __future__ import annotations

import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from auvbench.config.labels import method_label  # noqa: E402
from auvbench.core.io import atomic_write_bytes  # noqa: E402
from auvbench.model.paper import PAPER_METHODS  # noqa: E402

#: The paper's four methods keep their styles; other methods take the next free one, in the order drawn.
#: Okabe-Ito colours (no yellow: it vanishes on white), then four of Paul Tol's muted ones, each with its own
#: dash pattern, so that up to 12 methods (the fin-vehicle suite has 10) stay apart, in greyscale too.
METHOD_STYLE = {
    "alos-bs": {"color": "#E69F00", "linestyle": "--", "linewidth": 1.4},
    "los-ndobs": {"color": "#56B4E9", "linestyle": "-.", "linewidth": 1.4},
    "ilos-ndobs": {"color": "#009E73", "linestyle": ":", "linewidth": 1.8},
    "ndo-absc": {"color": "#D55E00", "linestyle": "-", "linewidth": 1.5},
}
OTHER_STYLES = (
    {"color": "#0072B2", "linestyle": (0, (6, 1.5)), "linewidth": 1.4},
    {"color": "#CC79A7", "linestyle": (0, (3, 1, 1, 1, 1, 1)), "linewidth": 1.4},
    {"color": "#555555", "linestyle": (0, (1, 1)), "linewidth": 1.8},
    {"color": "#8C564B", "linestyle": (0, (8, 2, 2, 2)), "linewidth": 1.4},
    {"color": "#332288", "linestyle": (0, (2, 2)), "linewidth": 1.6},
    {"color": "#882255", "linestyle": (0, (5, 1, 1, 1)), "linewidth": 1.4},
    {"color": "#44AA99", "linestyle": (0, (10, 3)), "linewidth": 1.3},
    {"color": "#999933", "linestyle": (0, (4, 1, 1, 1, 1, 1, 1, 1)), "linewidth": 1.4},
)
REFERENCE = {"color": "black", "linestyle": "-", "linewidth": 0.9, "alpha": 0.85}
LIMIT = {"color": "black", "linestyle": (0, (4, 2)), "linewidth": 0.8}
#: A path's waypoints: open black squares above the lines.
WAYPOINT = {"marker": "s", "s": 28, "facecolors": "none", "edgecolors": "black", "linewidths": 1.0, "zorder": 5}
SWITCH = {"color": "0.45", "linestyle": ":", "linewidth": 0.8}
FORMATS = ("png", "pdf", "svg")
PNG_DPI = 300  # print resolution
LEGEND_CHARS = 120  # characters of legend text (8 pt) across a 7.2-in figure, labels and their handles included
T_START = 10.0  # s: the start-up transient is drawn in its own panel, before this time

plt.rcParams.update({"mathtext.fontset": "dejavusans", "axes.titlesize": 9, "axes.labelsize": 9})


def wrapped_deg(a) -> np.ndarray:
    """An angle difference in rad as degrees in [-180, 180): what the angle figures and their captions show."""
    return np.degrees((np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi)


def ordered(methods) -> list[str]:
    """Legend order: I-IV, then the other methods in the order given."""
    methods = list(methods)
    return [m for m in PAPER_METHODS if m in methods] + [m for m in methods if m not in PAPER_METHODS]


def style(method: str, others: list[str] | None = None) -> dict:
    """The line style of a method: fixed for the paper's; the next free one (by position among ``others``,
    the non-paper methods of the figure) for any other."""
    if method in METHOD_STYLE:
        return dict(METHOD_STYLE[method])
    others = [m for m in (others or [method]) if m not in METHOD_STYLE]
    i = others.index(method) if method in others else 0
    return dict(OTHER_STYLES[i % len(OTHER_STYLES)])


def styles(methods) -> dict[str, dict]:
    """The style of every method of one figure."""
    methods = ordered(methods)
    others = [m for m in methods if m not in METHOD_STYLE]
    return {m: style(m, others) for m in methods}


def label(method: str) -> str:
    """A method's label in a legend: its file's (auvbench.config.labels)."""
    return method_label(method)


def legend(fig, axes) -> None:
    """One legend for the figure, below the axes, its rows as even as the entries allow."""
    handles, labels = [], []
    for ax in np.atleast_1d(axes).ravel():
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            if lab not in labels and not lab.startswith("_"):
                handles.append(h)
                labels.append(lab)
    if not labels:
        return
    fit = max(1, min(5, LEGEND_CHARS // (max(len(lab) for lab in labels) + 6)))  # columns that fit the width
    rows = -(-len(labels) // fit)
    fig.legend(handles, labels, loc="outside lower center", ncols=-(-len(labels) // rows), frameon=False, fontsize=8)


def save(fig, path_stem: Path, formats) -> list[Path]:
    """Save a figure as each format (PNG at print resolution), atomically; returns the files."""
    written = []
    for fmt in formats:
        buf = io.BytesIO()
        fig.savefig(buf, format=fmt, dpi=PNG_DPI if fmt == "png" else None)
        path = path_stem.with_name(f"{path_stem.name}.{fmt}")
        atomic_write_bytes(path, buf.getvalue())
        written.append(path)
    return written
