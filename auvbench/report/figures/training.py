"""The training curve of a learned policy (`auvbench train`): its objective on the training draws against
the simulations spent."""

from __future__ import annotations

from pathlib import Path

from auvbench.report.figures.style import plt, save
from auvbench.studies.training import TUNE_BUDGET


def fig_training_curve(curve: list[dict], name: str, start: float, study: str):
    """The mean network's objective and the best direction's at each generation (log scale), the start's as a
    line, and the budget `make tune` gives each law."""
    fig, ax = plt.subplots(figsize=(5.0, 3.2), layout="constrained")
    sims = [c["simulations"] for c in curve]
    ax.plot(sims, [c["mean"] for c in curve], color="#0072B2", lw=1.5, label="the network (mean of the search)")
    ax.plot(sims, [c["best_direction"] for c in curve], color="0.55", lw=0.8, label="best direction of the generation")
    ax.axhline(start, color="black", ls=(0, (4, 2)), lw=0.8, label="initial network")
    if sims and sims[-1] > TUNE_BUDGET:
        ax.axvline(TUNE_BUDGET, color="#D55E00", ls=":", lw=1.0, label=f"make tune's budget per law ({TUNE_BUDGET})")
    ax.set_yscale("log")
    ax.set(xlabel="simulations", ylabel="training objective (lower is better)")
    ax.set_title(f"{name}\ntrained on the draws of {study}", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    return fig


def write_training_curve(summary: dict, curve: list[dict], folder: Path, formats=("png",)) -> list[Path]:
    """The training curve of a `train` summary, as <folder>/<name>-curve.<fmt>."""
    name = Path(summary["file"]).stem
    fig = fig_training_curve(curve, name, summary["initial"]["objective"], summary["study"])
    try:
        return save(fig, Path(folder) / f"{name}-curve", formats)
    finally:
        plt.close(fig)
